// One vertex of a light subpath (y0, y1, ...) or an eye subpath (z0, z1, ...).
#pragma once
#include "bsdf.h"
#include "vecmath.h"

namespace pl {

enum class VertexKind : unsigned char { Light, Camera, Surface };

struct PathVertex {
    Vec3 p{0.f};
    Vec3 n{0.f};         // geometric normal (light: emission normal; camera: optical axis)
    Vec3 ns{0.f};        // shading normal
    Bsdf bsdf;           // surface vertices
    Rgb beta{1.f};       // throughput: f / p of the subpath up to and including this vertex
    float pdfFwd = 0.f;  // area density of this vertex along its own subpath (x0 at infinity: solid angle)
    float pdfRev = 0.f;  // area density if sampled from the other end (set once the next-next vertex exists)
    double dVCM = 0.0;   // recursive MIS quantities (Georgiev 2012), Mis() applied
    double dVC = 0.0;
    double dVM = 0.0;  // with vertex merging (mis_recursive.h)
    int light = -1;    // light index (light vertices; surface vertices that emit)
    int material = -1;
    Vec2 uv{0.f};
    VertexKind kind = VertexKind::Surface;
    bool delta = false;     // purely specular BSDF: no connection through this vertex
    bool infinite = false;  // light vertex at infinity (directional, environment)
};

// A solid-angle density at `from` towards `to` as an area density of `to`:
// p_A = p_w |cos theta_to| / d^2 (docs/notation.md, "Densities and measures");
// a vertex at infinity keeps its solid-angle density.
inline float toArea(float pdfW, const Vec3& from, const PathVertex& to) {
    if (to.infinite) return pdfW;
    Vec3 d = to.p - from;
    float dist2 = glm::dot(d, d);
    return pdfW * std::abs(glm::dot(to.n, d)) / (dist2 * std::sqrt(dist2));
}

}  // namespace pl
