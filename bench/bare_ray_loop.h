// A bare Embree loop: the same number of closest-hit and occlusion rays as a
// render counted, replayed from a RayPool (no random numbers, no shading),
// on the render's own Embree scene (plus the few analytic spheres the scene
// tests itself, in the same way: Scene::directSpheres), in parallel with
// oneTBB. The rays/s it reaches is what PathLab's ray rate is compared with.
#pragma once
#include <cstdint>
#include "ray_pool.h"
#include "renderer/scene.h"

namespace pl::bench {

struct BareLoopResult {
    uint64_t closest = 0, shadow = 0;  // rays traced
    uint64_t hits = 0, blocked = 0;    // closest-hit rays that hit, occlusion rays that were blocked
    double seconds = 0;
    double raysPerSecond() const { return seconds > 0 ? double(closest + shadow) / seconds : 0.0; }
};

// Traces `closest` closest-hit and `shadow` occlusion rays, cycling through the
// pool (rtcIntersect1 / rtcOccluded1, one ray per call: the renderer casts its
// closest-hit rays so and most shadow rays in packets of sixteen,
// renderer/shadow_batch.h; or rtcIntersect1M / rtcOccluded1M over blocks of
// 64 rays when `streams`).
// threads = 0: all cores. The pool must not be empty for a kind it is asked to trace.
BareLoopResult traceBareLoop(const Scene& scene, const RayPool& pool, uint64_t closest, uint64_t shadow, int threads,
                             bool streams);

}  // namespace pl::bench
