#include "sample_replay.h"

namespace pl {

SampleReplay::SampleReplay(const Scene& scene, const RenderSettings& settings, int threads)
    : integrator_(scene, settings),
      arena_(std::make_unique<tbb::task_arena>(threads > 0 ? threads : int(tbb::task_arena::automatic))) {
    if (usesMerging(settings.algorithm)) {  // as ProgressiveRenderer: N_L = one light subpath per pixel
        merging_ = std::make_unique<VertexMerging>(scene, settings, integrator_.plan(),
                                                   double(scene.camera.width()) * scene.camera.height());
        integrator_.setMerging(merging_.get());
    }
}

SampleReplay::~SampleReplay() = default;

void SampleReplay::record(int x, int y, uint64_t sampleIndex, PathRecord& record, ContributionSink* sink) {
    if (merging_ && prepared_ != sampleIndex) {
        merging_->prepare(sampleIndex, *arena_);
        prepared_ = sampleIndex;
    }
    struct Discard : ContributionSink {
        void add(const Contribution&) override {}
    } discard;
    BidirectionalIntegrator::Scratch scratch;
    integrator_.sample(x, y, sampleIndex, sink ? *sink : discard, scratch, &record);
}

}  // namespace pl
