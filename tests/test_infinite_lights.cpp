// Closed forms for the infinite lights, rendered by PT, LT and BPT (each its
// own seed) and compared per region (4x4 pixels) and path length with the
// test of agreement_stats.h (chi-square bands at 1e-4 on both sides, |z_sum|
// <= 4; the smallest relative bias each comparison detects is asserted).
//   - Directional light over a tilted diffuse plane that fills the view:
//     L = rho/pi E max(0, n . -d) in every pixel (length 2 only), with E the
//     irradiance on a surface perpendicular to the light's direction d.
//   - Environment furnace: a convex diffuse sphere of albedo rho under a
//     constant environment Le. Every point of the sphere sees the environment
//     over its whole hemisphere and nothing else, so L = rho Le on the sphere
//     (length 2), Le around it (length 1), nothing longer. A pixel is the mean
//     over its area (the camera jitters uniformly in the pixel), computed here
//     from 64x64 rays per pixel against the analytic sphere in double.
#include <gtest/gtest.h>
#include "agreement_stats.h"

using namespace pl;

namespace {
constexpr int kW = 32, kH = 32, kMaxLength = 4;

test::RegionGrid grid() { return {kW, kH, 4, kMaxLength}; }

test::Estimate render(const Scene& sc, Algorithm a, int iterations) {
    RenderSettings st;
    st.algorithm = a;
    st.seed = 4100 + uint64_t(a);
    return test::estimate1(sc, st, grid(), iterations);
}

void expectMatches(const test::Estimate& e, const test::Estimate& exact, const char* what, double detects,
                   bool rareEvents = false) {
    test::AgreementLimits lim;
    lim.rareEvents = rareEvents;
    const test::Agreement g = test::compare(e, exact, lim);
    std::printf("%s", g.report(what).c_str());
    EXPECT_TRUE(g.pass()) << what << "\n" << g.report(what);
    EXPECT_LE(g.detectable(), detects) << what << ": the test is weaker than stated\n" << g.report(what);
}

double channelMean(const Rgb& c) { return (double(c.x) + c.y + c.z) / 3.0; }

// A tilted plane (normal n), a sun travelling along d, a camera looking down the normal.
struct SunScene {
    Vec3 n = glm::normalize(Vec3(0.35f, -0.2f, 1.f)), d = glm::normalize(Vec3(-0.3f, 0.55f, -1.f));
    Rgb rho{0.7f, 0.5f, 0.3f}, E{2.f, 3.f, 4.f};
    Scene scene;
    SunScene() {
        Material m;
        m.diffuse = rho;
        scene.materials = {m};
        const Frame f(n);
        Mesh plane;
        const float h = 3.f;
        plane.positions = {-h * f.s - h * f.t, h * f.s - h * f.t, h * f.s + h * f.t, -h * f.s + h * f.t};
        plane.triangles = {{0, 1, 2}, {2, 3, 0}};
        if (glm::dot(glm::cross(plane.positions[1] - plane.positions[0], plane.positions[2] - plane.positions[0]), n) <
            0.f)
            plane.triangles = {{0, 2, 1}, {2, 0, 3}};  // front face towards n
        scene.meshes.push_back(plane);
        Light sun;
        sun.type = LightType::Directional;
        sun.direction = d;
        sun.emission = E;
        scene.lights.push_back(sun);
        // From 2 above the plane, looking along -n at 50 degrees: the view is the plane's middle.
        scene.camera = Camera(2.f * n, -n, f.t, 50.f, kW, kH);
        scene.commit();
    }
    double radiance() const { return channelMean(rho * E) / kPi * std::max(0.f, glm::dot(n, -d)); }
};

// A diffuse sphere of radius 1 at the origin under the environment Le.
struct EnvironmentFurnace {
    Rgb rho{0.8f, 0.5f, 0.25f}, Le{0.6f, 0.9f, 1.2f};
    Scene scene;
    EnvironmentFurnace() {
        Material m;
        m.diffuse = rho;
        scene.materials = {m};
        Sphere s;
        s.center = Vec3(0.f);
        s.radius = 1.f;
        scene.spheres.push_back(s);
        Light env;
        env.type = LightType::Environment;
        env.emission = Le;
        scene.lights.push_back(env);
        scene.camera =
            Camera(Vec3(0.3f, -3.5f, 0.4f), glm::normalize(Vec3(-0.1f, 1.f, -0.1f)), Vec3(0, 0, 1), 45.f, kW, kH);
        scene.commit();
    }
    // Fraction of each pixel's area that sees the sphere.
    std::vector<double> coverage() const {
        constexpr int kSub = 64;
        std::vector<double> f(size_t(kW) * kH, 0.0);
        for (int y = 0; y < kH; ++y)
            for (int x = 0; x < kW; ++x) {
                int hits = 0;
                for (int j = 0; j < kSub; ++j)
                    for (int i = 0; i < kSub; ++i) {
                        CameraRay r = scene.camera.generateRay(x + (i + 0.5f) / kSub, y + (j + 0.5f) / kSub, 0.f, 0.f);
                        const glm::dvec3 o(r.lensPoint), dir = glm::normalize(glm::dvec3(r.dir));
                        const double b = glm::dot(o, dir), c = glm::dot(o, o) - 1.0;
                        hits += (b * b - c > 0.0 && -b > 0.0) ? 1 : 0;
                    }
                f[size_t(y) * kW + x] = double(hits) / (kSub * kSub);
            }
        return f;
    }
};
}  // namespace

