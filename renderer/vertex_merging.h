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
    // The merges at the eye subpath z0 .. z_{nE-1} of pixel (px, py); `observer` (optional) sees each.
    void merge(int px, int py, const std::vector<PathVertex>& eye, ContributionSink& sink,
               SampleObserver* observer = nullptr) const;

    const VcmWeights& weights() const { return weights_; }
    const MergeRadius& schedule() const { return schedule_; }
    double radius() const { return radius_; }  // of the prepared iteration
    const LightVertexStore& store() const { return store_; }
    const PathClassifier& classifier() const { return classifier_; }

    // The densities of the merged path (for weights, tests and the inspector):
    // x0 .. x_{s-1} = y0 .. y_{s-1} of the stored subpath, x_{s-1} ~ z_{t-1},
    // x_s .. x_k = z_{t-2} .. z0. ez: z's BSDF towards y's incoming direction.
    void fillMergeDensities(PathDensities& d, uint32_t lightVertex, const std::vector<PathVertex>& eye, int t,
                            const BsdfEval& ez) const;

private:
    void mergeAt(int px, int py, const std::vector<PathVertex>& eye, int t, const std::vector<uint32_t>& found,
                 PathDensities& d, ContributionSink& sink, SampleObserver* observer) const;
    bool inClass(uint32_t lightVertex, const std::vector<PathVertex>& eye, int t) const;

    const Scene& scene_;
    RenderSettings settings_;
    const TechniquePlan& plan_;
    double lightPaths_;
    LightSubpathTracer tracer_;
    VcmWeights weights_;
    MergeRadius schedule_;
    double radius_ = 0.0;
    PathClassifier classifier_;
    std::optional<PathExpression> filter_;  // RenderSettings::paths
    LightVertexStore store_;
    std::vector<LightVertexChunk> chunks_;  // per tile of rows, reused
};

}  // namespace pl
