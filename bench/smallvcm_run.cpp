#include "smallvcm_run.h"
#include <fcntl.h>
#include <sched.h>
#include <sys/resource.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>
#include <chrono>
#include <stdexcept>
#include <vector>

namespace pl::bench {

namespace {

// The first `threads` of the CPUs this process may run on (all of them if
// `threads` is 0 or more than there are).
cpu_set_t firstCpus(int threads) {
    cpu_set_t all, some;
    CPU_ZERO(&all);
    CPU_ZERO(&some);
    if (sched_getaffinity(0, sizeof all, &all) != 0) throw std::runtime_error("smallvcm: sched_getaffinity failed");
    int kept = 0;
    for (int c = 0; c < CPU_SETSIZE; ++c)
        if (CPU_ISSET(c, &all) && (threads <= 0 || kept < threads)) {
            CPU_SET(c, &some);
            ++kept;
        }
    return some;
}

}  // namespace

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
    const cpu_set_t cpus = firstCpus(threads);
    auto t0 = std::chrono::steady_clock::now();
    pid_t pid = fork();
    if (pid < 0) throw std::runtime_error("smallvcm: fork failed");
    if (pid == 0) {
        int devnull = open("/dev/null", O_WRONLY);
        if (devnull >= 0) dup2(devnull, STDOUT_FILENO);  // its progress line
        sched_setaffinity(0, sizeof cpus, &cpus);        // its thread count: omp_get_num_procs()
        execv(binary.c_str(), argv.data());
        _exit(127);
    }
    int status = 0;
    rusage u{};
    if (wait4(pid, &status, 0, &u) != pid) throw std::runtime_error("smallvcm: wait failed");
    SmallVcmRun run;
    run.wallSeconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    run.peakMB = u.ru_maxrss / 1024.0;
    if (!WIFEXITED(status) || WEXITSTATUS(status) != 0)
        throw std::runtime_error("smallvcm " + binary + " -a " + algorithm + ": exited with status " +
                                 std::to_string(WIFEXITED(status) ? WEXITSTATUS(status) : -1));
    return run;
}

}  // namespace pl::bench
