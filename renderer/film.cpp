#include "film.h"
#include <algorithm>
#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

namespace pl {

Film::Film(int width, int height, const TechniquePlan* plan, bool techniqueImages)
    : width_(width), height_(height), techniqueImages_(techniqueImages && plan) {
    const size_t n = size_t(width) * height;
    current_.assign(n * 3, 0.f);
    splat_.assign(n * 3, 0.f);
    sum_.assign(n * 3, 0.0);
    sumSq_.assign(n * 3, 0.0);
    slots_ = plan ? plan->slotCount() : 0;
    counters_ = std::make_unique<Counter[]>(size_t(slots_) + 1);
    full_.resize(size_t(slots_));
    fullData_.assign(size_t(slots_), nullptr);
    fullStart_.assign(size_t(slots_), 0);
    if (techniqueImages_) setTechniqueResolution(TechniqueResolution::allFull(slots_));
}

void Film::setTechniqueResolution(const TechniqueResolution& r) {
    if (!techniqueImages_) return;
    const size_t n = size_t(width_) * height_;
    for (int slot = 0; slot < slots_; ++slot) {
        ZeroedBuffer& b = full_[size_t(slot)];
        if (r.isFull(slot) && !b.data()) {
            b = ZeroedBuffer(n * 8);
            fullStart_[size_t(slot)] = iterations_;
        } else if (!r.isFull(slot)) {
            b = ZeroedBuffer();
        }
    }
    const int f = std::max(1, r.thumbnailFactor);
    if (f != thumbFactor()) {
        thumbW_ = f > 1 ? (width_ + f - 1) / f : 0;
        thumbH_ = f > 1 ? (height_ + f - 1) / f : 0;
        thumb_ = ZeroedBuffer(size_t(slots_) * thumbW_ * thumbH_ * 8);
        thumbStart_ = iterations_;
    }
    resolution_ = r;
    resolution_.thumbnailFactor = f;
    resolution_.full.resize(size_t(slots_), false);
    for (int slot = 0; slot < slots_; ++slot) fullData_[size_t(slot)] = full_[size_t(slot)].data();
    thumbData_ = thumb_.data();
}

namespace {
// Adds one contribution to a pixel of a technique buffer.
void addTo(float* technique, const Rgb& weighted, const Rgb& unweighted, float weight) {
    technique[0] += weighted.x;
    technique[1] += weighted.y;
    technique[2] += weighted.z;
    technique[3] += unweighted.x;
    technique[4] += unweighted.y;
    technique[5] += unweighted.z;
    technique[6] += weight;
    technique[7] += 1.f;
}
void addTo(float* image, const Rgb& weighted) {
    image[0] += weighted.x;
    image[1] += weighted.y;
    image[2] += weighted.z;
}
}  // namespace

// Film pixel p: its own pixel at full resolution, its block's pixel at
// thumbnail resolution.
[[gnu::always_inline]] inline void Film::addTechnique(int slot, size_t p, const Rgb& weighted, const Rgb& unweighted,
                                                      float weight) {
    if (float* f = fullData_[size_t(slot)]) addTo(f + p * 8, weighted, unweighted, weight);
    if (thumbData_) {
        const uint32_t tf = uint32_t(thumbFactor()), x = uint32_t(p % uint32_t(width_)),
                       y = uint32_t(p / uint32_t(width_));
        const size_t q = (size_t(slot) * thumbH_ + y / tf) * thumbW_ + x / tf;
        addTo(thumbData_ + q * 8, weighted, unweighted, weight);
    }
}

void Film::addOwnPixel(const Contribution& c) {
    const size_t p = size_t(c.y) * width_ + c.x;
    addTo(&current_[p * 3], c.weighted);
    if (techniqueImages_ && c.slot >= 0) addTechnique(c.slot, p, c.weighted, c.unweighted, c.weight);
}

void Film::addSplats(const std::vector<Splat>& splats, size_t begin, size_t end) {
    for (const Splat& s : splats) {
        if (s.pixel < begin || s.pixel >= end) continue;
        addTo(&splat_[size_t(s.pixel) * 3], s.weighted);
        if (techniqueImages_ && s.slot >= 0) addTechnique(s.slot, s.pixel, s.weighted, s.unweighted, s.weight);
    }
}

void Film::foldIteration(size_t begin, size_t end) {
    for (size_t i = begin; i < end; ++i) {
        double v = double(current_[i]) + splat_[i];
        sum_[i] += v;
        sumSq_[i] += v * v;
        current_[i] = splat_[i] = 0.f;
    }
}

void Film::endIteration() {
    foldIteration(0, current_.size());
    ++iterations_;
}

void Film::endIteration(tbb::task_arena& arena) {
    arena.execute([&] {
        tbb::parallel_for(tbb::blocked_range<size_t>(0, current_.size(), kFoldGrain),
                          [&](const tbb::blocked_range<size_t>& r) { foldIteration(r.begin(), r.end()); });
    });
    ++iterations_;
}

void Film::reset() {
    std::fill(current_.begin(), current_.end(), 0.f);
    std::fill(splat_.begin(), splat_.end(), 0.f);
    std::fill(sum_.begin(), sum_.end(), 0.0);
    std::fill(sumSq_.begin(), sumSq_.end(), 0.0);
    for (ZeroedBuffer& b : full_) b.zero();
    thumb_.zero();
    std::fill(fullStart_.begin(), fullStart_.end(), 0);
    thumbStart_ = 0;
    for (int i = 0; i <= slots_; ++i) counters_[i].nan = counters_[i].inf = counters_[i].negative = 0;
    iterations_ = 0;
}

Image Film::image() const {
    Image img(width_, height_);
    const double inv = iterations_ ? 1.0 / double(iterations_) : 0.0;
    for (size_t i = 0; i < sum_.size(); ++i) img.rgb[i] = float(sum_[i] * inv);
    return img;
}

Image Film::standardError() const {
    Image img(width_, height_);
    const double n = double(iterations_);
    if (n < 2) return img;
    for (size_t i = 0; i < sum_.size(); ++i) {
        double mean = sum_[i] / n;
        double var = std::max(0.0, (sumSq_[i] / n - mean * mean) * n / (n - 1));
        img.rgb[i] = float(std::sqrt(var / n));
    }
    return img;
}

Film::Source Film::source(int slot, int factor) const {
    if (!techniqueImages_ || slot < 0 || slot >= slots_) return Source::None;
    const int tf = thumbFactor();
    if (tf > 1 && factor >= tf && factor % tf == 0) return Source::Thumbnail;
    return full_[size_t(slot)].data() ? Source::Full : Source::None;
}

uint64_t Film::techniqueIterations(int slot, int factor) const {
    switch (source(slot, std::max(1, factor))) {
    case Source::Full: return iterations_ - fullStart_[size_t(slot)];
    case Source::Thumbnail: return iterations_ - thumbStart_;
    case Source::None: break;
    }
    return 0;
}

Image Film::techniqueImage(int slot, TechniqueImage kind) const {
    Image img(width_, height_);
    if (source(slot, 1) != Source::Full) return img;
    const size_t n = size_t(width_) * height_;
    const float* t = full_[size_t(slot)].data();
    const uint64_t iterations = techniqueIterations(slot, 1);
    const float inv = iterations ? 1.f / float(iterations) : 0.f;
    for (size_t p = 0; p < n; ++p) {
        const float* v = &t[p * 8];
        for (int c = 0; c < 3; ++c) {
            switch (kind) {
            case TechniqueImage::Weighted: img.rgb[p * 3 + c] = v[c] * inv; break;
            case TechniqueImage::Unweighted: img.rgb[p * 3 + c] = v[3 + c] * inv; break;
            case TechniqueImage::Weight: img.rgb[p * 3 + c] = v[7] > 0.f ? v[6] / v[7] : 0.f; break;
            }
        }
    }
    return img;
}

Image Film::techniqueImage(int slot, TechniqueImage kind, int factor) const {
    if (factor <= 1) return techniqueImage(slot, kind);
    if (source(slot, factor) == Source::Thumbnail) return fromThumbnails(slot, kind, factor);
    const int w = (width_ + factor - 1) / factor, h = (height_ + factor - 1) / factor;
    Image img(w, h);
    if (source(slot, factor) != Source::Full) return img;
    const float* t = full_[size_t(slot)].data();
    const uint64_t iterations = techniqueIterations(slot, factor);
    const float inv = iterations ? 1.f / float(iterations) : 0.f;
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            Rgb sum(0.f);
            int n = 0;
            for (int j = y * factor; j < std::min(height_, (y + 1) * factor); ++j)
                for (int i = x * factor; i < std::min(width_, (x + 1) * factor); ++i, ++n) {
                    const float* v = &t[(size_t(j) * width_ + i) * 8];
                    switch (kind) {
                    case TechniqueImage::Weighted: sum += Rgb(v[0] * inv, v[1] * inv, v[2] * inv); break;
                    case TechniqueImage::Unweighted: sum += Rgb(v[3] * inv, v[4] * inv, v[5] * inv); break;
                    case TechniqueImage::Weight: sum += Rgb(v[7] > 0.f ? v[6] / v[7] : 0.f); break;
                    }
                }
            img.set(x, y, sum / float(n));
        }
    return img;
}

