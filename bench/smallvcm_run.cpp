#include "smallvcm_run.h"
#include "cpu_affinity.h"
#include <fcntl.h>
#include <sys/resource.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>
#include <cerrno>
#include <chrono>
#include <cstring>
#include <stdexcept>
#include <vector>

namespace pl::bench {

// The steps of the child that can fail before SmallVCM runs.
constexpr int kPinning = 1, kStarting = 2;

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
    int report[2];  // the child's failure before SmallVCM runs: {step, errno}; closed by a successful exec
    if (pipe2(report, O_CLOEXEC) != 0) throw std::runtime_error("smallvcm: pipe failed");
    auto t0 = std::chrono::steady_clock::now();
    pid_t pid = fork();
    if (pid < 0) {
        close(report[0]);
        close(report[1]);
        throw std::runtime_error("smallvcm: fork failed");
    }
    if (pid == 0) {
        close(report[0]);
        int devnull = open("/dev/null", O_WRONLY);
        if (devnull >= 0) dup2(devnull, STDOUT_FILENO);  // its progress line
        int failure[2] = {kPinning, 0};
        if (threads <= 0 || sched_setaffinity(0, sizeof cpus, &cpus) == 0) {
            execv(binary.c_str(), argv.data());
            failure[0] = kStarting;
        }
        failure[1] = errno;
        if (write(report[1], failure, sizeof failure) != ssize_t(sizeof failure)) _exit(126);  // then: its status
        _exit(127);
    }
    close(report[1]);
    int failure[2] = {0, 0};
    const ssize_t got = read(report[0], failure, sizeof failure);
    close(report[0]);
    int status = 0;
    rusage u{};
    if (wait4(pid, &status, 0, &u) != pid) throw std::runtime_error("smallvcm: wait failed");
    SmallVcmRun run;
    run.wallSeconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    run.peakMB = u.ru_maxrss / 1024.0;
    const std::string what = "smallvcm " + binary + " -a " + algorithm;
    if (got == sizeof failure)
        throw std::runtime_error(what +
                                 (failure[0] == kPinning
                                      ? ": could not be kept on " + std::to_string(threads) + " CPU(s): "
                                      : ": could not be started: ") +
                                 std::strerror(failure[1]));
    if (WIFSIGNALED(status)) throw std::runtime_error(what + ": killed by signal " + std::to_string(WTERMSIG(status)));
    if (!WIFEXITED(status) || WEXITSTATUS(status) != 0)
        throw std::runtime_error(what + ": exited with status " + std::to_string(WEXITSTATUS(status)));
    return run;
}

}  // namespace pl::bench
