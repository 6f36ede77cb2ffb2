// Bidirectional path tracing with every (s,t) technique and MIS (Veach 1997,
// ch. 10; the lecture's "BPT implementation in practice"):
//   1. sample a light subpath y0 .. y_{nL-1} (y0 on a light),
//   2. sample an eye subpath z0 .. z_{nE-1} (z0 on the camera),
//   3. connect every prefix y0..y_{s-1} with every z_{t-1}..z0: the path
//      x = y0 .. y_{s-1} z_{t-1} .. z0 of length k = s + t - 1 is one sample
//      of technique (s,t), weighted by MIS.
// Path tracing and light tracing are the same estimator with fewer techniques:
// PT = {s <= 1, t >= 2}, LT = {t <= 1}.
#pragma once
#include <cstdint>
#include <string>
#include <vector>
#include "mis.h"
#include "path_record.h"
#include "path_vertex.h"
#include "scene.h"
#include "technique.h"

namespace pl {

enum class Algorithm { PT, LT, BPT };
const char* algorithmName(Algorithm a);

struct RenderSettings {
    Algorithm algorithm = Algorithm::BPT;
    MisHeuristic heuristic = MisHeuristic::Power;
    int maxLength = 10;            // k = 1 .. maxLength segments
    bool russianRoulette = false;  // its probability is part of every pdf
    uint64_t seed = 1;
    std::string techniques = "all";  // TechniqueMask::parse syntax, intersected with the algorithm's set
    bool explicitMis = false;        // use the explicit weights even when the recursive ones apply
};

// The techniques the algorithm uses, intersected with the user's list.
TechniqueMask techniqueMask(const RenderSettings& settings);

// One weighted sample of one technique, as handed to the film.
struct Contribution {
    Technique st;
    int slot = -1;          // TechniquePlan slot
    int x = 0, y = 0;       // pixel (t <= 1: the splat's pixel)
    Rgb weighted{0.f};      // w * f / p
    Rgb unweighted{0.f};    // f / p
    float weight = 0.f;     // w
    bool splat = false;     // t <= 1: lands on another pixel than the sample's own
};

class ContributionSink {
public:
    virtual ~ContributionSink() = default;
    virtual void add(const Contribution& c) = 0;
};

class BidirectionalIntegrator {
public:
    // Per-thread working memory.
    struct Scratch {
        std::vector<PathVertex> light, eye;
        double lightPDirect0 = 0.0;  // density of y0 under direct sampling from y1
        uint64_t rays = 0;
    };

    BidirectionalIntegrator(const Scene& scene, const RenderSettings& settings);

    const TechniquePlan& plan() const { return plan_; }
    const RenderSettings& settings() const { return settings_; }
    bool usesRecursiveMis() const { return recursive_; }
    // Which techniques the recursive weights sum over: all (BPT), or the
    // algorithm's own when the user left the list at "all" (PT: s <= 1, LT: t <= 1).
    double lightPathsPerIteration() const { return lightPaths_; }

    // Sample `sampleIndex` of pixel (x, y): one light and one eye subpath and
    // every active technique. `record` (optional) receives every number used.
    void sample(int x, int y, uint64_t sampleIndex, ContributionSink& sink, Scratch& scratch,
                PathRecord* record = nullptr) const;

private:
    struct Connection;
    void traceLight(class CounterRng& rng, Scratch& sc, ContributionSink& sink, PathRecord* rec) const;
    void traceEye(class CounterRng& rng, int px, int py, Scratch& sc, ContributionSink& sink, PathRecord* rec) const;
    void connect(class CounterRng& rng, int px, int py, Scratch& sc, ContributionSink& sink, PathRecord* rec) const;
    void finish(Connection& c, ContributionSink& sink, PathRecord* rec) const;

    const Scene& scene_;
    const Camera& camera_;
    RenderSettings settings_;
    TechniquePlan plan_;
    MisConfig mis_;
    bool recursive_ = true;
    Algorithm misTechniques_ = Algorithm::BPT;
    double lightPaths_ = 1.0;
};

}  // namespace pl