// An output pixel covers r x r thumbnail pixels (r = factor / thumbnail
// factor): the sums of their blocks over the film pixels they cover and the
// iterations (weighted, unweighted), or over the samples (weight).
Image Film::fromThumbnails(int slot, TechniqueImage kind, int factor) const {
    const int r = factor / thumbFactor(), w = (thumbW_ + r - 1) / r, h = (thumbH_ + r - 1) / r;
    Image img(w, h);
    const float* t = thumb_.data() + size_t(slot) * thumbW_ * thumbH_ * 8;
    const double iterations = double(techniqueIterations(slot, factor));
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            double v[8] = {0, 0, 0, 0, 0, 0, 0, 0};
            for (int j = y * r; j < std::min(thumbH_, (y + 1) * r); ++j)
                for (int i = x * r; i < std::min(thumbW_, (x + 1) * r); ++i)
                    for (int c = 0; c < 8; ++c) v[c] += t[(size_t(j) * thumbW_ + i) * 8 + c];
            const int x0 = x * factor, y0 = y * factor;
            const double pixels = double(std::min(width_, x0 + factor) - x0) * (std::min(height_, y0 + factor) - y0);
            const double inv = iterations > 0 ? 1.0 / (pixels * iterations) : 0.0;
            const int off = kind == TechniqueImage::Unweighted ? 3 : 0;
            if (kind == TechniqueImage::Weight)
                img.set(x, y, Rgb(v[7] > 0 ? float(v[6] / v[7]) : 0.f));
            else
                img.set(x, y, Rgb(float(v[off] * inv), float(v[off + 1] * inv), float(v[off + 2] * inv)));
        }
    return img;
}

SampleCounters Film::counters(int slot) const {
    SampleCounters out;
    for (int i = 0; i <= slots_; ++i) {
        if (slot >= 0 && i != slot + 1) continue;
        out.nan += counters_[i].nan;
        out.inf += counters_[i].inf;
        out.negative += counters_[i].negative;
    }
    return out;
}

size_t Film::techniqueBytes() const {
    size_t n = thumb_.size();
    for (const ZeroedBuffer& b : full_) n += b.size();
    return n * sizeof(float);
}

}  // namespace pl