// Detects: PT 4e-5 (next-event estimation of a sun on a plane has no variance: every
// region must match to float precision), LT 5.2%, BPT 0.04%.
TEST(InfiniteLights, DirectionalLightOverTiltedPlane) {
    SunScene s;
    const double L = s.radiance();
    ASSERT_GT(L, 0.1);
    const test::Estimate exact = test::exactEstimate(grid(), [&](int k, int) { return k == 0 || k == 2 ? L : 0.0; });
    expectMatches(render(s.scene, Algorithm::PT, 16), exact, "sun pt", 1e-3);
    expectMatches(render(s.scene, Algorithm::LT, 256), exact, "sun lt", 0.055);
    expectMatches(render(s.scene, Algorithm::BPT, 32), exact, "sun bpt", 0.01);
}

// Detects (k >= 2, i.e. the sphere): PT 1.1%, LT 4.2%, BPT 1.6%; the background (k = 1)
// PT 0.4%, BPT 0.6%.
TEST(InfiniteLights, EnvironmentFurnace) {
    EnvironmentFurnace f;
    const std::vector<double> cover = f.coverage();
    const test::RegionGrid g = grid();
    const double onSphere = channelMean(f.rho * f.Le), background = channelMean(f.Le);
    auto fraction = [&](int region) {
        double sum = 0;
        for (int y = 0; y < kH; ++y)
            for (int x = 0; x < kW; ++x)
                if (g.regionOf(x, y) == region) sum += cover[size_t(y) * kW + x];
        return sum / (g.block * g.block);
    };
    double seen = 0;
    for (int r = 0; r < g.regions(); ++r) seen += fraction(r) / g.regions();
    ASSERT_GT(seen, 0.2);  // the sphere fills a good part of the view, the environment the rest
    ASSERT_LT(seen, 0.8);
    const test::Estimate exact = test::exactEstimate(g, [&](int k, int r) {
        const double c = fraction(r);
        if (k == 1) return (1 - c) * background;
        return k == 0 || k == 2 ? c * onSphere : 0.0;
    });
    // Regions the sphere's rim touches over ~1e-4 of their area: rare events (AgreementLimits).
    expectMatches(render(f.scene, Algorithm::PT, 64), exact, "environment pt", 0.012, true);
    expectMatches(render(f.scene, Algorithm::LT, 256), exact, "environment lt", 0.045, true);
    expectMatches(render(f.scene, Algorithm::BPT, 32), exact, "environment bpt", 0.016, true);
}
