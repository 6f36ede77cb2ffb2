#include "smallvcm_run.h"
#include "cpu_affinity.h"
#include <fcntl.h>
#include <sys/resource.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>
#include <chrono>
#include <stdexcept>
#include <vector>

namespace pl::bench {

// The child's own exit codes, before SmallVCM runs (the shell's conventions).
constexpr int kNoAffinity = 126, kNoExec = 127;

std::string checkSmallVcmBinary(const std::string& binary) {
    struct stat st {};
    if (stat(binary.c_str(), &st) != 0) return "--smallvcm " + binary + ": no such file";
    if (!S_ISREG(st.st_mode) || access(binary.c_str(), X_OK) != 0)
        return "--smallvcm " + binary + ": not an executable file";
    return "";
}

SmallVcmRun runSmallVcm(const std::string& binary, const std::string& algorithm, int iterations, double cpuSeconds,
                        const std::string& output, int threads) {
    std::vector<std::string> args = {binary, "-s", "1", "-a", algorithm, "-o", output};
    if (iterations > 0)
        args.insert(args.end(), {"-i", std::to_string(iterations)});
    else
        args.insert(args.end(), {"-t", std::to_string(cpuSeconds)});
    std::vector<char*> argv;
    for (auto& a : args) argv.push_back(a.data());
    argv.push_back(nullptr);
    const cpu_set_t cpus = threads > 0 ? firstCpus(threads) : cpu_set_t{};  // its thread count: omp_get_num_procs()
    auto t0 = std::chrono::steady_clock::now();
    pid_t pid = fork();
    if (pid < 0) throw std::runtime_error("smallvcm: fork failed");
    if (pid == 0) {
        int devnull = open("/dev/null", O_WRONLY);
        if (devnull >= 0) dup2(devnull, STDOUT_FILENO);  // its progress line
        if (threads > 0 && sched_setaffinity(0, sizeof cpus, &cpus) != 0) _exit(kNoAffinity);
        execv(binary.c_str(), argv.data());
        _exit(kNoExec);
    }
    int status = 0;
    rusage u{};
    if (wait4(pid, &status, 0, &u) != pid) throw std::runtime_error("smallvcm: wait failed");
    SmallVcmRun run;
    run.wallSeconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    run.peakMB = u.ru_maxrss / 1024.0;
    const std::string what = "smallvcm " + binary + " -a " + algorithm;
    if (WIFEXITED(status) && WEXITSTATUS(status) == kNoExec) throw std::runtime_error(what + ": could not be started");
    if (WIFEXITED(status) && WEXITSTATUS(status) == kNoAffinity)
        throw std::runtime_error(what + ": could not be kept on " + std::to_string(threads) + " CPU(s)");
    if (WIFSIGNALED(status)) throw std::runtime_error(what + ": killed by signal " + std::to_string(WTERMSIG(status)));
    if (!WIFEXITED(status) || WEXITSTATUS(status) != 0)
        throw std::runtime_error(what + ": exited with status " + std::to_string(WEXITSTATUS(status)));
    return run;
}

}  // namespace pl::bench
