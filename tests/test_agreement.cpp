// Independent estimators must agree: path tracing (s <= 1), light tracing
// (t <= 1) and BPT with each heuristic render the diffuse Cornell variant of
// SmallVCM (every path can be sampled by every technique). Region means are
// compared within 4 combined standard errors. And the identity: the sum of
// the weighted technique images is the final image.
#include <gtest/gtest.h>
#include "renderer/progressive_renderer.h"
#include "test_support.h"

using namespace pl;

namespace {
constexpr int kW = 32, kH = 32, kBlock = 8, kRegions = (kW / kBlock) * (kH / kBlock);

struct RegionStats {
    std::vector<test::MeanSe> r;  // per region and channel
};

RegionStats render(const Scene& scene, Algorithm a, MisHeuristic h, int iterations, int maxLength = 6) {
    RenderSettings st;
    st.algorithm = a;
    st.heuristic = h;
    st.maxLength = maxLength;
    st.seed = 1234;
    BidirectionalIntegrator integ(scene, st);
    std::vector<std::vector<double>> per(kRegions * 3, std::vector<double>(iterations, 0.0));
    test::forEachSample(integ, kW, kH, iterations, [&](int it, const Contribution& c) {
        int region = (c.y / kBlock) * (kW / kBlock) + c.x / kBlock;
        const double norm = 1.0 / (kBlock * kBlock);
        per[region * 3 + 0][it] += c.weighted.x * norm;
        per[region * 3 + 1][it] += c.weighted.y * norm;
        per[region * 3 + 2][it] += c.weighted.z * norm;
    });
    RegionStats s;
    for (auto& v : per) s.r.push_back(test::meanSe(v));
    return s;
}

void expectAgree(const RegionStats& a, const RegionStats& b, const char* what) {
    int compared = 0;
    for (size_t i = 0; i < a.r.size(); ++i) {
        double se = std::sqrt(a.r[i].se * a.r[i].se + b.r[i].se * b.r[i].se);
        EXPECT_NEAR(a.r[i].mean, b.r[i].mean, 4.0 * se + 1e-7) << what << " region " << i / 3 << " channel " << i % 3;
        ++compared;
    }
    EXPECT_EQ(compared, kRegions * 3);
}
}  // namespace

TEST(Agreement, PathTracingLightTracingAndBptAgreeOnDiffuseCornell) {
    Scene scene = scenes::loadScene("cornell-smallvcm-diffuse", kW, kH);
    RegionStats pt = render(scene, Algorithm::PT, MisHeuristic::Power, 96);
    RegionStats lt = render(scene, Algorithm::LT, MisHeuristic::Power, 96);
    RegionStats bal = render(scene, Algorithm::BPT, MisHeuristic::Balance, 64);
    RegionStats pow = render(scene, Algorithm::BPT, MisHeuristic::Power, 64);
    RegionStats uni = render(scene, Algorithm::BPT, MisHeuristic::Uniform, 64);
    expectAgree(pt, pow, "pt vs bpt:power");
    expectAgree(lt, pow, "lt vs bpt:power");
    expectAgree(pt, lt, "pt vs lt");
    expectAgree(bal, pow, "bpt:balance vs bpt:power");
    expectAgree(uni, pow, "bpt:uniform vs bpt:power");
    // The estimate is not trivially zero: the lit box is bright.
    double total = 0;
    for (auto& m : pow.r) total += m.mean;
    EXPECT_GT(total / pow.r.size(), 0.05);
}

TEST(Agreement, WeightedTechniqueImagesSumToTheFinalImage) {
    for (const char* name : {"cornell-smallvcm", "cornell-smallvcm-diffuse"}) {
        Scene scene = scenes::loadScene(name, 24, 24);
        RenderSettings st;
        st.maxLength = 6;
        ProgressiveRenderer r(scene, st, true, 2);
        for (int i = 0; i < 4; ++i) r.renderIteration();
        const Film& film = r.film();
        Image final = film.image();
        Image sum(final.width, final.height);
        const TechniquePlan& plan = r.integrator().plan();
        ASSERT_GT(plan.slotCount(), 10);
        for (int slot = 0; slot < plan.slotCount(); ++slot) {
            Image w = film.techniqueImage(slot, Film::TechniqueImage::Weighted);
            for (size_t i = 0; i < sum.rgb.size(); ++i) sum.rgb[i] += w.rgb[i];
        }
        double maxRel = 0, energy = 0;
        for (size_t i = 0; i < sum.rgb.size(); ++i) {
            maxRel = std::max(maxRel, std::abs(double(sum.rgb[i]) - final.rgb[i]) / (std::abs(final.rgb[i]) + 1e-3));
            energy += final.rgb[i];
        }
        EXPECT_LT(maxRel, 1e-4) << name;  // float sums in a different order
        EXPECT_GT(energy, 0.0);
        // Weighted <= unweighted-weighted by a weight in [0, 1]: the mean weight image lies in [0, 1].
        for (int slot = 0; slot < plan.slotCount(); ++slot) {
            Image w = film.techniqueImage(slot, Film::TechniqueImage::Weight);
            for (float v : w.rgb) {
                EXPECT_GE(v, 0.f);
                EXPECT_LE(v, 1.f + 1e-6f);
            }
        }
    }
}

