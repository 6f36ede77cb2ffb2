// Local path sampling: one random walk builds either subpath, the light
// subpath y0 y1 ... (transporting importance) or the eye subpath z0 z1 ...
// (transporting radiance). From the vertex it stands on it samples the BSDF,
// traces the ray and adds the vertex it hits with its forward density in area
// measure, p_A = p_w |cos| / d^2, and sets the reverse density of the vertex
// before (docs/notation.md, "Densities and measures"). Russian roulette is
// part of both densities.
#pragma once
#include <vector>
#include "mis_recursive.h"
#include "path_vertex.h"
#include "sampler.h"
#include "scene.h"

namespace pl {

// The ray the walk is about to trace, and the densities of its direction.
struct WalkRay {
    Rgb beta{1.f};  // throughput of the subpath so far
    Vec3 origin{0.f};
    Vec3 originN{0.f};  // normal of the surface the ray leaves (0: none)
    Vec3 dir{0.f};
    float tMin = 0.f;
    float pdfW = 0.f;    // solid-angle density of dir (at infinity: of the disk point)
    float revW = 0.f;    // reverse solid-angle density at the origin vertex
    float cosOut = 1.f;  // |cos| of dir at the origin (the environment's g)
};

// What the walk meets on its way, for the techniques found while walking:
// the light subpath entering the lens (t = 0), the eye subpath finding a
// light (s = 0).
class WalkEvents {
public:
    virtual ~WalkEvents() = default;
    // The recursive MIS quantities of vertex 1, which depend on the subpath's start.
    virtual void startRecursion(PathVertex& v1, const PathVertex& v0, const WalkRay& ray) = 0;
    // Segment i (from vertex i-1) was traced; hit is null when it left the scene.
    virtual void segment(int i, const WalkRay& ray, const Hit* hit, const PathVertex& prev) {}
    // Vertex i was added.
    virtual void vertex(int i, const PathVertex& v, const PathVertex& prev, const WalkRay& ray) {}
};

struct WalkSettings {
    TransportMode mode = TransportMode::Radiance;
    int maxVertices = 0;        // the subpath never grows beyond this
    bool startIsDelta = false;  // v0 cannot be sampled from the other end (point light, pinhole)
    bool russianRoulette = false;
    // Fill each vertex's reverse density pdfRev and the far sum dVC (dVM):
    // false only when nothing reads them (path tracing's eye walk and light
    // tracing's light walk, recursive weights, no observer), so only dVCM is kept.
    bool reverseDensities = true;
};

// Extends `path` (holding v0, with capacity for maxVertices + 1) from `ray`.
// Returns the number of rays traced.
uint64_t randomWalk(const Scene& scene, const RecursiveMis& mis, const WalkSettings& settings, Sampler& rng,
                    WalkRay ray, std::vector<PathVertex>& path, WalkEvents& events);

}  // namespace pl
