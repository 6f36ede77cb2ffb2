// Progressive rendering: iteration n traces sample n of every pixel (one eye
// and one light subpath each), in parallel over rows (oneTBB), then folds the
// iteration into the film. Results do not depend on the thread count, to the
// bit: every random number is keyed by (seed, pixel, sample, dimension), and
// splats are added in a fixed order (splat_tiles.h).
#pragma once
#include <atomic>
#include <memory>
#include "bpt.h"
#include "film.h"
#include "splat_tiles.h"
#include "vertex_merging.h"

#include <tbb/task_arena.h>

namespace pl {

class ProgressiveRenderer {
public:
    ProgressiveRenderer(const Scene& scene, const RenderSettings& settings, bool techniqueImages, int threads = 0);
    ~ProgressiveRenderer();

    void renderIteration();  // one sample per pixel
    const Film& film() const { return film_; }
    Film& film() { return film_; }
    const BidirectionalIntegrator& integrator() const { return integrator_; }
    const VertexMerging* merging() const { return merging_.get(); }  // PPM, BPM, VCM; else null
    uint64_t rays() const { return rays_; }
    uint64_t shadowRays() const { return shadowRays_; }  // of rays(), the connections' visibility rays
    double seconds() const { return seconds_; }
    void reset();
    // Between iterations: which technique images to keep at which resolution
    // (Film::setTechniqueResolution).
    void setTechniqueResolution(const TechniqueResolution& r);
    // Stop request for the iteration in progress (from another thread); the
    // partial iteration is discarded.
    void cancel() { cancel_ = true; }
    // The oneTBB arena the iterations run in, for observers of its worker
    // threads (e.g. a thread priority); an observer must be destroyed before
    // this renderer.
    tbb::task_arena& arena() { return *arena_; }

private:
    const Scene& scene_;
    BidirectionalIntegrator integrator_;
    std::unique_ptr<VertexMerging> merging_;  // the light vertices of the iteration (PPM, BPM, VCM)
    Film film_;
    SplatTiles splats_;  // this iteration's splats, per tile of rows
    std::unique_ptr<tbb::task_arena> arena_;
    uint64_t rays_ = 0, shadowRays_ = 0;
    double seconds_ = 0;
    std::atomic<bool> cancel_{false};
};

}  // namespace pl
