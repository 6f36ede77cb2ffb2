// pathlab-bench: throughput and peak memory on SmallVCM's scene 1 (512x512,
// max length 10), compared with SmallVCM measured
// on this project's 2-core machine: BPT 0.375 M samples/s (16 spp in 11.2 s),
// PT 1.27 M paths/s, BPT peak memory 250 MB. SmallVCM always uses Russian
// roulette, so the comparable rows are the "--rr" ones. Each configuration
// runs in its own child process so that its peak memory is its own.
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>
#include <CLI/CLI.hpp>
#include <chrono>
#include <cstdio>
#include <string>
#include <vector>
#include "renderer/progressive_renderer.h"
#include "scenes/scene_library.h"

using namespace pl;

namespace {
struct Config {
    std::string name;
    Algorithm algo;
    bool rr, techniqueImages;
    double anchor;            // SmallVCM's samples/s, 0 = none
    int thumbnailFactor = 1;  // > 1: technique images at thumbnail resolution (the GUI's grid: 8 at 512x512)
    bool oneFull = false;     // and (1,2) at full resolution too (a grid cell opened large)
};
struct Result {
    double samplesPerSecond = 0, raysPerSecond = 0, seconds = 0, peakMB = 0;
    int spp = 0;
    double techniqueMB = 0;
};

Result runConfig(const Config& c, const std::string& scene, int spp, int threads) {
    Scene sc = scenes::loadScene(scene, 512, 512);
    RenderSettings st;
    st.algorithm = c.algo;
    st.russianRoulette = c.rr;
    st.maxLength = 10;
    ProgressiveRenderer r(sc, st, c.techniqueImages, threads);
    if (c.thumbnailFactor > 1) {
        TechniqueResolution res{c.thumbnailFactor, {}};
        if (c.oneFull) res.full.assign(size_t(r.integrator().plan().slotCount()), false);
        if (c.oneFull) res.full[size_t(r.integrator().plan().slot(1, 2))] = true;
        r.setTechniqueResolution(res);
    }
    r.renderIteration();  // warm-up: page in buffers, spin up threads
    r.reset();
    for (int i = 0; i < spp; ++i) r.renderIteration();
    Result res;
    res.spp = spp;
    res.seconds = r.seconds();
    res.samplesPerSecond = double(spp) * 512 * 512 / r.seconds();
    res.raysPerSecond = double(r.rays()) / r.seconds();
    rusage u;
    getrusage(RUSAGE_SELF, &u);
    res.peakMB = u.ru_maxrss / 1024.0;
    res.techniqueMB = double(r.film().techniqueBytes()) / 1e6;
    return res;
}
}  // namespace

int main(int argc, char** argv) {
    CLI::App cli{"pathlab-bench: PathLab vs SmallVCM's anchors on scene 1"};
    int spp = 16, threads = 0;
    std::string scene = "cornell-smallvcm";
    cli.add_option("--spp", spp, "samples per pixel per configuration")->capture_default_str();
    cli.add_option("--threads", threads, "0 = all cores")->capture_default_str();
    cli.add_option("--scene", scene)->capture_default_str();
    CLI11_PARSE(cli, argc, argv);

    const std::vector<Config> configs = {
        {"bpt --rr", Algorithm::BPT, true, false, 0.375e6},
        {"bpt --rr, technique images", Algorithm::BPT, true, true, 0.375e6},
        {"pt --rr", Algorithm::PT, true, false, 1.27e6},
        {"bpt (no rr)", Algorithm::BPT, false, false, 0},
        {"bpt (no rr), technique images", Algorithm::BPT, false, true, 0},
        {"pt (no rr)", Algorithm::PT, false, false, 0},
        {"bpt --rr, technique thumbnails", Algorithm::BPT, true, true, 0.375e6, 8},
        {"bpt --rr, thumbnails + 1 full", Algorithm::BPT, true, true, 0.375e6, 8, true},
    };
    std::printf("scene %s, 512x512, max length 10, %d spp per row, %s threads\n", scene.c_str(), spp,
                threads ? std::to_string(threads).c_str() : "all");
    std::printf("%-32s %10s %12s %12s %10s %14s\n", "configuration", "seconds", "M samples/s", "M rays/s", "peak MB",
                "vs SmallVCM");
    std::vector<Result> results;
    for (const Config& c : configs) {
        int fd[2];
        if (pipe(fd) != 0) return 1;
        pid_t pid = fork();
        if (pid == 0) {
            close(fd[0]);
            Result r = runConfig(c, scene, spp, threads);
            if (write(fd[1], &r, sizeof r) != sizeof r) _exit(1);
            _exit(0);
        }
        close(fd[1]);
        Result r;
        ssize_t n = read(fd[0], &r, sizeof r);
        close(fd[0]);
        int status = 0;
        waitpid(pid, &status, 0);
        if (n != sizeof r) {
            std::fprintf(stderr, "pathlab-bench: configuration '%s' failed\n", c.name.c_str());
            return 1;
        }
        results.push_back(r);
        char ratio[32] = "";
        if (c.anchor > 0) std::snprintf(ratio, sizeof ratio, "%.2fx", r.samplesPerSecond / c.anchor);
        std::printf("%-32s %10.2f %12.3f %12.2f %10.0f %14s\n", c.name.c_str(), r.seconds, r.samplesPerSecond * 1e-6,
                    r.raysPerSecond * 1e-6, r.peakMB, ratio);
    }
    std::printf("technique images on / off (bpt --rr): %.2f of the throughput (goal: >= 0.5)\n",
                results[1].samplesPerSecond / results[0].samplesPerSecond);
    std::printf("peak memory, bpt --rr: %.0f MB (SmallVCM: 250 MB)\n", results[0].peakMB);
    for (int i : {1, 6, 7})
        std::printf("%s / off: %.2f of the throughput, technique buffers %.1f MB, peak %.0f MB\n",
                    configs[i].name.c_str(), results[i].samplesPerSecond / results[0].samplesPerSecond,
                    results[i].techniqueMB, results[i].peakMB);
    return 0;
}
