// The float pre-test of the analytic spheres (renderer/sphere_intersect.h)
// must never reject a ray whose double-precision roots exist: a wrong
// rejection would drop a hit and change images. Rays are aimed where float
// rounding is worst: lines passing within 1e-6 r of the sphere's edge,
// origins on the sphere (vertices off it by rounding, the on-sphere rule),
// spheres far from the origin and small against their coordinates, and
// random rays. A pre-test with no slack (the wrong variant) must be caught
// by the same search, and the pre-test must reject most rays that clearly
// miss (else it buys nothing).
#include <gtest/gtest.h>
#include "renderer/rng.h"
#include "renderer/sphere_intersect.h"

using namespace pl;

namespace {

Vec3 unitVector(CounterRng& rng) {
    const float z = 1.f - 2.f * rng.next(), phi = 6.2831853f * rng.next();
    const float r = std::sqrt(std::max(0.f, 1.f - z * z));
    return {r * std::cos(phi), r * std::sin(phi), z};
}

// Rays that pass the sphere's edge at a relative offset in [-1e-5, 1e-5] (tangent
// lines, kind 0), start on the sphere (1), or anywhere within 4 r (2); yields (origin, direction, kind).
template <class F>
void forRays(const Sphere& s, int n, F f) {
    CounterRng rng(7, uint64_t(s.radius * 1e6f), 0, Stream::Eye);
    for (int i = 0; i < n; ++i) {
        const Vec3 d = unitVector(rng);
        Vec3 side = glm::normalize(glm::cross(d, unitVector(rng)));
        const int kind = i % 3;
        if (kind == 0) {  // a line at distance r (1 + e) from the centre, origin 0.1 to 10 r back
            const float e = (rng.next() * 2.f - 1.f) * 1e-5f, back = s.radius * (0.1f + 10.f * rng.next());
            f(s.center + side * (s.radius * (1.f + e)) - d * back, d, kind);
        } else if (kind == 1) {  // origin on the sphere (rounded), any direction
            f(s.center + unitVector(rng) * s.radius, d, kind);
        } else {  // anywhere within 4 r
            f(s.center + unitVector(rng) * (4.f * s.radius * rng.next()), d, kind);
        }
    }
}

struct Count {
    int wrongRejections = 0;
    int misses = 0, rejectedMisses = 0;  // of the rays anywhere (kind 2)
};

Count check(const Sphere& s, float slackScale, int n) {
    Count c;
    forRays(s, n, [&](const Vec3& o, const Vec3& d, int kind) {
        double t0, t1;
        const bool roots = sphere::roots(s, glm::dvec3(o), glm::dvec3(d), t0, t1);
        const bool rejected = sphere::surelyMisses(s, o, d, slackScale);
        c.wrongRejections += roots && rejected;
        c.misses += !roots && kind == 2;
        c.rejectedMisses += !roots && rejected && kind == 2;
    });
    return c;
}

// The last two are small against their coordinates: there the slack (m^2) lets most misses through.
const std::vector<Sphere> kSpheres = {
    {"unit", Vec3(0.f), 1.f},
    {"cornell", Vec3(-0.5f, -0.6f, 0.3f), 0.4f},
    {"large", Vec3(0.f, -1e4f, 0.f), 9999.f},
    {"far and small", Vec3(1000.f, -2000.f, 500.f), 0.01f},
    {"tiny", Vec3(3.f, 1.f, -2.f), 1e-4f},
};

TEST(SphereIntersect, FloatPretestNeverRejectsARoot) {
    for (size_t i = 0; i < kSpheres.size(); ++i) {
        const Sphere& s = kSpheres[i];
        const Count c = check(s, 1e-5f, 300000);
        EXPECT_EQ(c.wrongRejections, 0) << s.name;
        ASSERT_GT(c.misses, 1000) << s.name;
        // Clear misses are rejected in float (the point of the pre-test) where the sphere is not
        // tiny against its coordinates.
        if (i < 3) EXPECT_GT(c.rejectedMisses, c.misses * 99 / 100) << s.name;
    }
}

// Without slack the pre-test rejects tangent lines and on-sphere origins whose
// double roots exist: the search above finds them.
TEST(SphereIntersect, NoSlackIsCaught) {
    int wrong = 0;
    for (const Sphere& s : kSpheres) wrong += check(s, 0.f, 300000).wrongRejections;
    EXPECT_GT(wrong, 0);
}

// nearest() and blocks() agree with the double roots (the pre-test only skips work).
TEST(SphereIntersect, NearestAndBlocksFollowTheRoots) {
    const Sphere& s = kSpheres[1];
    int hits = 0;
    forRays(s, 30000, [&](const Vec3& o, const Vec3& d, int) {
        double t0 = 0.0, t1 = 0.0;
        const bool roots = sphere::roots(s, glm::dvec3(o), glm::dvec3(d), t0, t1);
        const float tnear = 1e-5f;
        float tfar = 1e30f;
        const bool hit = sphere::nearest(s, o, d, tnear, tfar);
        const bool inRange = roots && ((t0 > tnear && t0 < 1e30) || (t1 > tnear && t1 < 1e30));
        EXPECT_EQ(hit, inRange);
        EXPECT_EQ(sphere::blocks(s, o, d, tnear, 1e30f), inRange);
        if (hit) EXPECT_EQ(tfar, float(t0 > tnear ? t0 : t1));
        hits += hit;
    });
    EXPECT_GT(hits, 1000);
}

}  // namespace
