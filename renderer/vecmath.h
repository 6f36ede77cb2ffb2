// Small vector helpers on top of GLM. Geometry in float (Embree's precision),
// estimator bookkeeping (pdfs, MIS) in float or double as noted where used.
#pragma once
#include <glm/glm.hpp>
#include <algorithm>
#include <cmath>
#include <cstdint>

namespace pl {

using Vec2 = glm::vec2;
using Vec3 = glm::vec3;
using Rgb = glm::vec3;  // linear RGB radiance / throughput

constexpr float kPi = 3.14159265358979323846f;
constexpr float kInvPi = 1.0f / kPi;

inline float maxComponent(const Rgb& c) { return std::max(c.x, std::max(c.y, c.z)); }
inline float luminance(const Rgb& c) { return 0.212671f * c.x + 0.715160f * c.y + 0.072169f * c.z; }
inline bool isBlack(const Rgb& c) { return c.x == 0.f && c.y == 0.f && c.z == 0.f; }
inline float sqr(float x) { return x * x; }

// Orthonormal frame: local z is the normal. Duff et al. 2017 branchless basis.
struct Frame {
    Vec3 s{1, 0, 0}, t{0, 1, 0}, n{0, 0, 1};
    Frame() = default;
    explicit Frame(const Vec3& normal) : n(normal) {
        float sign = std::copysign(1.0f, n.z);
        float a = -1.0f / (sign + n.z);
        float b = n.x * n.y * a;
        s = Vec3(1.0f + sign * n.x * n.x * a, sign * b, -sign * n.x);
        t = Vec3(b, sign + n.y * n.y * a, -n.y);
    }
    Vec3 toLocal(const Vec3& v) const { return {glm::dot(v, s), glm::dot(v, t), glm::dot(v, n)}; }
    Vec3 toWorld(const Vec3& v) const { return s * v.x + t * v.y + n * v.z; }
};

// Mirror direction of `w` about normal `n` (both pointing away from the surface).
inline Vec3 reflect(const Vec3& w, const Vec3& n) { return 2.f * glm::dot(w, n) * n - w; }

}  // namespace pl
