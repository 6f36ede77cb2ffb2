// Bidirectional path tracing with every (s,t) technique and MIS (Veach's
// thesis, ch. 10; the lecture "Path integral & bidirectional path tracing"):
//   1. walk from the light: a light subpath y0 .. y_{nL-1} (y0 on a light),
//   2. walk from the eye: an eye subpath z0 .. z_{nE-1} (z0 on the camera),
//   3. every technique over the prefixes y0..y_{s-1} and suffixes z_{t-1}..z0:
//      the path x = y0 .. y_{s-1} z_{t-1} .. z0 of length k = s + t - 1 is one
//      sample of technique (s,t),
//   4. the combination: each sample weighted by MIS and added to the film.
// The techniques, one function each (bpt_techniques.cpp):
//   s = 0  eyeHitsLight         the eye subpath hits a light by itself
//   t = 0  lightHitsLens        the light subpath enters a thin lens
//   s = 1  nextEventEstimation  a point sampled on a light, connected to z_{t-1}
//   s,t>=2 connectVertices      y_{s-1} connected to z_{t-1}
//   t = 1  splatToCamera        y_{s-1} connected to a point on the lens
// Path tracing and light tracing are the same estimator with fewer
// techniques (render_settings.h).
#pragma once
#include <cstdint>
#include <vector>
#include "connection_roulette.h"
#include "contribution.h"
#include "mis_recursive.h"
#include "path_class.h"
#include "path_expression.h"
#include "path_record.h"
#include "path_vertex.h"
#include "pending_contributions.h"
#include "random_walk.h"
#include "render_settings.h"
#include "sampler.h"
#include "sample_observer.h"
#include "scene.h"
#include "technique.h"
#include "technique_sample.h"

namespace pl {

class VertexMerging;

class BidirectionalIntegrator {
public:
    // Per-thread working memory.
    struct Scratch {
        std::vector<PathVertex> light, eye;  // y0 .. y_{nL-1}, z0 .. z_{nE-1}
        double lightPDirect0 = 0.0;          // density of y0 under light sampling from y1
        uint64_t rays = 0;                   // every ray: the walks' closest hits and the connections' visibility
        uint64_t shadowRays = 0;             // of those, the connections' visibility rays
        PathDensities spareDensities;        // storage a technique's densities borrow (no allocation per sample)
        PendingContributions pending;        // contributions waiting for their shadow rays (no observer)
        bool callerFlushes = false;          // sample() leaves them for flush() until enough wait
        std::vector<uint32_t> mergeFound;    // the light vertices a merge query found
    };

    BidirectionalIntegrator(const Scene& scene, const RenderSettings& settings);

    const TechniquePlan& plan() const { return plan_; }
    const RenderSettings& settings() const { return settings_; }
    // The recursive weights sum over all techniques of the algorithm (BPT, or
    // PT's and LT's own sets); any other technique list uses the explicit ones.
    bool usesRecursiveMis() const { return recursive_; }
    // Only paths of this class reach the film (RenderSettings::paths), or null.
    const PathExpression* pathFilter() const { return hasPathFilter_ ? &pathFilter_ : nullptr; }
    const PathClassifier& classifier() const { return classifier_; }
    // Connection roulette's threshold tau (connection_roulette.h; off when
    // RenderSettings::connectionRoulette is 0).
    const ConnectionRoulette& connectionRoulette() const { return roulette_; }
    // Vertex merging (PPM, BPM, VCM): merges at the eye vertices and its MIS
    // weights for the connections; null: none (vertex_merging.h).
    void setMerging(const VertexMerging* merging) { merging_ = merging; }

    // Sample `sampleIndex` of pixel (x, y): one light and one eye subpath and
    // every active technique. `record` (optional) receives every number used.
    void sample(int x, int y, uint64_t sampleIndex, ContributionSink& sink, Scratch& scratch,
                PathRecord* record = nullptr) const;
    void sample(int x, int y, uint64_t sampleIndex, ContributionSink& sink, Scratch& scratch,
                SampleObserver* observer) const;
    // Traces the shadow rays still waiting in `scratch` and adds their contributions
    // (needed after sample() only with Scratch::callerFlushes).
    void flush(Scratch& scratch) const { scratch.pending.flush(scene_); }

private:
    struct Context;  // one sample's pixel, memory, sink and observer
    class LightWalk;
    class EyeWalk;

    void walkFromLight(Sampler& rng, Context& ctx) const;
    void walkFromEye(Sampler& rng, Context& ctx) const;
    // The techniques (bpt_techniques.cpp).
    void eyeHitsLight(int t, const Vec3& dir, const PathVertex& prev, Context& ctx) const;
    void eyeHitsEnvironment(int t, const WalkRay& ray, Context& ctx) const;
    void weighEyeHit(TechniqueSample& c, const PathVertex& z, const RadianceQuery& q, float pick, double pL1,
                     const Vec3& from, Context& ctx) const;
    void lightHitsLens(int s, const WalkRay& ray, float tMax, const Light& light, Context& ctx) const;
    void nextEventEstimation(Sampler& rng, int t, Context& ctx) const;
    void connectVertices(int s, int t, Context& ctx) const;
    void splatToCamera(int s, float u1, float u2, Context& ctx) const;
    void splatFactors(TechniqueSample& c, const PathVertex& y, const Light* L0, float weOverLens) const;
    // Connection roulette before c's shadow ray: true when it is to be traced.
    bool traceShadowRay(TechniqueSample& c, Context& ctx) const;
    // The image's mean pixel luminance from a few fixed samples (connection roulette's scale).
    double estimateMeanPixel() const;
    // c's visibility: its segment a - b queued in the sample's batch (returns its
    // index), or traced now (with an observer, or vertex merging: returns -1).
    int shadowRay(TechniqueSample& c, const Vec3& a, const Vec3& na, const Vec3& b, const Vec3& nb, Context& ctx) const;
    // The combination: the MIS weight, the film (after the shadow ray `ray`, if queued), the observer.
    void combine(TechniqueSample& c, Context& ctx, int ray = -1) const;

    // pL / pE of x0..xk from the two subpaths (path_densities.cpp).
    void fillDensities(PathDensities& d, int s, int t, const Context& ctx) const;
    void fillEyeHitDensities(PathDensities& d, int k, double pL0, double pL1, double pDirect0,
                             const Context& ctx) const;
    // Russian roulette's continuation probability at v (1 without it).
    // N_L: light subpaths per iteration, one per pixel (docs/notation.md, "Light paths per iteration").
    double lightPaths() const { return recursiveMis_.lightPaths(); }
    float continuation(const PathVertex& v) const {
        return settings_.russianRoulette ? v.bsdf.continuationProb() : 1.f;
    }

    const Scene& scene_;
    const Camera& camera_;
    RenderSettings settings_;
    TechniquePlan plan_;
    MisConfig mis_;
    RecursiveMis recursiveMis_;
    bool recursive_ = true;
    bool lensHitsPossible_ = false;  // some (s, 0) technique is active (a thin lens)
    PathClassifier classifier_;
    PathExpression pathFilter_;
    bool hasPathFilter_ = false;
    const VertexMerging* merging_ = nullptr;
    ConnectionRoulette roulette_;
};

}  // namespace pl
