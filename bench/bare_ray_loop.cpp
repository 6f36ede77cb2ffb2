#include "bare_ray_loop.h"
#include <tbb/blocked_range.h>
#include <tbb/combinable.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>
#include <chrono>
#include <stdexcept>

namespace pl::bench {

namespace {

constexpr uint64_t kBlock = 64;  // rays per stream call and per task step

struct Counts {
    uint64_t closest = 0, shadow = 0, hits = 0, blocked = 0;
};

// Rays [begin, end) of one kind; ray i is the pool's ray i mod size.
template <class RayT, class Trace>
void traceRange(const std::vector<RayT>& pool, uint64_t begin, uint64_t end, bool streams, Trace trace) {
    RayT block[kBlock];
    for (uint64_t i = begin; i < end; i += kBlock) {
        const unsigned n = unsigned(std::min(kBlock, end - i));
        for (unsigned j = 0; j < n; ++j) block[j] = pool[(i + j) % pool.size()];
        trace(block, n, streams);
    }
}

Vec3 origin(const RTCRay& r) { return {r.org_x, r.org_y, r.org_z}; }
Vec3 direction(const RTCRay& r) { return {r.dir_x, r.dir_y, r.dir_z}; }

// The scene's few analytic spheres, then the Embree query up to the nearest
// of them, as Scene::intersect tests them (a hit if either finds one).
void traceClosest(const Scene& scene, const RayPool& pool, uint64_t b, uint64_t e, bool streams, Counts& c) {
    traceRange(pool.closest, b, e, streams, [&](RTCRayHit* rays, unsigned n, bool s) {
        RTCIntersectContext ctx;
        rtcInitIntersectContext(&ctx);
        bool sphere[kBlock];
        for (unsigned j = 0; j < n; ++j) {
            RTCRay& r = rays[j].ray;
            sphere[j] = scene.directSpheres() && scene.directSphereNearest(origin(r), direction(r), r.tnear, r.tfar);
            if (!s) rtcIntersect1(scene.embreeScene(), &ctx, &rays[j]);
        }
        if (s) rtcIntersect1M(scene.embreeScene(), &ctx, rays, n, sizeof(RTCRayHit));
        for (unsigned j = 0; j < n; ++j) c.hits += sphere[j] || rays[j].hit.geomID != RTC_INVALID_GEOMETRY_ID;
        c.closest += n;
    });
}

void traceShadow(const Scene& scene, const RayPool& pool, uint64_t b, uint64_t e, bool streams, Counts& c) {
    traceRange(pool.shadow, b, e, streams, [&](RTCRay* rays, unsigned n, bool s) {
        RTCIntersectContext ctx;
        rtcInitIntersectContext(&ctx);
        // As Scene::occluded: the spheres first; Embree traces the rays they leave (moved to the front).
        unsigned open = 0;
        for (unsigned j = 0; j < n; ++j) {
            const RTCRay& r = rays[j];
            if (scene.directSpheres() && scene.directSphereBlocks(origin(r), direction(r), r.tnear, r.tfar))
                ++c.blocked;
            else
                rays[open++] = r;
        }
        if (s && open > 0)
            rtcOccluded1M(scene.embreeScene(), &ctx, rays, open, sizeof(RTCRay));
        else
            for (unsigned j = 0; j < open; ++j) rtcOccluded1(scene.embreeScene(), &ctx, &rays[j]);
        for (unsigned j = 0; j < open; ++j) c.blocked += rays[j].tfar < 0.f;
        c.shadow += n;
    });
}

}  // namespace

BareLoopResult traceBareLoop(const Scene& scene, const RayPool& pool, uint64_t closest, uint64_t shadow, int threads,
                             bool streams) {
    if ((closest > 0 && pool.closest.empty()) || (shadow > 0 && pool.shadow.empty()))
        throw std::invalid_argument("bare ray loop: no recorded rays of a kind to trace");
    tbb::task_arena arena(threads > 0 ? threads : int(tbb::task_arena::automatic));
    tbb::combinable<Counts> counts;
    const uint64_t total = closest + shadow;
    auto t0 = std::chrono::steady_clock::now();
    // Rays [0, closest) are closest-hit rays, [closest, total) occlusion rays.
    arena.execute([&] {
        tbb::parallel_for(tbb::blocked_range<uint64_t>(0, total, 16 * kBlock), [&](const auto& r) {
            Counts& c = counts.local();
            const uint64_t split = std::clamp(closest, r.begin(), r.end());
            if (r.begin() < split) traceClosest(scene, pool, r.begin(), split, streams, c);
            if (split < r.end()) traceShadow(scene, pool, split - closest, r.end() - closest, streams, c);
        });
    });
    BareLoopResult res;
    res.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    counts.combine_each([&](const Counts& c) {
        res.closest += c.closest;
        res.shadow += c.shadow;
        res.hits += c.hits;
        res.blocked += c.blocked;
    });
    return res;
}

}  // namespace pl::bench
