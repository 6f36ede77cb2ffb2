#include "random_ray_loop.h"
#include <embree3/rtcore.h>
#include <tbb/blocked_range.h>
#include <tbb/combinable.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>
#include <algorithm>
#include <chrono>
#include <stdexcept>
#include "renderer/rng.h"
#include "renderer/sampling.h"

namespace pl::bench {

namespace {

constexpr uint64_t kBlock = 1024;  // rays per task step (one generator each)

// The scene's surfaces by area: triangles of every mesh, then the spheres.
struct Surfaces {
    std::vector<Vec3> a, e1, e2;  // triangles: a + u e1 + v e2
    std::vector<double> cdf;      // over triangles, then spheres
    std::vector<const Sphere*> spheres;

    explicit Surfaces(const Scene& scene) {
        double acc = 0;
        for (const Mesh& m : scene.meshes)
            for (const auto& t : m.triangles) {
                a.push_back(m.positions[t.x]);
                e1.push_back(m.positions[t.y] - m.positions[t.x]);
                e2.push_back(m.positions[t.z] - m.positions[t.x]);
                acc += 0.5 * glm::length(glm::cross(e1.back(), e2.back()));
                cdf.push_back(acc);
            }
        for (const Sphere& s : scene.spheres) {
            spheres.push_back(&s);
            acc += 4.0 * 3.14159265358979 * double(s.radius) * double(s.radius);
            cdf.push_back(acc);
        }
        if (!(acc > 0)) throw std::invalid_argument("random ray loop: the scene has no surface area");
        for (double& c : cdf) c /= acc;
    }

    // A uniformly random point by area.
    Vec3 point(CounterRng& rng) const {
        const double u = rng.next();
        const size_t i = std::min(size_t(std::upper_bound(cdf.begin(), cdf.end(), u) - cdf.begin()), cdf.size() - 1);
        if (i >= a.size()) {
            const Sphere& s = *spheres[i - a.size()];
            return s.center + s.radius * sampleUniformSphere(rng.next(), rng.next());
        }
        float b1 = rng.next(), b2 = rng.next();
        if (b1 + b2 > 1.f) b1 = 1.f - b1, b2 = 1.f - b2;
        return a[i] + b1 * e1[i] + b2 * e2[i];
    }
};

struct Counts {
    uint64_t closest = 0, shadow = 0, hits = 0, blocked = 0;
};

void closestRay(const Scene& scene, const Surfaces& surf, CounterRng& rng, Counts& c) {
    const Vec3 o = surf.point(rng), d = sampleUniformSphere(rng.next(), rng.next());
    RTCIntersectContext ctx;
    rtcInitIntersectContext(&ctx);
    RTCRayHit rh{};
    rh.ray.org_x = o.x, rh.ray.org_y = o.y, rh.ray.org_z = o.z;
    rh.ray.dir_x = d.x, rh.ray.dir_y = d.y, rh.ray.dir_z = d.z;
    rh.ray.tnear = scene.rayEpsilon(o);
    rh.ray.tfar = INFINITY;
    rh.ray.mask = ~0u;
    rh.hit.geomID = rh.hit.instID[0] = RTC_INVALID_GEOMETRY_ID;
    // As Scene::intersect: the spheres first, then Embree up to the nearest of them.
    const bool sphere = scene.directSpheres() && scene.directSphereNearest(o, d, rh.ray.tnear, rh.ray.tfar);
    rtcIntersect1(scene.embreeScene(), &ctx, &rh);
    c.hits += sphere || rh.hit.geomID != RTC_INVALID_GEOMETRY_ID;
    ++c.closest;
}

void shadowRay(const Scene& scene, const Surfaces& surf, CounterRng& rng, Counts& c) {
    const Vec3 o = surf.point(rng), b = surf.point(rng);
    const float len = glm::length(b - o), ea = scene.rayEpsilon(o), eb = scene.rayEpsilon(b);
    ++c.shadow;
    if (!(len > ea + eb)) return;  // as Scene::visible: too short to be blocked
    const Vec3 d = (b - o) / len;
    if (scene.directSpheres() && scene.directSphereBlocks(o, d, ea, len - eb)) {
        ++c.blocked;
        return;
    }
    RTCIntersectContext ctx;
    rtcInitIntersectContext(&ctx);
    RTCRay r{};
    r.org_x = o.x, r.org_y = o.y, r.org_z = o.z;
    r.dir_x = d.x, r.dir_y = d.y, r.dir_z = d.z;
    r.tnear = ea;
    r.tfar = len - eb;
    r.mask = ~0u;
    rtcOccluded1(scene.embreeScene(), &ctx, &r);
    c.blocked += r.tfar < 0.f;
}

}  // namespace

BareLoopResult traceRandomLoop(const Scene& scene, uint64_t closest, uint64_t shadow, int threads, uint64_t seed) {
    const Surfaces surf(scene);
    tbb::task_arena arena(threads > 0 ? threads : int(tbb::task_arena::automatic));
    tbb::combinable<Counts> counts;
    const uint64_t total = closest + shadow;
    auto t0 = std::chrono::steady_clock::now();
    // Rays [0, closest) are closest-hit rays, [closest, total) occlusion rays; block b has its own generator.
    arena.execute([&] {
        tbb::parallel_for(tbb::blocked_range<uint64_t>(0, (total + kBlock - 1) / kBlock), [&](const auto& r) {
            Counts& c = counts.local();
            for (uint64_t b = r.begin(); b < r.end(); ++b) {
                CounterRng rng(seed, b, 0, Stream::Eye);
                for (uint64_t i = b * kBlock; i < std::min(total, (b + 1) * kBlock); ++i)
                    i < closest ? closestRay(scene, surf, rng, c) : shadowRay(scene, surf, rng, c);
            }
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
