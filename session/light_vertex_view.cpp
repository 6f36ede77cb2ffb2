#include "light_vertex_view.h"
#include <algorithm>

namespace pl {

namespace {
LightVertexPoint pointOf(const StoredLightVertex& v) {
    return {v.p, glm::dot(v.n, v.wi) < 0.f ? -v.n : v.n, v.beta, v.depth};
}
}  // namespace

LightVertexCloud takeLightVertexCloud(const LightVertexStore& store, uint64_t iteration, double radius, size_t budget) {
    LightVertexCloud c;
    c.iteration = iteration;
    c.radius = radius;
    c.budget = budget;
    c.stored = store.vertexCount();
    c.mergeable = store.mergeableCount();
    const size_t n = std::min(c.mergeable, budget);
    c.points.reserve(n);
    for (size_t j = 0; j < n; ++j) {
        const size_t i = n == c.mergeable ? j : size_t(uint64_t(j) * c.mergeable / n);
        c.points.push_back(pointOf(store.vertex(store.mergeable(i))));
    }
    return c;
}

MergeQueryResult answerMergeQuery(const LightVertexStore& store, double radius, const MergeQuery& q) {
    MergeQueryResult r;
    r.query = q;
    r.radius = radius;
    r.found.resize(q.at.size());
    std::vector<uint32_t> found;
    for (size_t k = 0; k < q.at.size(); ++k) {
        store.query(q.at[k], float(radius), found);  // as VertexMerging::merge asks it
        for (uint32_t i : found) r.found[k].push_back(pointOf(store.vertex(i)));
    }
    return r;
}

}  // namespace pl
