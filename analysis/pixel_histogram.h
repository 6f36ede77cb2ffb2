// The distribution of a pixel's contributions (pixel_samples.h) on a log
// axis, stacked by technique: bin b counts the weighted contributions whose
// value v (channel mean, > 0) has log10 v in [lo + b d, lo + (b + 1) d),
// d = (hi - lo) / bins; lo and hi are whole decades around the smallest
// and largest value. Zero contributions (occluded connections are not even
// recorded; zero-weight ones are) cannot go on a log axis and are counted apart.
#pragma once
#include <cstdint>
#include <vector>
#include "pixel_samples.h"
#include "renderer/technique.h"

namespace pl {

// The layers: the kLayers techniques with the largest weighted sums at the
// pixel, then (when more techniques contribute) one layer "other" for the rest.
constexpr int kHistogramLayers = 7;

struct PixelHistogram {
    double log10Min = 0, log10Max = 1;  // the axis, in decades
    int bins = 0;
    std::vector<Technique> techniques;  // the named layers, largest sum first
    bool other = false;                 // a last layer holds every other technique
    int layers() const { return int(techniques.size()) + (other ? 1 : 0); }
    int layerOf(const Technique& st) const;     // -1: none (no positive contribution)
    std::vector<std::vector<uint64_t>> counts;  // [layer][bin], layers() of them
    uint64_t zeros = 0;
    uint64_t binTotal(int bin) const;
    double binLow(int bin) const { return log10Min + (log10Max - log10Min) * bin / bins; }  // log10 of its left edge
    int binOf(double value) const;                                                          // -1 for value <= 0
};

PixelHistogram pixelHistogram(const PixelSamples& samples, const TechniquePlan& plan, int bins = 40);

}  // namespace pl
