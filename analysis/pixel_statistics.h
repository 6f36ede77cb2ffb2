// Statistics of the contributions recorded at a pixel (pixel_samples.h), per
// technique (s,t). A contribution's value is the mean of its three channels.
// With R the region's pixels and N the iterations, technique (s,t)'s value in
// iteration i is X_st,i = (1/|R|) sum of its weighted contributions landing
// in R in iteration i, and the pixel's X_i = sum_st X_st,i (its sample):
//   mean_st     = (1/N) sum_i X_st,i          (the weighted technique image)
//   variance_st = sample variance of X_st,i   (n - 1 in the denominator)
//   share_st    = Cov(X_st, X) / Var(X)       (the shares sum to 1; a
//                 technique correlated against the others can have a negative share)
// and the same for the unweighted f/p sums U_st,i (the technique's own
// estimate; its standard error sqrt(Var(U_st) / N)).
#pragma once
#include <cstdint>
#include <vector>
#include "pixel_samples.h"
#include "renderer/technique.h"

namespace pl {

inline double contributionValue(const Rgb& c) { return (double(c.x) + c.y + c.z) / 3.0; }

struct TechniqueStatistics {
    Technique st;
    int slot = -1;
    uint64_t count = 0;     // non-zero contributions
    Rgb mean{0.f};          // weighted, per iteration and region pixel
    double value = 0;       // mean_st of the channel mean
    double variance = 0;    // of X_st,i
    double share = 0;       // of Var(X)
    double max = 0;         // the largest single weighted contribution (channel mean)
    int maxIndex = -1;      // into PixelSamples::contributions, -1 when none
    double unweighted = 0;  // mean of U_st,i
    double unweightedStdError = 0;
};

struct PixelStatistics {
    PixelRegion region;
    int iterations = 0;
    MisHeuristic heuristic = MisHeuristic::Power;
    Rgb total{0.f};                               // the film's value (region: mean of the pixels' film values)
    std::vector<Rgb> pixels;                      // filmValue() of each region pixel, row-major
    double value = 0, variance = 0;               // of the pixel samples X_i
    std::vector<TechniqueStatistics> techniques;  // one per plan slot
    std::vector<int> largest;                     // indices of the largest contributions, largest first
};

PixelStatistics pixelStatistics(const PixelSamples& samples, const TechniquePlan& plan, int largestCount = 10);

}  // namespace pl
