// Runs a SmallVCM binary (github.com/SmallVCM/SmallVCM, built by the user) on
// its scene 1 (512x512, max length 10: its defaults) and times it from
// outside: SmallVCM's own "done in" figure is clock(), the CPU time of all its
// threads, and its -t limit is CPU time too.
#pragma once
#include <string>

namespace pl::bench {

struct SmallVcmRun {
    double wallSeconds = 0;  // fork to exit: process start, scene, render, image file
    double peakMB = 0;       // the child's maximum resident set
};

// `algorithm`: SmallVCM's -a (pt, bpt, vcm, ...); exactly one of iterations > 0
// (-i) or cpuSeconds > 0 (-t); `output`: -o (.hdr or .bmp).
// `threads` > 0: the child runs on the first that many of this thread's CPUs
// (bench/cpu_affinity.h), and SmallVCM, which starts one thread per
// omp_get_num_procs(), on as many threads; 0: on all of them. Throws
// std::runtime_error (one line, naming the binary) when it cannot start or fails.
SmallVcmRun runSmallVcm(const std::string& binary, const std::string& algorithm, int iterations, double cpuSeconds,
                        const std::string& output, int threads = 0);

// One line naming the problem when `binary` is not an executable file, else empty.
std::string checkSmallVcmBinary(const std::string& binary);

}  // namespace pl::bench
