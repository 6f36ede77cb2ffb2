// Every contribution that lands in a pixel (or a small region) over the
// first N iterations of a render, with its technique, weighted and
// unweighted, and its source pixel and sample index: "why does this pixel
// look like that?".
// The pixel's own samples give its t >= 2 contributions; its t <= 1
// contributions are splats that the light subpaths of any pixel's samples
// deposit, so every sample of the whole image is run for each iteration (the
// cost of N iterations of `pathlab render`, minus the film). Under PPM, BPM
// and VCM each iteration first stores its light subpaths, as the render does,
// and the merges are recorded with the rest.
// The recorded list is in the film's order: per iteration, the samples in
// row-major order of their source pixel, each sample's contributions in the
// order the integrator made them. filmValue() sums them as the film does
// (own-pixel contributions and splats in two float sums per iteration, their
// sum in double over iterations), so it reproduces the rendered pixel to the bit.
#pragma once
#include <atomic>
#include <cstdint>
#include <functional>
#include <optional>
#include <vector>
#include "renderer/bpt.h"
#include "renderer/region_sink.h"
#include "renderer/vertex_merging.h"

#include <tbb/task_arena.h>

namespace pl {

struct PixelSamples {
    PixelRegion region;
    RenderSettings settings;
    int iterations = 0;
    std::vector<RegionContribution> contributions;  // the film's order (see above)
    uint64_t rejected = 0;                          // NaN / Inf / negative, dropped as the film drops them
    double seconds = 0;                             // wall time of the run
};

struct PixelSampleRun {
    int threads = 0;                            // 0: all cores
    tbb::task_arena* arena = nullptr;           // run in this arena instead (threads is then ignored)
    const std::atomic<bool>* cancel = nullptr;  // checked between rows; a cancelled run returns what it has
    std::function<void(int done)> progress;     // after each iteration (from the calling thread)
};

// Samples 0 .. iterations-1 of every pixel, keeping what lands in `region`
// (inside the image: the caller checks).
PixelSamples recordPixelSamples(const Scene& scene, const RenderSettings& settings, const PixelRegion& region,
                                int iterations, const PixelSampleRun& run = {});

// "A sample where (s,t) contributes to this pixel": the first contribution of
// technique `st` with a non-zero w f/p that lands in pixel (x, y), in samples
// firstSample, firstSample + 1, ... (at most `samples` of them, and as many
// as fit in `maxSeconds`, 0: no time limit). For t >= 2 only the pixel's own
// samples can contribute; for t <= 1 (splats) each sample index is run over
// the whole image and the first source pixel in row-major order wins.
std::optional<RegionContribution> findContribution(const Scene& scene, const RenderSettings& settings, int x, int y,
                                                   const Technique& st, uint64_t firstSample, int samples,
                                                   double maxSeconds = 0, int threads = 0);

// The value the film shows at (x, y) after the recorded iterations, summed in the film's order.
Rgb filmValue(const PixelSamples& samples, int x, int y);

}  // namespace pl
