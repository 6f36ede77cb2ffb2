// Directional light (a sun): irradiance E on a surface perpendicular to its
// direction. Delta direction: s = 0 is impossible. Emission starts on a disk
// of the scene's bounding radius, perpendicular to the direction.
#include "light.h"
#include "sampling.h"

namespace pl::directional_light {

IlluminationSample illuminate(const Light& l, const BoundingSphere& scene, const Vec3& receiver) {
    IlluminationSample s;
    s.dirToLight = -l.direction;
    s.distance = std::numeric_limits<float>::infinity();
    s.position = receiver + s.dirToLight * (2.f * scene.radius);
    s.directPdfW = 1.f;
    s.emissionPdfW = 1.f / (kPi * scene.radius * scene.radius);
    s.emissionPosPdf = 1.f;
    s.cosAtLight = 1.f;
    s.radiance = l.emission;
    return s;
}

EmissionSample emit(const Light& l, const BoundingSphere& scene, float u1, float u2) {
    EmissionSample e;
    Frame f(l.direction);
    Vec2 d = sampleConcentricDisk(u1, u2);
    e.position = scene.center + scene.radius * (f.s * d.x + f.t * d.y - l.direction);
    e.direction = l.direction;
    e.normal = l.direction;
    e.emissionPdfW = 1.f / (kPi * scene.radius * scene.radius);
    e.emissionPosPdf = 1.f;
    e.directPdfA = 1.f;
    e.cosAtLight = 1.f;
    e.energy = l.emission;
    return e;
}

}  // namespace pl::directional_light
