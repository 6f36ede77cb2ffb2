// Small helpers shared by the renderer tests.
#pragma once
#include <functional>
#include <vector>
#include "renderer/bpt.h"
#include "scenes/scene_library.h"

namespace pl::test {

// Keeps every contribution it is handed.
struct CollectSink : ContributionSink {
    std::vector<Contribution> all;
    void add(const Contribution& c) override { all.push_back(c); }
};

// Calls `f` for every contribution of iterations [0, n) of every pixel, single-threaded.
inline void forEachSample(const BidirectionalIntegrator& integ, int w, int h, int iterations,
                          const std::function<void(int iteration, const Contribution&)>& f) {
    struct Sink : ContributionSink {
        const std::function<void(int, const Contribution&)>* f;
        int it = 0;
        void add(const Contribution& c) override { (*f)(it, c); }
    } sink;
    sink.f = &f;
    BidirectionalIntegrator::Scratch sc;
    for (int i = 0; i < iterations; ++i) {
        sink.it = i;
        for (int y = 0; y < h; ++y)
            for (int x = 0; x < w; ++x) integ.sample(x, y, uint64_t(i), sink, sc);
    }
}

// Mean and standard error of per-iteration values.
struct MeanSe {
    double mean = 0, se = 0;
};
inline MeanSe meanSe(const std::vector<double>& v) {
    MeanSe r;
    const double n = double(v.size());
    for (double x : v) r.mean += x;
    r.mean /= n;
    double var = 0;
    for (double x : v) var += (x - r.mean) * (x - r.mean);
    var /= (n - 1);
    r.se = std::sqrt(var / n);
    return r;
}

// Keeps the eye subpath z0 .. z_{nE-1} of the last recorded sample.
struct EyeCapture final : SampleObserver {
    std::vector<PathVertex> eye;
    void technique(const TechniqueSample&, const Contribution&, double, double) override {}
    void subpaths(const std::vector<PathVertex>&, const std::vector<PathVertex>& e) override { eye = e; }
};

}  // namespace pl::test
