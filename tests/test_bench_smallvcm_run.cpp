// How pathlab-bench starts SmallVCM (bench/smallvcm_run.h) and keeps its
// renderers on N CPUs (bench/cpu_affinity.h). A shell script stands in for
// SmallVCM: it writes its arguments and the number of CPUs it may run on
// (nproc, which reads the affinity mask as omp_get_num_procs does, once the
// OpenMP variables nproc also honours are unset) to the file named by -o.
// With threads = 1 the child must see one CPU (on a machine with two or more:
// without the affinity call it sees them all); with 0, as many as this test.
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <thread>
#include "bench/cpu_affinity.h"
#include "bench/smallvcm_run.h"

using namespace pl::bench;

namespace {

struct StandIn {
    std::filesystem::path dir, script, out;
    explicit StandIn(const std::string& body) {
        const std::string test = ::testing::UnitTest::GetInstance()->current_test_info()->name();
        dir = std::filesystem::path(PATHLAB_BINARY_DIR) / "tests" / ("smallvcm-stand-in-" + test);
        std::filesystem::create_directories(dir);
        script = dir / "smallvcm";
        out = dir / "out.txt";
        std::ofstream(script) << "#!/bin/sh\n" << body << "\n";
        chmod(script.c_str(), 0755);
    }
    ~StandIn() {
        std::error_code ec;
        std::filesystem::remove_all(dir, ec);
    }
    std::string output() const {
        std::stringstream s;
        s << std::ifstream(out).rdbuf();
        return s.str();
    }
};

// Writes "ARGS | CPUS" to the path after -o (SmallVCM's argument order: -s 1 -a A -o FILE ...).
const char* kEcho = "unset OMP_NUM_THREADS OMP_THREAD_LIMIT; echo \"$* | $(nproc)\" > \"$6\"";

}  // namespace

TEST(BenchSmallVcmRun, ThreadsLimitTheChildsCpus) {
    if (availableCpus() < 2) GTEST_SKIP() << "one CPU: a limit to one cannot be told from no limit";
    StandIn s(kEcho);
    runSmallVcm(s.script, "bpt", 4, 0, s.out, 1);
    EXPECT_EQ(s.output(), "-s 1 -a bpt -o " + s.out.string() + " -i 4 | 1\n");
    runSmallVcm(s.script, "pt", 0, 2.5, s.out, 1);
    EXPECT_EQ(s.output(), "-s 1 -a pt -o " + s.out.string() + " -t 2.500000 | 1\n");
    runSmallVcm(s.script, "bpt", 1, 0, s.out, 2);
    EXPECT_EQ(s.output(), "-s 1 -a bpt -o " + s.out.string() + " -i 1 | 2\n");
}

TEST(BenchSmallVcmRun, ZeroOrTooManyThreadsMeanAllCpus) {
    StandIn s(kEcho);
    const std::string all = std::to_string(availableCpus());
    runSmallVcm(s.script, "bpt", 1, 0, s.out);
    EXPECT_EQ(s.output(), "-s 1 -a bpt -o " + s.out.string() + " -i 1 | " + all + "\n");
    runSmallVcm(s.script, "bpt", 1, 0, s.out, 1000);
    EXPECT_EQ(s.output(), "-s 1 -a bpt -o " + s.out.string() + " -i 1 | " + all + "\n");
}

TEST(BenchSmallVcmRun, AFailingBinaryThrowsOneLineNamingIt) {
    StandIn s("exit 3");
    EXPECT_EQ(checkSmallVcmBinary(s.script), "");  // an executable: no complaint before the run
    try {
        runSmallVcm(s.script, "bpt", 1, 0, s.out, 1);
        FAIL() << "no exception";
    } catch (const std::runtime_error& e) {
        EXPECT_EQ(std::string(e.what()), "smallvcm " + s.script.string() + " -a bpt: exited with status 3");
    }
}

TEST(BenchCpuAffinity, FirstCpusAndRunOn) {
    const int all = availableCpus();
    ASSERT_GE(all, 1);
    cpu_set_t one = firstCpus(1), every = firstCpus(0), many = firstCpus(1000);
    EXPECT_EQ(CPU_COUNT(&one), 1);
    EXPECT_EQ(CPU_COUNT(&every), all);
    EXPECT_EQ(CPU_COUNT(&many), all);
    int seen = 0;
    std::thread([&] {  // its own thread: the test's other threads keep their CPUs
        runOn(one);
        seen = availableCpus();
    })
        .join();
    EXPECT_EQ(seen, 1);
    EXPECT_EQ(availableCpus(), all);
}

// A binary that exits 127 itself (as a shell does for a missing command) is a
// failed run; a binary that cannot be started says why.
TEST(BenchSmallVcmRun, ExitCodesAreNotMistakenForStartFailures) {
    StandIn s("exit 127");
    try {
        runSmallVcm(s.script, "pt", 1, 0, s.out, 1);
        FAIL() << "no exception";
    } catch (const std::runtime_error& e) {
        EXPECT_EQ(std::string(e.what()), "smallvcm " + s.script.string() + " -a pt: exited with status 127");
    }
    const std::string missing = (s.dir / "no-such-binary").string();
    try {
        runSmallVcm(missing, "bpt", 1, 0, s.out);
        FAIL() << "no exception";
    } catch (const std::runtime_error& e) {
        EXPECT_EQ(std::string(e.what()),
                  "smallvcm " + missing + " -a bpt: could not be started: No such file or directory");
    }
}
