// Which technique carries a pixel, and which would be noisy alone: per
// technique (s,t), its weighted mean at the pixel under each MIS heuristic
// (the grid at one pixel; each heuristic's means sum to its pixel value) and
// its unweighted estimate f/p with the standard error (the same under every
// heuristic: f/p does not depend on the weights). Built from one
// PixelStatistics per heuristic, each from its own run with that heuristic.
#pragma once
#include <vector>
#include "pixel_statistics.h"

namespace pl {

struct TechniqueBreakdown {
    std::vector<MisHeuristic> heuristics;
    std::vector<double> totals;  // the pixel's value under each heuristic
    struct Row {
        Technique st;
        std::vector<double> weighted;  // per heuristic
        double unweighted = 0, unweightedStdError = 0;
    };
    std::vector<Row> rows;  // techniques with a non-zero contribution under some heuristic
};

TechniqueBreakdown techniqueBreakdown(const std::vector<PixelStatistics>& perHeuristic);

}  // namespace pl
