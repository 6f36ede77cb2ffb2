#include "smallvcm_run.h"
#include <fcntl.h>
#include <sys/resource.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>
#include <chrono>
#include <stdexcept>
#include <vector>

namespace pl::bench {

std::string checkSmallVcmBinary(const std::string& binary) {
    struct stat st {};
    if (stat(binary.c_str(), &st) != 0) return "--smallvcm " + binary + ": no such file";
    if (!S_ISREG(st.st_mode) || access(binary.c_str(), X_OK) != 0)
        return "--smallvcm " + binary + ": not an executable file";
    return "";
}

SmallVcmRun runSmallVcm(const std::string& binary, const std::string& algorithm, int iterations, double cpuSeconds,
                        const std::string& output) {
    std::vector<std::string> args = {binary, "-s", "1", "-a", algorithm, "-o", output};
    if (iterations > 0)
        args.insert(args.end(), {"-i", std::to_string(iterations)});
    else
        args.insert(args.end(), {"-t", std::to_string(cpuSeconds)});
    std::vector<char*> argv;
    for (auto& a : args) argv.push_back(a.data());
    argv.push_back(nullptr);
    auto t0 = std::chrono::steady_clock::now();
    pid_t pid = fork();
    if (pid < 0) throw std::runtime_error("smallvcm: fork failed");
    if (pid == 0) {
        int devnull = open("/dev/null", O_WRONLY);
        if (devnull >= 0) dup2(devnull, STDOUT_FILENO);  // its progress line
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
