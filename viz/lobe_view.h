// A lobe drawn at a path vertex in the scene view (renderer/vertex_lobe.h):
// f cos (or Le cos at y0, We / p(z0) at z0) as a 3D polar surface of rings and
// meridians around the vertex, the sampling density p_w as a second one, delta
// lobes (mirror, glass) as spikes, the direction the sampler chose and the
// directions of the connections made at the vertex.
#pragma once
#include <vector>
#include <glm/mat4x4.hpp>
#include "canvas.h"
#include "renderer/vertex_lobe.h"

namespace pl::viz {

inline const Colour kLobeColour{1.f, 0.92f, 0.3f, 1.f};
inline const Colour kLobePdfColour{0.3f, 0.95f, 0.85f, 1.f};
inline const Colour kSampledColour{1.f, 0.3f, 0.85f, 1.f};
inline const Colour kConnectionDirColour{0.45f, 1.f, 0.45f, 1.f};

struct LobeOverlay {
    Vec3 at{0.f};
    const Lobe* lobe = nullptr;
    float size = 1.f;               // world length of the largest radius of each surface
    bool density = true;            // also draw p_w
    std::vector<Vec3> sampled;      // the direction(s) the sampler chose at the vertex
    std::vector<Vec3> connections;  // directions of the connections made there
};

// Draws into `area` with the scene view's projection viewProj (SceneView::viewProjection).
void drawLobe(Canvas& c, const glm::mat4& viewProj, const Rect& area, const LobeOverlay& o);

}  // namespace pl::viz
