// One PathLab configuration of the benchmark, rendered in a child process so
// that its peak memory is its own; optionally followed (in the same child, on
// the same Embree scene) by the bare Embree loop over the rays it counted.
#pragma once
#include <cstdint>
#include <string>
#include "renderer/render_settings.h"

namespace pl::bench {

struct PathLabConfig {
    std::string name;
    Algorithm algorithm = Algorithm::BPT;
    bool russianRoulette = true, techniqueImages = false;
    bool bareLoop = false;    // also time the bare Embree loop over the same rays
    int thumbnailFactor = 1;  // > 1: technique images at thumbnail resolution (the GUI's grid: 8 at 512x512)
    bool oneFull = false;     // and (1,2) at full resolution too (a grid cell opened large)
};

struct PathLabRun {
    int spp = 0;
    double seconds = 0, samplesPerSecond = 0, raysPerSecond = 0, peakMB = 0;
    double techniqueMB = 0;             // the film's technique buffers
    uint64_t rays = 0, shadowRays = 0;  // the renderer's counts (shadowRays: the connections')
    // The bare loop over the same counts (0 without it): one ray per call, and 1M streams.
    uint64_t bareClosest = 0, bareShadow = 0;
    double bareRaysPerSecond = 0, streamRaysPerSecond = 0;
    // Random incoherent rays on the same geometry, the same counts (bench/random_ray_loop.h).
    double randomRaysPerSecond = 0;
};

// Scene `scene` at 512x512, max length 10: one warm-up iteration, then `spp`
// timed ones. Throws std::runtime_error when the child fails.
PathLabRun runPathLab(const PathLabConfig& config, const std::string& scene, int spp, int threads);

}  // namespace pl::bench
