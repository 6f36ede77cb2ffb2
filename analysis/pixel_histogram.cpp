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

int PixelHistogram::layerOf(const Technique& st) const {
    for (size_t j = 0; j < techniques.size(); ++j)
        if (techniques[j] == st) return int(j);
    return other ? int(techniques.size()) : -1;
}

PixelHistogram pixelHistogram(const PixelSamples& s, const TechniquePlan& plan, int bins) {
    PixelHistogram h;
    h.bins = std::max(bins, 1);
    double lo = INFINITY, hi = -INFINITY;
    std::vector<double> sum(size_t(plan.slotCount()), 0.0);
    for (const RegionContribution& r : s.contributions) {
        const double v = contributionValue(r.c.weighted);
        if (!(v > 0.0) || r.c.slot < 0 || size_t(r.c.slot) >= sum.size()) continue;
        lo = std::min(lo, std::log10(v));
        hi = std::max(hi, std::log10(v));
        sum[size_t(r.c.slot)] += v;
    }
    if (lo <= hi) {
        h.log10Min = std::floor(lo);
        h.log10Max = std::max(std::ceil(hi), h.log10Min + 1.0);
        if (h.log10Max == hi) h.log10Max += 1.0;  // the largest value inside the last bin
    }
    std::vector<int> order;
    for (size_t j = 0; j < sum.size(); ++j)
        if (sum[j] > 0) order.push_back(int(j));
    std::stable_sort(order.begin(), order.end(), [&](int a, int b) { return sum[size_t(a)] > sum[size_t(b)]; });
    for (size_t i = 0; i < order.size() && i < size_t(kHistogramLayers); ++i)
        h.techniques.push_back(plan.slotTechnique(order[i]));
    h.other = order.size() > size_t(kHistogramLayers);
    h.counts.assign(size_t(h.layers()), std::vector<uint64_t>(size_t(h.bins), 0));
    for (const RegionContribution& r : s.contributions) {
        const int b = h.binOf(contributionValue(r.c.weighted));
        const int layer = r.c.slot < 0 || r.c.slot >= plan.slotCount() ? -1 : h.layerOf(r.c.technique());
        if (b < 0 || layer < 0)
            ++h.zeros;
        else
            ++h.counts[size_t(layer)][size_t(b)];
    }
    return h;
}

}  // namespace pl
