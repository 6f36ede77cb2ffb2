// Isotropic point light of intensity I. Its position is a delta: s = 0 is impossible.
#include "light.h"
#include "sampling.h"

namespace pl::point_light {

IlluminationSample illuminate(const Light& l, const Vec3& receiver) {
    IlluminationSample s;
    s.position = l.position;
    Vec3 d = l.position - receiver;
    float dist2 = glm::dot(d, d);
    s.distance = std::sqrt(dist2);
    s.dirToLight = d / s.distance;
    s.directPdfW = dist2;  // delta position: "area pdf" 1, converted to solid angle with cos = 1
    s.emissionPdfW = 1.f / (4.f * kPi);
    s.emissionPosPdf = 1.f;
    s.cosAtLight = 1.f;
    s.radiance = l.emission;
    return s;
}

EmissionSample emit(const Light& l, float u1, float u2) {
    EmissionSample e;
    e.position = l.position;
    e.direction = sampleUniformSphere(u1, u2);
    e.normal = e.direction;
    e.emissionPdfW = 1.f / (4.f * kPi);
    e.emissionPosPdf = 1.f;
    e.directPdfA = 1.f;
    e.cosAtLight = 1.f;
    e.energy = l.emission;
    return e;
}

}  // namespace pl::point_light
