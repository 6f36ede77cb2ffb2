// Lobes for drawing at a path vertex, from the renderer's own functions on a
// grid of directions over the whole sphere:
//   bsdfLobe        f cos (Bsdf::evaluate) and the sampling density p_w, plus
//                   the directions of delta lobes (mirror, glass) by Bsdf::sample,
//   emissionLobe    at y0: Le cos (radiance()) and emit()'s density (emissionPdfTowards),
//   importanceLobe  at z0: the camera's importance per lens sample We / p(z0) = p_w / cos
//                   (the factor of a t = 1 splat) inside the image, 0 outside.
#pragma once
#include <optional>
#include <vector>
#include "bsdf.h"
#include "camera.h"
#include "light.h"
#include "path_record.h"
#include "scene.h"
#include "vecmath.h"

namespace pl {

struct Lobe {
    int rings = 0, segments = 0;  // ring i at polar angle pi (i + 0.5) / rings about `axis`
    Vec3 axis{0.f, 0.f, 1.f};
    std::vector<Vec3> dirs;    // rings x segments unit directions, ring-major
    std::vector<float> value;  // luminance of f cos (or Le cos, or We / p(z0)) towards dirs[i]
    std::vector<float> pdfW;   // solid-angle density of sampling dirs[i]
    struct Delta {
        Vec3 dir{0.f};
        float weight = 0.f;  // luminance of the lobe's throughput factor fs |cos| / p
        float probability = 0.f;
    };
    std::vector<Delta> deltas;
    float maxValue() const;
    float maxPdf() const;
};

Lobe bsdfLobe(const Bsdf& bsdf, const Vec3& normal, int rings = 24, int segments = 48);
// y0 at p on a finite light with emission normal n.
Lobe emissionLobe(const Light& light, const BoundingSphere& scene, const Vec3& p, const Vec3& n, int rings = 24,
                  int segments = 48);
Lobe importanceLobe(const Camera& camera, const Vec3& z0, int rings = 24, int segments = 48);

// The lobe at vertex `index` of the recorded light (lightSide) or eye subpath:
// y0 emission, z0 importance, else the BSDF rebuilt as the walk built it (its
// material, normals and texture coordinates, the fixed direction towards the
// previous vertex of its subpath, adjoint on the light side). phongExponent
// >= 0 replaces the material's (to see the lobe change); an empty lobe when
// the vertex is at infinity or has no material.
// The BSDF alone, for a surface vertex (index >= 1); nullopt otherwise.
std::optional<Bsdf> recordedBsdf(const Scene& scene, const PathRecord& rec, bool lightSide, int index,
                                 float phongExponent = -1.f);
Lobe recordedVertexLobe(const Scene& scene, const PathRecord& rec, bool lightSide, int index,
                        float phongExponent = -1.f);

}  // namespace pl
