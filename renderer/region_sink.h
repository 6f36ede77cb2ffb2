// The contributions that land in a small region of pixels, each tagged with
// its source: the pixel and sample index whose subpaths made it. For t >= 2
// the source is the pixel itself; a splat (t <= 1) may come from any pixel's
// light subpath, so whoever fills a RegionSink runs the samples of the whole
// image and tells the sink, before each one, whose sample it is.
// Only what the film accepts is kept (filmAdmits, the checks of
// Film::accept), so the kept contributions are exactly the ones the film adds
// to these pixels.
#pragma once
#include <cmath>
#include <cstdint>
#include <vector>
#include "contribution.h"

namespace pl {

// Pixels [x, x + width) x [y, y + height).
struct PixelRegion {
    int x = 0, y = 0, width = 1, height = 1;
    bool contains(int px, int py) const { return px >= x && py >= y && px < x + width && py < y + height; }
    int pixels() const { return width * height; }
};

// Film::accept without its counters: finite and non-negative f/p and weight.
inline bool filmAdmits(const Contribution& c) {
    const Rgb& u = c.unweighted;
    if (!std::isfinite(u.x + u.y + u.z) || !std::isfinite(c.weight)) return false;
    return !(u.x < 0.f || u.y < 0.f || u.z < 0.f || c.weight < 0.f);
}

struct RegionContribution {
    Contribution c;                // c.x, c.y: where it landed (inside the region)
    int sourceX = 0, sourceY = 0;  // the pixel whose sample made it
    uint64_t sample = 0;           // that sample's index (= the iteration)
};

class RegionSink final : public ContributionSink {
public:
    RegionSink(const PixelRegion& region, std::vector<RegionContribution>& out) : region_(region), out_(out) {}
    void setSource(int x, int y, uint64_t sample) {
        sourceX_ = x;
        sourceY_ = y;
        sample_ = sample;
    }
    void add(const Contribution& c) override {
        if (!region_.contains(c.x, c.y)) return;
        if (!filmAdmits(c)) {
            ++rejected_;
            return;
        }
        out_.push_back({c, sourceX_, sourceY_, sample_});
    }
    uint64_t rejected() const { return rejected_; }  // NaN, Inf or negative: the film drops them too

private:
    PixelRegion region_;
    std::vector<RegionContribution>& out_;
    int sourceX_ = 0, sourceY_ = 0;
    uint64_t sample_ = 0;
    uint64_t rejected_ = 0;
};

}  // namespace pl
