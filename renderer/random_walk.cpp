#include "random_walk.h"
#include <limits>

namespace pl {

namespace {

constexpr float kInf = std::numeric_limits<float>::infinity();

bool finiteRgb(const Rgb& c) { return std::isfinite(c.x) && std::isfinite(c.y) && std::isfinite(c.z); }

// Fills v, the vertex a ray from prev hit, with its forward density in area measure.
void fillHitVertex(PathVertex& v, const Hit& hit, const PathVertex& prev, const WalkRay& ray) {
    v.p = hit.p;
    v.n = hit.ng;
    v.ns = hit.ns;
    v.material = hit.material;
    v.light = hit.light;
    v.uv = hit.uv;
    v.beta = ray.beta;
    const float cosHere = std::abs(glm::dot(hit.ng, ray.dir));
    // Distance between the vertices themselves, not from the offset ray origin.
    const float dist2 = prev.infinite ? 1.f : glm::dot(hit.p - prev.p, hit.p - prev.p);
    v.pdfFwd = prev.infinite ? ray.pdfW * cosHere : ray.pdfW * cosHere / dist2;
}

// Samples the next direction at v (BSDF, then Russian roulette); false ends
// the walk. Sets the reverse density of the vertex before v.
bool scatter(const Scene& scene, const WalkSettings& ws, Sampler& rng, const PathVertex& v, PathVertex& prev,
             WalkRay& ray) {
    BsdfSample bs;
    const float uL = rng.next();
    const Vec2 u = rng.next2D();
    if (!v.bsdf.sample(uL, u.x, u.y, bs)) return false;
    float cont = ws.russianRoulette ? v.bsdf.continuationProb() : 1.f;
    if (ws.russianRoulette && rng.next() >= cont) return false;
    bs.pdfFwd *= cont;
    bs.pdfRev *= cont;
    ray.beta *= bs.f * (bs.cosGen / bs.pdfFwd);
    if (!finiteRgb(ray.beta) || isBlack(ray.beta)) return false;
    // The previous vertex's reverse density: sampled from v towards it.
    if (ws.reverseDensities)
        prev.pdfRev = (prev.kind != VertexKind::Surface && ws.startIsDelta) ? 0.f : toArea(bs.pdfRev, v.p, prev);
    ray.pdfW = bs.pdfFwd;
    ray.revW = bs.pdfRev;
    ray.cosOut = std::abs(glm::dot(v.n, bs.dir));
    ray.origin = v.p;
    ray.originN = v.n;
    ray.tMin = scene.rayEpsilon(v.p);
    ray.dir = bs.dir;
    return true;
}

}  // namespace

// Flattened: every call whose body the compiler sees (with link-time
// optimisation: the scene query, the BSDF, the MIS update) is inlined here,
// even where they have other callers, as Bsdf::sample has in the GUI's lobe
// drawing. The same arithmetic, the same bits.
[[gnu::flatten]] uint64_t randomWalk(const Scene& scene, const RecursiveMis& mis, const WalkSettings& ws, Sampler& rng,
                                     WalkRay ray, std::vector<PathVertex>& path, WalkEvents& events) {
    uint64_t rays = 0;
    if (ws.maxVertices < 2) return rays;
    for (int i = 1;; ++i) {
        Hit hit;
        ++rays;
        const bool found = scene.intersect(ray.origin, ray.originN, ray.dir, ray.tMin, kInf, hit);
        const PathVertex& prev = path[size_t(i - 1)];
        events.segment(i, ray, found ? &hit : nullptr, prev);
        if (!found) break;
        PathVertex& v = path.emplace_back();  // built in place: the capacity was reserved
        fillHitVertex(v, hit, prev, ray);
        if (!(v.pdfFwd > 0.f)) {
            path.pop_back();
            break;
        }
        if (i == 1)
            events.startRecursion(v, prev, ray);
        else if (ws.reverseDensities)
            mis.extend(v, prev, toArea(1.f, v.p, prev), ray.revW, 1.0);
        else
            mis.extendNearest(v, prev, 1.0);
        const Material& mat = scene.materials[size_t(hit.material)];
        v.bsdf.init(mat, scene.diffuseAlbedo(mat, hit.uv), hit.ng, hit.ns, -ray.dir, ws.mode);
        v.delta = v.bsdf.isDelta();
        events.vertex(i, v, prev, ray);
        if (!v.bsdf.valid() || i + 1 >= ws.maxVertices) break;
        if (!scatter(scene, ws, rng, v, path[size_t(i - 1)], ray)) break;
    }
    return rays;
}

}  // namespace pl
