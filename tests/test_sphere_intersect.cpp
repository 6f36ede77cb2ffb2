// The float pre-test of the analytic spheres (renderer/sphere_intersect.h)
// must never reject a ray whose double-precision roots exist: a wrong
// rejection would drop a hit and change images. Rays are aimed where float
// rounding is worst: lines passing within 1e-6 r of the sphere's edge,
// origins on the sphere (vertices off it by rounding, the on-sphere rule),
// spheres far from the origin and small against their coordinates, and
// random rays. A pre-test with no slack (the wrong variant) must be caught
// by the same search, and the pre-test must reject most rays that clearly
// miss (else it buys nothing). Scene::intersect, which tests the spheres
// before Embree's triangles, breaks a tie between the two as testing them
// after the triangles did.
#include <gtest/gtest.h>
#include <limits>
#include "renderer/rng.h"
#include "renderer/sphere_intersect.h"
#include "scenes/scene_builder.h"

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
        if (i < 3) {
            EXPECT_GT(c.rejectedMisses, c.misses * 99 / 100) << s.name;
        }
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
        if (hit) {
            EXPECT_EQ(tfar, float(t0 > tnear ? t0 : t1));
        }
        hits += hit;
    });
    EXPECT_GT(hits, 1000);
}

// A sphere of radius r about the origin, a triangle in the plane x = -0.75
// and a ray from x = -4.5 along +x, which meets the triangle at Embree's t_tri
// (a float near 3.75, in steps of 2^-22) and the sphere at 4.5 - r (exact in
// double; r near 0.75 moves in steps of 2^-24). With r = 4.5 - t_tri the
// two are exactly tied: the triangle wins, as when the sphere only replaced a
// strictly farther hit. With the next float radius the sphere's root is
// nearer by a quarter of t_tri's float step, so it rounds onto t_tri, where
// Embree, asked for hits up to that rounded distance, still reports the
// triangle: the sphere must win. A rule that trusts Embree's hit at the
// rounded distance fails the second; one that gives ties to the sphere, the first.
Scene tieScene(float r, int& sphereMaterial, int& wallMaterial) {
    Scene sc;
    sphereMaterial = scenes::addMaterial(sc, scenes::diffuse("sphere", Rgb(0.5f)));
    wallMaterial = scenes::addMaterial(sc, scenes::diffuse("wall", Rgb(0.5f), true));
    Mesh wall = scenes::mesh(wallMaterial);
    wall.positions = {{-0.75f, -3.f, -3.f}, {-0.75f, 3.f, -3.f}, {-0.75f, 0.f, 3.f}};
    wall.triangles = {{0u, 1u, 2u}};
    sc.meshes.push_back(wall);
    if (r > 0.f) sc.spheres.push_back(scenes::sphere(Vec3(0.f), r, sphereMaterial));
    sc.lights.push_back(scenes::pointLight(Vec3(-4.f, 0.f, 2.f), Rgb(1.f)));
    sc.camera = scenes::cameraOf(scenes::lookAt(Vec3(-4.5f, 0.f, 0.f), Vec3(0.f), 60.f, 16, 16));
    sc.commit();
    return sc;
}

TEST(SphereIntersect, TieWithATriangleGoesToTheExactlyNearerSurface) {
    const Vec3 o(-4.5f, 0.f, 0.f), d(1.f, 0.f, 0.f);
    const float inf = std::numeric_limits<float>::infinity();
    int sphereM = -1, wallM = -1;
    Hit hit;
    ASSERT_TRUE(tieScene(0.f, sphereM, wallM).intersect(o, d, 1e-4f, inf, hit));  // the wall alone
    const float tTri = hit.t;
    const float rTied = float(4.5 - double(tTri)), rNearer = std::nextafter(rTied, 2.f);
    ASSERT_EQ(4.5 - double(rTied), double(tTri)) << "the tied radius must be exact";
    ASSERT_LT(4.5 - double(rNearer), double(tTri));
    ASSERT_EQ(float(4.5 - double(rNearer)), tTri) << "the nearer root must round onto the triangle's distance";

    const Scene tied = tieScene(rTied, sphereM, wallM);
    ASSERT_TRUE(tied.directSpheres());
    ASSERT_TRUE(tied.intersect(o, d, 1e-4f, inf, hit));
    EXPECT_EQ(hit.material, wallM) << "an exact tie goes to the triangle";
    EXPECT_EQ(hit.t, tTri);
    const Scene nearer = tieScene(rNearer, sphereM, wallM);
    ASSERT_TRUE(nearer.intersect(o, d, 1e-4f, inf, hit));
    EXPECT_EQ(hit.material, sphereM) << "the sphere is nearer by " << double(tTri) - (4.5 - double(rNearer));
}

}  // namespace
