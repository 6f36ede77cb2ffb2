// One sample's working state inside BidirectionalIntegrator (bpt.cpp,
// bpt_techniques.cpp, path_densities.cpp): the pixel, the subpaths, where the
// contributions go and who watches.
#pragma once
#include "bpt.h"

namespace pl {

struct BidirectionalIntegrator::Context {
    int px, py;
    Scratch& sc;
    ContributionSink& sink;
    SampleObserver* observer;
    bool needDensities;             // the explicit weights are used, or an observer shows the densities
    const RecursiveMis& mis;        // BPT's, or vertex merging's with this iteration's eta
    Sampler* roulette;              // connection roulette's random numbers (their own stream), or null: off
    PendingContributions* pending;  // shadow rays batched (shadow_batch.h), or null: each traced at once
};

// A technique's densities use the scratch's vectors while it runs (they keep
// their capacity from sample to sample) and hand them back at the end.
class LentDensities {
public:
    // Lends only when `lend` (the technique fills its densities).
    LentDensities(PathDensities& d, PathDensities& spare, bool lend) : d_(d), spare_(spare), lend_(lend) {
        if (!lend_) return;
        swapStorage();
        d_.pL.clear();
        d_.pE.clear();
        d_.delta.clear();
    }
    ~LentDensities() {
        if (lend_) swapStorage();
    }
    LentDensities(const LentDensities&) = delete;
    LentDensities& operator=(const LentDensities&) = delete;

private:
    void swapStorage() {
        d_.pL.swap(spare_.pL);
        d_.pE.swap(spare_.pE);
        d_.delta.swap(spare_.delta);
    }
    PathDensities& d_;
    PathDensities& spare_;
    bool lend_;
};

}  // namespace pl
