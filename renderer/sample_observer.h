// Watches one sample as the integrator computes it: every technique's
// numbers as they were used (weight, estimate, densities) and both subpaths.
// The path inspector's record is one observer (path_recorder.h).
#pragma once
#include <vector>
#include "contribution.h"
#include "merge_sample.h"
#include "path_vertex.h"
#include "technique_sample.h"

namespace pl {

class VertexMerging;

class SampleObserver {
public:
    virtual ~SampleObserver() = default;
    // `added` is what the film received (weight 0 and black when occluded);
    // weightExplicit < 0 when the explicit weight was not computed.
    virtual void technique(const TechniqueSample& sample, const Contribution& added, double weight,
                           double weightExplicit) = 0;
    // One vertex merge (PPM, BPM, VCM), before subpaths(): `added` is the
    // weighted merge (the film received it when m.inClass); `merging` holds the
    // iteration's store and weights, `eye` the eye subpath z0 .. z_{nE-1}.
    virtual void merge(const MergeSample& m, const Contribution& added, const VertexMerging& merging,
                       const std::vector<PathVertex>& eye) {
        (void)m, (void)added, (void)merging, (void)eye;
    }
    virtual void subpaths(const std::vector<PathVertex>& light, const std::vector<PathVertex>& eye) = 0;
};

}  // namespace pl
