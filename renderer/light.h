// Light sources, with SmallVCM's three queries (Georgiev et al.):
//   illuminate  - sample a point on the light for a receiving point (technique s = 1),
//   emit        - sample a light subpath origin y0 and direction (s >= 2, and t <= 1),
//   radiance    - the eye subpath hit the light (s = 0).
// Each returns both densities BPT's MIS needs: the direct-sampling pdf and
// the emission pdf. Densities do not include the light-selection probability.
// Infinite lights (directional, environment) put y0 "at infinity": their
// position density is a direction density, and emission starts on a disk of
// the scene's bounding-sphere radius (pbrt, SmallVCM).
#pragma once
#include <string>
#include "vecmath.h"

namespace pl {

enum class LightType { Triangle, Sphere, Point, Directional, Environment };

struct BoundingSphere {
    Vec3 center{0.f};
    float radius = 1.f;
};

struct Light {
    std::string name;  // for tables: the emitting mesh's or material's name, or the file's light name
    LightType type = LightType::Point;
    Rgb emission{0.f};  // radiance Le (area, environment), intensity I (point),
                        // irradiance E on a perpendicular surface (directional)
    // Triangle (one-sided: emits into the hemisphere of `normal`, CCW winding)
    Vec3 p0{0.f}, e1{0.f}, e2{0.f}, normal{0.f, 0.f, 1.f};
    float area = 0.f;
    // Sphere (emits outward, or inward when `inward`)
    Vec3 center{0.f};
    float radius = 0.f;
    bool inward = false;
    // Point
    Vec3 position{0.f};
    // Directional: the direction the light TRAVELS
    Vec3 direction{0.f, 0.f, -1.f};

    int meshId = -1, primId = -1;  // geometry this light is attached to (area lights)

    // A delta in position or direction: such a light cannot be hit (s = 0) and
    // cannot be connected through from the eye side.
    bool isDelta() const { return type == LightType::Point || type == LightType::Directional; }
    // A delta in direction (a sun): no connection to a given point, like the
    // camera's, can be sampled from its side.
    bool isDeltaDirection() const { return type == LightType::Directional; }
    bool isFinite() const { return type != LightType::Directional && type != LightType::Environment; }
    bool isArea() const { return type == LightType::Triangle || type == LightType::Sphere; }
    float power(const BoundingSphere& scene) const;  // for light selection
};

struct IlluminationSample {
    Rgb radiance{0.f};   // Le towards the receiver (I for point, E for directional)
    Vec3 position{0.f};  // the sampled y0 (for infinite lights: a point far away along dirToLight)
    Vec3 dirToLight{0.f};
    float distance = 0.f;        // infinite lights: +inf
    float directPdfW = 0.f;      // solid angle at the receiver (delta lights: the convention of SmallVCM)
    float emissionPdfW = 0.f;    // density of emitting exactly this ray from the light (area x solid angle)
    float emissionPosPdf = 0.f;  // its position part: area (finite), solid angle (environment), 1 (delta)
    float cosAtLight = 1.f;
    Vec3 normal{0.f};  // the emission normal at position (point and infinite lights: -dirToLight)
};

struct EmissionSample {
    Vec3 position{0.f}, direction{0.f}, normal{0.f};
    Rgb energy{0.f};           // Le cos (area), I (point), E (directional), Le (env)
    float emissionPdfW = 0.f;  // area (or disk) x solid angle
    float emissionPosPdf = 0.f;
    float directPdfA = 0.f;  // density of y0 under direct sampling, area (finite) or solid angle (env)
    float cosAtLight = 1.f;
};

struct RadianceQuery {
    Rgb radiance{0.f};
    float directPdfA = 0.f;  // density of the hit point under illuminate() from the previous vertex
    float emissionPdfW = 0.f;
    float emissionPosPdf = 0.f;
};

// In the light's own file: light_triangle.cpp, light_sphere.cpp, light_point.cpp,
// light_directional.cpp, light_environment.cpp; dispatched in light.cpp.
IlluminationSample illuminate(const Light& l, const BoundingSphere& scene, const Vec3& receiver, float u1, float u2);
EmissionSample emit(const Light& l, const BoundingSphere& scene, float u1, float u2, float u3, float u4);
// `hitPoint` on the light (ignored for infinite lights), `rayDir` the eye ray's
// direction (towards the light), `from` the previous eye vertex.
RadianceQuery radiance(const Light& l, const BoundingSphere& scene, const Vec3& hitPoint, const Vec3& rayDir,
                       const Vec3& from);
// Density with which illuminate() from `receiver` picks y0 (area measure; delta
// lights 1; environment: solid angle). MIS of s >= 2 needs it for emitted y0.
float directPdfA(const Light& l, const Vec3& y0, const Vec3& receiver);
// Density, in solid angle, with which emit() sends light from a point of the
// light in a direction at cosine `cosAtLight` to its normal (area lights:
// cosine-weighted; point: uniform; environment: the disk density; 0 for a sun).
float emissionPdfTowards(const Light& l, const BoundingSphere& scene, float cosAtLight);

}  // namespace pl
