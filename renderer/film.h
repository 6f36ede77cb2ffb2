// The film: progressive accumulation of one sample per pixel per iteration,
// plus, for every active technique (s,t), its technique images:
//   weighted   - sum of w f/p (the weighted images sum to the final image),
//   unweighted - sum of f/p (the technique's own estimate of length-k light),
//   weight     - mean MIS weight over the samples where the technique had a
//                non-zero contribution.
// Each technique's images are kept at full resolution, at thumbnail
// resolution (sums over blocks of film pixels), or both, as a
// TechniqueResolution says (technique_resolution.h); a resolution a slot
// gains between iterations starts empty and counts its own iterations.
// Contributions of t >= 2 land on the sample's own pixel, which only one
// thread renders in an iteration; those of t <= 1 are splats at any pixel.
// A parallel iteration keeps its splats per tile of source rows and adds them
// in tile order (splat_tiles.h), so the sums, and every bit of the image, do
// not depend on the number of threads. Non-finite and negative samples are
// counted, never written.
#pragma once
#include <atomic>
#include <cmath>
#include <cstdint>
#include <memory>
#include <vector>
#include "contribution.h"
#include "huge_page_allocator.h"
#include "technique.h"
#include "technique_resolution.h"
#include "image.h"
#include "zeroed_buffer.h"
#include <tbb/task_arena.h>

namespace pl {

struct SampleCounters {
    uint64_t nan = 0, inf = 0, negative = 0;
};

// A splat that passed the film's checks, waiting to be added (splat_tiles.h).
struct Splat {
    uint32_t pixel = 0;  // y * width + x
    int32_t slot = -1;
    Rgb weighted{0.f}, unweighted{0.f};
    float weight = 0.f;
};

class Film {
public:
    // `plan` (may be null) gives the technique slots; technique images only
    // when `techniqueImages`, then every slot at full resolution.
    Film(int width, int height, const TechniquePlan* plan, bool techniqueImages);
    // Between iterations: allocates the buffers `r` adds (empty, counting
    // iterations from now) and frees those it drops. No effect without
    // technique images.
    void setTechniqueResolution(const TechniqueResolution& r);
    const TechniqueResolution& techniqueResolution() const { return resolution_; }
    // Rows of film pixels that share a thumbnail row: the threads that add
    // samples must split the rows at multiples of it (1 without thumbnails).
    int techniqueRowBlock() const { return thumbFactor() > 1 ? thumbFactor() : 1; }

    // Counts a non-finite or negative contribution and returns false; false
    // too for a pixel outside the film.
    bool accept(const Contribution& c);
    void addOwnPixel(const Contribution& c);  // an accepted t >= 2 contribution
    // Fills s, in place (a Splat built elsewhere and copied in stalls the copy's loads).
    void toSplat(const Contribution& c, Splat& s) const {
        s.pixel = uint32_t(size_t(c.y) * width_ + c.x);
        s.slot = int32_t(c.slot);
        s.weighted = c.weighted;
        s.unweighted = c.unweighted;
        s.weight = c.weight;
    }
    // Adds, in their order, the splats that land in pixels [begin, end); the
    // caller makes sure no other thread writes those pixels meanwhile.
    void addSplats(const std::vector<Splat>& splats, size_t begin, size_t end);
    // Folds this iteration into the running sums: on this thread, or on
    // `arena` in parallel bands of kFoldGrain values (the same numbers: each
    // value alone).
    static constexpr size_t kFoldGrain = size_t(1) << 15;  // large enough that the tasks cost nothing
    void endIteration();
    void endIteration(tbb::task_arena& arena);
    void reset();

    int width() const { return width_; }
    int height() const { return height_; }
    uint64_t iterations() const { return iterations_; }
    bool hasTechniqueImages() const { return techniqueImages_; }

    Image image() const;  // mean over iterations
    // Standard error of the mean per pixel and channel (from per-iteration values).
    Image standardError() const;
    enum class TechniqueImage { Weighted, Unweighted, Weight };
    // At full resolution; black for a slot not kept at full resolution.
    Image techniqueImage(int slot, TechniqueImage kind) const;
    // The same, each output pixel the mean of factor x factor pixels (partial
    // blocks at the right and bottom average what they cover): thumbnails.
    // Read from the thumbnail buffers when `factor` is a multiple of their
    // factor (the weight: the block's weight sum over its sample count), else
    // from the full-resolution buffer; black if the slot has neither.
    Image techniqueImage(int slot, TechniqueImage kind, int factor) const;
    // The iterations the image above averages (fewer than iterations() for a
    // resolution the slot gained during the render; 0 if it has none).
    uint64_t techniqueIterations(int slot, int factor = 1) const;
    SampleCounters counters(int slot) const;  // slot -1: all techniques
    size_t techniqueBytes() const;

private:
    void foldIteration(size_t begin, size_t end);  // components [begin, end) of this iteration into the sums
    int width_, height_;
    bool techniqueImages_;
    uint64_t iterations_ = 0;
    template <class T>
    using PixelBuffer = std::vector<T, HugePageAllocator<T>>;
    PixelBuffer<float> current_;       // this iteration, own-pixel contributions, RGB
    PixelBuffer<float> splat_;         // this iteration, splats (added in tile order), RGB
    PixelBuffer<double> sum_, sumSq_;  // over iterations, RGB
    // 8 floats per pixel: weighted RGB, unweighted RGB, weight sum, count.
    TechniqueResolution resolution_;
    std::vector<ZeroedBuffer> full_;   // per slot, width * height pixels, or empty
    std::vector<uint64_t> fullStart_;  // iterations_ when full_[slot] started
    // All slots, thumbW_ * thumbH_ pixels each: sums over factor x factor blocks.
    ZeroedBuffer thumb_;
    int thumbW_ = 0, thumbH_ = 0;
    uint64_t thumbStart_ = 0;
    int thumbFactor() const { return resolution_.thumbnailFactor; }
    enum class Source { None, Full, Thumbnail };
    Source source(int slot, int factor) const;
    std::vector<float*> fullData_;  // full_[slot].data(), for the hot path
    float* thumbData_ = nullptr;    // thumb_.data()
    void addTechnique(int slot, size_t p, const Rgb& weighted, const Rgb& unweighted, float weight);
    Image fromThumbnails(int slot, TechniqueImage kind, int factor) const;
    struct Counter {
        std::atomic<uint64_t> nan{0}, inf{0}, negative{0};
    };
    std::unique_ptr<Counter[]> counters_;
    int slots_ = 0;
};

inline bool Film::accept(const Contribution& c) {
    Counter& cnt = counters_[size_t(c.slot + 1)];
    switch (health(c)) {
    case SampleHealth::NaN: cnt.nan.fetch_add(1, std::memory_order_relaxed); return false;
    case SampleHealth::Inf: cnt.inf.fetch_add(1, std::memory_order_relaxed); return false;
    case SampleHealth::Negative: cnt.negative.fetch_add(1, std::memory_order_relaxed); return false;
    case SampleHealth::Good: break;
    }
    return c.x >= 0 && c.y >= 0 && c.x < width_ && c.y < height_;
}

}  // namespace pl
