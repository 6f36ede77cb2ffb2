// Independent estimators must agree: path tracing (s <= 1), light tracing
// (t <= 1) and BPT with each heuristic, each with its own seed, render the
// diffuse Cornell variant of SmallVCM (every path can be sampled by every
// technique), a glass caustic and a camera inside glass. The test of
// agreement_stats.h compares them per region (4x4 pixels, 64 regions) and
// per path length: every chi-square inside its 1e-4 band on both sides (so
// that neither a bias nor an overestimated standard error goes unseen), the
// aggregate z within 4 standard errors. Each test states the smallest
// relative bias it detects ((4 + 2) x the aggregate's relative standard
// error, 97.7% power) and asserts it; AgreementPower checks that
// deliberately biased estimators (mutants) fail. And the identity: the sum
// of the weighted technique images is the final image.
#include <gtest/gtest.h>
#include "agreement_stats.h"
#include "renderer/progressive_renderer.h"

using namespace pl;

namespace {
constexpr int kW = 32, kH = 32;

// Independent random numbers for each estimator.
uint64_t seedOf(Algorithm a, MisHeuristic h) { return 1000 + 10 * uint64_t(a) + uint64_t(h); }

test::RegionGrid grid(int maxLength) { return {kW, kH, 4, maxLength}; }

test::Estimate render(const Scene& scene, Algorithm a, MisHeuristic h, int iterations, int maxLength = 6) {
    RenderSettings st;
    st.algorithm = a;
    st.heuristic = h;
    st.seed = seedOf(a, h);
    return test::estimate1(scene, st, grid(maxLength), iterations);
}

// Passes the agreement test and detects a relative bias of `detects` (whole image).
// Lengths above chiSquareMaxLength: aggregate only (heavy-tailed samples there).
void expectAgree(const test::Estimate& a, const test::Estimate& b, const char* what, double detects,
                 int chiSquareMaxLength = 1 << 20) {
    test::AgreementLimits lim;
    lim.chiSquareMaxLength = chiSquareMaxLength;
    test::Agreement g = test::compare(a, b, lim);
    std::string rep = g.report(what);
    std::printf("%s", rep.c_str());
    EXPECT_TRUE(g.pass()) << what << "\n" << rep;
    EXPECT_LE(g.detectable(), detects) << what << ": the test is weaker than stated\n" << rep;
}
}  // namespace

// Detects a relative bias of all light of k >= 2 (97.7% power) of: pt~bpt 1.4%, lt~bpt 2.0%,
// pt~lt 1.9%, balance~power 1.5%, uniform~power 6.6%; per length 1.5-6% (the report lists them).
TEST(Agreement, PathTracingLightTracingAndBptAgreeOnDiffuseCornell) {
    Scene scene = scenes::loadScene("cornell-smallvcm-diffuse", kW, kH);
    test::Estimate pt = render(scene, Algorithm::PT, MisHeuristic::Power, 96);
    test::Estimate lt = render(scene, Algorithm::LT, MisHeuristic::Power, 96);
    test::Estimate bal = render(scene, Algorithm::BPT, MisHeuristic::Balance, 64);
    test::Estimate pow = render(scene, Algorithm::BPT, MisHeuristic::Power, 64);
    test::Estimate uni = render(scene, Algorithm::BPT, MisHeuristic::Uniform, 64);
    expectAgree(pt, pow, "pt~bpt:power", 0.015);
    expectAgree(lt, pow, "lt~bpt:power", 0.022);
    expectAgree(pt, lt, "pt~lt", 0.02);
    expectAgree(bal, pow, "bpt:balance~bpt:power", 0.015);
    // The uniform heuristic's samples are heavy-tailed beyond k = 2 (full weight for
    // poor techniques): those lengths are tested by their aggregates only.
    expectAgree(uni, pow, "bpt:uniform~bpt:power", 0.07, 2);
    // The estimate is not trivially zero: the lit box is bright.
    double total = 0;
    for (int r = 0; r < pow.grid.regions(); ++r) total += pow.at(0, r).mean;
    EXPECT_GT(total / pow.grid.regions(), 0.05);
}

TEST(Agreement, WeightedTechniqueImagesSumToTheFinalImage) {
    // Also a sun and glass (-0), an environment (-3), outward sphere lights (veach-mis), a caustic.
    for (const char* name : {"cornell-smallvcm", "cornell-smallvcm-diffuse", "cornell-smallvcm-0", "cornell-smallvcm-3",
                             "veach-mis", "caustic"}) {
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
// through the glass (s = 0). Both must agree, region by region (detects 3.1% of k >= 2).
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
    test::Estimate pt = render(scene, Algorithm::PT, MisHeuristic::Power, 256, 8);
    test::Estimate bpt = render(scene, Algorithm::BPT, MisHeuristic::Power, 96, 8);
    // PT's caustic (s = 0 through the glass) is heavy-tailed beyond k = 4: aggregates only there.
    expectAgree(pt, bpt, "pt~bpt glass sphere", 0.035, 4);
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
    test::Estimate pt = render(sc, Algorithm::PT, MisHeuristic::Power, 128, 6);
    test::Estimate lt = render(sc, Algorithm::LT, MisHeuristic::Power, 128, 6);
    test::Estimate bpt = render(sc, Algorithm::BPT, MisHeuristic::Power, 64, 6);
    // Light tracing through the glass is heavy-tailed beyond k = 3: aggregates only there.
    // Detects 8.9% (pt~lt) and 3.4% (pt~bpt) of k >= 2, far below eta^2 - 1.
    expectAgree(pt, lt, "pt~lt inside glass", 0.1, 3);
    expectAgree(pt, bpt, "pt~bpt inside glass", 0.035);
    double total = 0;
    for (int r = 0; r < lt.grid.regions(); ++r) total += lt.at(0, r).mean;
    EXPECT_GT(total, 0.1);
}
