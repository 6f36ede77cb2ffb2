// Replays one sample exactly as the render made it, for the path inspector:
// the integrator and, for PPM, BPM and VCM, the sample's iteration (the light
// subpaths of every pixel for that sample index in the light vertex store,
// the radius r_i), so that the merges and the weights are the render's own.
#pragma once
#include <cstdint>
#include <memory>
#include "bpt.h"
#include "vertex_merging.h"

#include <tbb/task_arena.h>

namespace pl {

class SampleReplay {
public:
    SampleReplay(const Scene& scene, const RenderSettings& settings, int threads = 0);
    ~SampleReplay();
    // Sample `sampleIndex` of pixel (x, y) into `record`; `sink` (optional)
    // receives every contribution the film would.
    void record(int x, int y, uint64_t sampleIndex, PathRecord& record, ContributionSink* sink = nullptr);
    const BidirectionalIntegrator& integrator() const { return integrator_; }
    const VertexMerging* merging() const { return merging_.get(); }

private:
    BidirectionalIntegrator integrator_;
    std::unique_ptr<VertexMerging> merging_;
    std::unique_ptr<tbb::task_arena> arena_;
    uint64_t prepared_ = ~uint64_t(0);  // the iteration the store holds
};

}  // namespace pl
