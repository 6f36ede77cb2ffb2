// The light subpaths of vertex merging: one per pixel and iteration, traced
// before any eye subpath, y0 on a light picked by power and y1, y2, ... by
// the random walk (random_walk.h), keyed by (seed, pixel, sample) like every
// other subpath so that any iteration can be traced again exactly.
#pragma once
#include <vector>
#include "path_vertex.h"
#include "random_walk.h"
#include "render_settings.h"
#include "scene.h"

namespace pl {

struct LightSubpath {
    std::vector<PathVertex> y;  // y0 .. y_{n-1}
    std::vector<Vec3> wi;       // at y_i: the unit direction towards y_{i-1} (the photon's incoming direction)
    double pDirect0 = 0.0;      // density of y0 under light sampling from y1
    bool deltaLight = false;    // y0 on a point or directional light (no eye subpath reaches it)
    bool directional = false;   // y0 on a directional light
};

class LightSubpathTracer {
public:
    // Subpaths of at most maxVertices vertices.
    LightSubpathTracer(const Scene& scene, const RenderSettings& settings, int maxVertices);
    // Traces the subpath of sample `sampleIndex` of `pixel` (y * width + x),
    // its recursive MIS quantities by `mis`; returns the rays traced.
    uint64_t trace(uint64_t pixel, uint64_t sampleIndex, const RecursiveMis& mis, LightSubpath& out) const;

private:
    const Scene& scene_;
    RenderSettings settings_;
    int maxVertices_;
};

}  // namespace pl
