// Ray-sphere roots for the analytic spheres (Scene::intersect, Scene::occluded):
// in double precision (robust for large spheres and origins inside), behind a
// conservative float test that only rejects lines which surely miss.
#pragma once
#include <algorithm>
#include <cmath>
#include "scene.h"

namespace pl::sphere {

// The roots t0 <= t1 of a ray with a sphere, in double. A ray that starts ON the sphere (a
// vertex on it, off by float rounding: within 4e-7 of the larger of |o| and r) meets it only
// at the other root; the root near 0 is its own origin, which rounding can put up to
// 4e-7 / cos away when the ray leaves at a grazing angle (it would be hit again).
inline bool roots(const Sphere& s, const glm::dvec3& o, const glm::dvec3& d, double& t0, double& t1) {
    const glm::dvec3 c(s.center), oc = o - c;
    const double r = s.radius, a = glm::dot(d, d), b = glm::dot(oc, d), cc = glm::dot(oc, oc) - r * r;
    const double m = std::max({std::abs(o.x), std::abs(o.y), std::abs(o.z), r});
    if (std::abs(std::sqrt(glm::dot(oc, oc)) - r) <= 4e-7 * m) {
        t0 = t1 = -2.0 * b / a;  // the other root
        return true;
    }
    double disc = b * b - a * cc;
    if (disc < 0) return false;
    double sq = std::sqrt(disc);
    t0 = (-b - sq) / a;
    t1 = (-b + sq) / a;
    return true;
}

// True only when roots() is false: the line's squared distance from the centre,
// |oc|^2 - (oc.d)^2 / |d|^2, exceeds r^2 by more than `slack` (compared times |d|^2). Its float error is a few
// ulps of |oc|^2 (cancellation); the on-sphere case of roots() needs it below
// (r + 4e-7 m)^2 <= r^2 + 4e-7 (r^2 + m^2). A slack of 1e-5 (|oc|^2 + r^2 + m^2) covers
// both with a wide margin. NaN (zero or non-finite directions) never rejects.
inline bool surelyMisses(const Sphere& s, const Vec3& o, const Vec3& d, float slackScale = 1e-5f) {
    const Vec3 oc = o - s.center;
    const float a = glm::dot(d, d), b = glm::dot(oc, d), c2 = glm::dot(oc, oc), r2 = s.radius * s.radius;
    const float m = std::max({std::abs(o.x), std::abs(o.y), std::abs(o.z), s.radius});
    return c2 * a - b * b > (r2 + slackScale * (c2 + r2 + m * m)) * a;  // times a = |d|^2: no division
}

// The nearest root of the sphere in (tnear, tfar): shortens tfar to it (rounded
// to float) and returns it unrounded in tExact.
inline bool nearest(const Sphere& s, const Vec3& org, const Vec3& dir, float tnear, float& tfar, double& tExact) {
    if (surelyMisses(s, org, dir)) return false;
    glm::dvec3 o(org), d(dir);
    double t0, t1;
    if (!roots(s, o, d, t0, t1)) return false;
    double t = t0 > tnear ? t0 : t1;
    if (t <= tnear || t >= tfar) return false;
    tfar = float(t);
    tExact = t;
    return true;
}
inline bool nearest(const Sphere& s, const Vec3& org, const Vec3& dir, float tnear, float& tfar) {
    double t;
    return nearest(s, org, dir, tnear, tfar, t);
}

// Does the sphere cut the segment (tnear, tfar)?
inline bool blocks(const Sphere& s, const Vec3& org, const Vec3& dir, float tnear, float tfar) {
    if (surelyMisses(s, org, dir)) return false;
    glm::dvec3 o(org), d(dir);
    double t0, t1;
    if (!roots(s, o, d, t0, t1)) return false;
    return (t0 > tnear && t0 < tfar) || (t1 > tnear && t1 < tfar);
}

}  // namespace pl::sphere
