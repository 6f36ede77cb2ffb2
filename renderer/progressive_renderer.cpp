#include "progressive_renderer.h"
#include <chrono>
#include <tbb/blocked_range.h>
#include <tbb/enumerable_thread_specific.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

namespace pl {

ProgressiveRenderer::ProgressiveRenderer(const Scene& scene, const RenderSettings& settings, bool techniqueImages,
                                         int threads)
    : scene_(scene),
      integrator_(scene, settings),
      film_(scene.camera.width(), scene.camera.height(), &integrator_.plan(), techniqueImages),
      splats_(scene.camera.height()),
      arena_(std::make_unique<tbb::task_arena>(threads > 0 ? threads : int(tbb::task_arena::automatic))) {
    if (usesMerging(settings.algorithm)) {
        merging_ = std::make_unique<VertexMerging>(scene, settings, integrator_.plan(),
                                                   double(scene.camera.width()) * scene.camera.height());
        integrator_.setMerging(merging_.get());
    }
}

ProgressiveRenderer::~ProgressiveRenderer() = default;

void ProgressiveRenderer::reset() {
    film_.reset();
    splats_.clear();
    rays_ = 0;
    shadowRays_ = 0;
    seconds_ = 0;
}

void ProgressiveRenderer::setTechniqueResolution(const TechniqueResolution& r) {
    film_.setTechniqueResolution(r);
    if (splats_.rowBlock() != film_.techniqueRowBlock())
        splats_ = SplatTiles(scene_.camera.height(), film_.techniqueRowBlock());
}

void ProgressiveRenderer::renderIteration() {
    auto t0 = std::chrono::steady_clock::now();
    const int w = scene_.camera.width();
    const uint64_t sampleIndex = film_.iterations();
    tbb::enumerable_thread_specific<BidirectionalIntegrator::Scratch> scratch;
    cancel_ = false;
    if (merging_) rays_ += merging_->prepare(sampleIndex, *arena_);  // the light subpaths first
    arena_->execute([&] {
        tbb::parallel_for(0, splats_.count(), [&](int tile) {
            auto& sc = scratch.local();
            sc.callerFlushes = true;  // the tile's shadow rays in full packets (shadow_batch.h)
            TileSink sink(film_, splats_.splats(tile));
            for (int y = splats_.firstRow(tile); y < splats_.endRow(tile); ++y) {
                if (cancel_.load(std::memory_order_relaxed)) break;
                for (int x = 0; x < w; ++x) integrator_.sample(x, y, sampleIndex, sink, sc);
            }
            integrator_.flush(sc);  // before `sink` goes
        });
    });
    for (auto& sc : scratch) {
        rays_ += sc.rays;
        shadowRays_ += sc.shadowRays;
    }
    if (cancel_) {  // the caller resets
        splats_.clear();
        return;
    }
    splats_.deposit(film_, *arena_);
    film_.endIteration(*arena_);
    seconds_ += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

}  // namespace pl
