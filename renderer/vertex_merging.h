// Vertex merging (Georgiev et al. 2012; Hachisuka et al. 2012): each
// iteration first traces one light subpath per pixel and stores its
// vertices (light_vertex_store.h); each eye vertex z_{t-1} that is not
// purely specular then merges with every stored light vertex y_{s-1} within
// the radius r (merge_radius.h), a path of length k = s + t - 2 whose
// estimate is the photon-mapping one with a disk kernel,
//   f/p = beta(z_{t-1}) fs(z_{t-1}; wi_y) beta(y_{s-1}) / (pi r^2 N_L),
// weighted by the VCM weights (mis_vcm.h). A merge lands on the eye sample's
// own pixel, so it is as deterministic as the t >= 2 connections. With a
// path expression (RenderSettings::paths) a merge reaches the film only when
// its merged path's class matches (PathClassifier::matchesMerge); an
// observer (sample_observer.h) sees every merge with its numbers.
#pragma once
#include <cstdint>
#include <optional>
#include <vector>
#include "contribution.h"
#include "light_subpath.h"
#include "light_vertex_store.h"
#include "merge_radius.h"
#include "mis_recursive.h"
#include "mis_vcm.h"
#include "path_class.h"
#include "path_expression.h"
#include "sample_observer.h"
#include "scene.h"

#include <tbb/task_arena.h>

namespace pl {

class VertexMerging {
public:
    VertexMerging(const Scene& scene, const RenderSettings& settings, const TechniquePlan& plan, double lightPaths);

    // Before iteration `sampleIndex` (0, 1, ...) renders its eye subpaths:
    // the light subpaths of every pixel, the store, the radius r_{sampleIndex+1}.
    // Returns the rays traced.
    uint64_t prepare(uint64_t sampleIndex, tbb::task_arena& arena);
    // The merges at the eye subpath z0 .. z_{nE-1} of pixel (px, py); found
    // and d: the caller's working memory (no allocation per sample);
    // `observer` (optional) sees each merge.
    void merge(int px, int py, const std::vector<PathVertex>& eye, ContributionSink& sink, std::vector<uint32_t>& found,
               PathDensities& d, SampleObserver* observer = nullptr) const;
    // The stored light subpath of `pixel` (y * width + x), y0 .. y_{n-1} with
    // n <= maxVertices, as the walk traced it (the BSDFs rebuilt), for the
    // connections; pDirect0: y0's density under light sampling from y1.
    void lightSubpath(uint64_t pixel, int maxVertices, std::vector<PathVertex>& y, double& pDirect0) const;

    const VcmWeights& weights() const { return weights_; }
    // The recursive MIS quantities of this iteration (eta = pi r^2 N_L), for
    // the light subpaths stored here and for the eye subpaths.
    const RecursiveMis& recursiveMis() const { return recursiveMis_; }
    // The merges' weights: recursive (all techniques on, no --explicit-mis) or explicit.
    bool usesRecursiveMis() const { return recursive_; }
    // For tests: the recursion with dVM not divided by eta (deliberately wrong).
    void setWrongDvmWithoutEta(bool on) { wrongDvm_ = on; }
    const MergeRadius& schedule() const { return schedule_; }
    double radius() const { return radius_; }  // of the prepared iteration
    const LightVertexStore& store() const { return store_; }
    const PathClassifier& classifier() const { return classifier_; }

    // The densities of the merged path (for weights, tests and the inspector):
    // x0 .. x_{s-1} = y0 .. y_{s-1} of the stored subpath, x_{s-1} ~ z_{t-1},
    // x_s .. x_k = z_{t-2} .. z0. ez: z's BSDF towards y's incoming direction.
    void fillMergeDensities(PathDensities& d, uint32_t lightVertex, const std::vector<PathVertex>& eye, int t,
                            const BsdfEval& ez) const;

    // The recursive weight of the merge of stored light vertex `lightVertex`
    // at eye vertex z (ez: z's BSDF towards the light vertex's incoming
    // direction), as the merges use it when usesRecursiveMis().
    double mergeWeightRecursive(const PathVertex& z, const BsdfEval& ez, uint32_t lightVertex) const;

private:
    double recursiveWeight(const PathVertex& z, const BsdfEval& ez, const MergeableVertex& y) const;
    void mergeAt(int px, int py, const std::vector<PathVertex>& eye, int t, const std::vector<uint32_t>& found,
                 PathDensities& d, ContributionSink& sink, SampleObserver* observer) const;
    bool inClass(uint32_t lightVertex, const std::vector<PathVertex>& eye, int t) const;

    const Scene& scene_;
    RenderSettings settings_;
    const TechniquePlan& plan_;
    double lightPaths_;
    LightSubpathTracer tracer_;
    VcmWeights weights_;
    RecursiveMis recursiveMis_;
    bool recursive_ = false;
    bool wrongDvm_ = false;
    MergeRadius schedule_;
    double radius_ = 0.0;
    PathClassifier classifier_;
    std::optional<PathExpression> filter_;  // RenderSettings::paths
    LightVertexStore store_;
    std::vector<LightVertexChunk> chunks_;  // per tile of rows, reused
};

}  // namespace pl
