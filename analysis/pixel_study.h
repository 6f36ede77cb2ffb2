// Everything the per-pixel sample explorer shows, from one request: the
// recorded contributions under the chosen heuristic, their statistics and
// histogram, and (optionally) the technique breakdown under balance, power
// and uniform weights, each from its own run (3x the cost).
#pragma once
#include "pixel_histogram.h"
#include "pixel_samples.h"
#include "pixel_statistics.h"
#include "technique_breakdown.h"

namespace pl {

// Pixels x iterations at most: every contribution is kept (sizeof(RegionContribution)
// = 72 bytes, a few per pixel sample), e.g. 1 pixel x 65536 or 8x8 x 32768.
constexpr int kMaxPixelSamples = 1 << 21;

struct PixelStudyRequest {
    RenderSettings settings;
    PixelRegion region;
    int iterations = 64;
    bool compareHeuristics = false;
    int largest = 10;  // how many of the largest contributions to list
    int bins = 40;     // histogram bins
};

struct PixelStudy {
    PixelStudyRequest request;
    PixelSamples samples;  // under request.settings.heuristic
    PixelStatistics statistics;
    PixelHistogram histogram;
    TechniqueBreakdown breakdown;  // the chosen heuristic alone unless compareHeuristics
    bool complete = false;         // false when cancelled
    double seconds = 0;            // all runs
};

// Throws std::invalid_argument for a region outside the image, iterations <= 0
// or more than kMaxPixelSamples pixel samples.
// `run.progress` receives the iterations done over all runs (iterations x runs in all).
PixelStudy studyPixel(const Scene& scene, const PixelStudyRequest& request, const PixelSampleRun& run = {});

}  // namespace pl
