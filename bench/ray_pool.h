// The rays a short render casts, recorded for a bare Embree loop to replay:
// the walks' closest-hit rays (between consecutive subpath vertices) and the
// connections' visibility rays (the segment of every technique with s, t >= 1),
// as the integrator's sample observer reports them for random pixels.
#pragma once
#include <embree3/rtcore.h>
#include <cstdint>
#include <vector>
#include "renderer/render_settings.h"
#include "renderer/scene.h"

namespace pl::bench {

struct RayPool {
    std::vector<RTCRayHit> closest;   // tfar = infinity, as the walks cast them
    std::vector<RTCRay> shadow;       // segments between two vertices, both ends shortened by rayEpsilon
    std::vector<bool> shadowVisible;  // per shadow ray: the renderer found the segment unoccluded
};

// Samples of `settings` at `samples` random pixels (seeded by `seed`).
RayPool recordRayPool(const Scene& scene, const RenderSettings& settings, int samples, uint64_t seed);

}  // namespace pl::bench
