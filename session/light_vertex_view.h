// What the scene view shows of vertex merging, copied from the renderer's
// light vertex store (light_vertex_store.h) on the render thread between
// iterations: the stored mergeable vertices of one iteration (subsampled to a
// budget), and the answer of the store's own radius query at points the user
// inspects (the vertices a merge there uses). Immutable once published.
#pragma once
#include <cstdint>
#include <vector>
#include "renderer/light_vertex_store.h"

namespace pl {

struct LightVertexPoint {
    Vec3 p{0.f};
    Vec3 n{0.f};         // the surface normal on the side the light arrived from
    Rgb beta{0.f};       // the stored throughput (the photon's power times N_L)
    uint16_t depth = 0;  // i of y_i
};

struct LightVertexCloud {
    static constexpr size_t kDefaultBudget = 200000;
    uint64_t generation = 0;               // the session's generation it was taken in
    uint64_t iteration = 0;                // the sample index whose light subpaths these are
    double radius = 0.0;                   // r of that iteration
    size_t stored = 0;                     // every vertex the store holds (y0 included)
    size_t mergeable = 0;                  // of them, the mergeable ones (surface, not purely specular)
    size_t budget = 0;                     // at most this many points
    std::vector<LightVertexPoint> points;  // min(mergeable, budget) of the mergeable ones, evenly spread
};

// The mergeable vertices of `store` (iteration `iteration`, radius r); with
// more than `budget` of them, the floor(j M / budget)-th of the M, j < budget.
LightVertexCloud takeLightVertexCloud(const LightVertexStore& store, uint64_t iteration, double radius, size_t budget);

struct MergeQuery {
    uint64_t sample = 0;   // the iteration whose store is asked
    std::vector<Vec3> at;  // the merge points (eye vertices)
    bool operator==(const MergeQuery& o) const { return sample == o.sample && at == o.at; }
};

struct MergeQueryResult {
    MergeQuery query;
    uint64_t generation = 0;  // the session's generation it was answered in
    double radius = 0.0;      // r of iteration query.sample, as the merge used it
    bool live = false;        // answered from the render's own store (the last finished iteration), else a replay
    std::vector<std::vector<LightVertexPoint>> found;  // per point of query.at: the store's query, in its order
};

// The store's query (LightVertexStore::query, radius float(r) as the merge
// passes it) at every point of `q`.
MergeQueryResult answerMergeQuery(const LightVertexStore& store, double radius, const MergeQuery& q);

}  // namespace pl
