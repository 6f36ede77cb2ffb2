// How pathlab-bench starts SmallVCM (bench/smallvcm_run.h), with a shell
// script standing in for the binary: the script writes its arguments and the
// number of CPUs it may run on (nproc, which reads the affinity as
// omp_get_num_procs does) to the file named by -o. With --threads 1 the child
// must see one CPU; with 0, as many as this test; a failing binary throws.
#include <gtest/gtest.h>
#include <sched.h>
#include <sys/stat.h>
#include <unistd.h>
#include <filesystem>
#include <fstream>
#include <sstream>
#include "bench/smallvcm_run.h"

using namespace pl::bench;

namespace {

struct StandIn {
    std::filesystem::path dir, script, out;
    explicit StandIn(const std::string& body) {
        dir = std::filesystem::temp_directory_path() / ("pathlab-smallvcm-run-" + std::to_string(getpid()));
        std::filesystem::create_directories(dir);
        script = dir / "smallvcm";
        out = dir / "out.txt";
        std::ofstream(script) << "#!/bin/sh\n" << body << "\n";
        chmod(script.c_str(), 0755);
    }
    ~StandIn() { std::filesystem::remove_all(dir); }
    std::string output() const {
        std::stringstream s;
        s << std::ifstream(out).rdbuf();
        return s.str();
    }
};

// Writes "ARGS | CPUS" to the path after -o (SmallVCM's argument order: -s 1 -a A -o FILE ...).
const char* kEcho = "echo \"$* | $(nproc)\" > \"$6\"";

int ourCpus() {
    cpu_set_t set;
    CPU_ZERO(&set);
    sched_getaffinity(0, sizeof set, &set);
    return CPU_COUNT(&set);
}

}  // namespace

TEST(BenchSmallVcmRun, ThreadsLimitTheChildsCpus) {
    StandIn s(kEcho);
    runSmallVcm(s.script, "bpt", 4, 0, s.out, 1);
    EXPECT_EQ(s.output(), "-s 1 -a bpt -o " + s.out.string() + " -i 4 | 1\n");
    runSmallVcm(s.script, "pt", 0, 2.5, s.out, 1);
    EXPECT_EQ(s.output(), "-s 1 -a pt -o " + s.out.string() + " -t 2.500000 | 1\n");
    if (ourCpus() >= 2) {
        runSmallVcm(s.script, "bpt", 1, 0, s.out, 2);
        EXPECT_EQ(s.output(), "-s 1 -a bpt -o " + s.out.string() + " -i 1 | 2\n");
    }
}

TEST(BenchSmallVcmRun, ZeroOrTooManyThreadsMeanAllCpus) {
    StandIn s(kEcho);
    const std::string all = std::to_string(ourCpus());
    runSmallVcm(s.script, "bpt", 1, 0, s.out);
    EXPECT_EQ(s.output(), "-s 1 -a bpt -o " + s.out.string() + " -i 1 | " + all + "\n");
    runSmallVcm(s.script, "bpt", 1, 0, s.out, 1000);
    EXPECT_EQ(s.output(), "-s 1 -a bpt -o " + s.out.string() + " -i 1 | " + all + "\n");
}

TEST(BenchSmallVcmRun, AFailingBinaryThrows) {
    StandIn s("exit 3");
    EXPECT_EQ(checkSmallVcmBinary(s.script), "");  // an executable: no complaint before the run
    EXPECT_THROW(runSmallVcm(s.script, "bpt", 1, 0, s.out, 1), std::runtime_error);
}
