#include "pixel_histogram.h"
#include <algorithm>
#include <cmath>
#include "pixel_statistics.h"

namespace pl {

uint64_t PixelHistogram::binTotal(int bin) const {
    uint64_t n = 0;
    for (const auto& layer : counts) n += layer[size_t(bin)];
    return n;
}

int PixelHistogram::binOf(double v) const {
    if (!(v > 0.0)) return -1;
    const int b = int(std::floor((std::log10(v) - log10Min) / (log10Max - log10Min) * bins));
    return std::clamp(b, 0, bins - 1);
}

PixelHistogram pixelHistogram(const PixelSamples& s, const TechniquePlan& plan, int bins) {
    PixelHistogram h;
    h.bins = std::max(bins, 1);
    double lo = INFINITY, hi = -INFINITY;
    std::vector<uint64_t> perSlot(size_t(plan.slotCount()), 0);
    for (const RegionContribution& r : s.contributions) {
        const double v = contributionValue(r.c.weighted);
        if (!(v > 0.0) || r.c.slot < 0) continue;
        lo = std::min(lo, std::log10(v));
        hi = std::max(hi, std::log10(v));
        ++perSlot[size_t(r.c.slot)];
    }
    if (lo <= hi) {
        h.log10Min = std::floor(lo);
        h.log10Max = std::max(std::ceil(hi), h.log10Min + 1.0);
        if (h.log10Max == hi) h.log10Max += 1.0;  // the largest value inside the last bin
    }
    std::vector<int> layer(perSlot.size(), -1);
    for (size_t j = 0; j < perSlot.size(); ++j)
        if (perSlot[j]) {
            layer[j] = int(h.techniques.size());
            h.techniques.push_back(plan.slotTechnique(int(j)));
        }
    h.counts.assign(h.techniques.size(), std::vector<uint64_t>(size_t(h.bins), 0));
    for (const RegionContribution& r : s.contributions) {
        const int b = h.binOf(contributionValue(r.c.weighted));
        if (b < 0 || r.c.slot < 0)
            ++h.zeros;
        else
            ++h.counts[size_t(layer[size_t(r.c.slot)])][size_t(b)];
    }
    return h;
}

}  // namespace pl