// Refraction is not symmetric (the lecture): light subpaths must use the
// adjoint BSDF (no 1/eta^2). BPT's light-side techniques carry the caustic of
// a glass sphere on the floor; path tracing finds it only by hitting the light
// through the glass (s = 0). Both must agree, region by region.
TEST(Agreement, GlassSphereCausticPathTracingVsBpt) {
    Scene scene = scenes::cornellSmallVcm(false, false);
    Material glass;
    glass.name = "glass";
    glass.type = MaterialType::Glass;
    glass.ior = 1.6f;
    scene.materials.push_back(glass);
    Sphere s;
    s.center = Vec3(0.2f, 0.1f, -0.78f);
    s.radius = 0.5f;
    s.material = int(scene.materials.size()) - 1;
    scene.spheres.push_back(s);
    scene.camera = scene.camera.withSize(kW, kH);
    scene.commit();
    RegionStats pt = render(scene, Algorithm::PT, MisHeuristic::Power, 256, 8);
    RegionStats bpt = render(scene, Algorithm::BPT, MisHeuristic::Power, 96, 8);
    expectAgree(pt, bpt, "pt vs bpt, glass sphere");
}

// The camera and a diffuse floor inside a big glass sphere, the light outside:
// light tracing carries light into the glass (importance is not scaled by
// 1/eta^2), path tracing carries radiance out of it (it is). A BSDF that
// treated both the same would make them disagree by eta^2 = 2.56.
TEST(Agreement, RefractionIsNotSymmetric) {
    Scene sc;
    Material floor;
    floor.diffuse = Rgb(0.7f);
    floor.twoSided = true;
    Material glass;
    glass.type = MaterialType::Glass;
    glass.ior = 1.6f;
    Material black;
    sc.materials = {floor, glass, black};
    Mesh f;
    f.positions = {{-1.5f, -1.5f, -1.f}, {1.5f, -1.5f, -1.f}, {1.5f, 1.5f, -1.f}, {-1.5f, 1.5f, -1.f}};
    f.triangles = {{0, 1, 2}, {2, 3, 0}};
    f.material = 0;
    sc.meshes.push_back(f);
    Mesh light;  // facing down
    light.positions = {{-4.f, -4.f, 5.f}, {-4.f, 4.f, 5.f}, {4.f, 4.f, 5.f}, {4.f, -4.f, 5.f}};
    light.triangles = {{0, 1, 2}, {2, 3, 0}};
    light.material = 2;
    light.emission = Rgb(4.f);
    sc.meshes.push_back(light);
    Sphere s;
    s.center = Vec3(0.f);
    s.radius = 3.f;
    s.material = 1;
    sc.spheres.push_back(s);
    sc.camera = Camera(Vec3(0.f, -0.5f, 0.5f), Vec3(0.f, 0.3f, -1.f), Vec3(0.f, 1.f, 0.f), 50.f, kW, kH);
    sc.commit();
    RegionStats pt = render(sc, Algorithm::PT, MisHeuristic::Power, 128, 6);
    RegionStats lt = render(sc, Algorithm::LT, MisHeuristic::Power, 128, 6);
    RegionStats bpt = render(sc, Algorithm::BPT, MisHeuristic::Power, 64, 6);
    expectAgree(pt, lt, "pt vs lt inside glass");
    expectAgree(pt, bpt, "pt vs bpt inside glass");
    double total = 0;
    for (auto& m : lt.r) total += m.mean;
    EXPECT_GT(total, 0.1);
}
