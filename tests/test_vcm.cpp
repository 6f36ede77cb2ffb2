// Vertex merging against closed forms and against BPT:
//  - furnace (a closed diffuse sphere of albedo rho emitting Le, paths up
//    to K segments carry L = Le (1 - rho^K) / (1 - rho)): PPM, BPM and VCM
//    within 3 standard errors. On a sphere the ball of radius r around a
//    surface point cuts out a cap of area exactly pi r^2 (Archimedes), so a
//    large radius (0.3 of the scene radius) leaves only the small bias of
//    the curvature (light vertices whose incoming direction is below the
//    eye vertex's horizon); a merge normalised without the pi (a wrong
//    kernel) must miss by many standard errors;
//  - the diffuse Cornell box: VCM's image mean agrees with BPT's within
//    3 standard errors plus the merging bias (the rate at which the bias
//    vanishes: test_vcm_consistency.cpp);
//  - sds: the caustic seen in the mirror (light, glass, glass, floor,
//    mirror, eye) has no (s,t) technique: BPT leaves the floor there in the
//    glass sphere's shadow, PPM, BPM and VCM show the caustic.
#include <gtest/gtest.h>
#include "renderer/progressive_renderer.h"
#include "renderer/vertex_merging.h"
#include "test_support.h"

using namespace pl;

namespace {

// Per-iteration image means (sum of weighted contributions / pixels), single-threaded;
// merges scaled by `mergeScale` (1: as rendered).
std::vector<double> iterationMeans(const Scene& scene, const RenderSettings& st, int iterations,
                                   double mergeScale = 1.0) {
    const int w = scene.camera.width(), h = scene.camera.height();
    BidirectionalIntegrator integ(scene, st);
    VertexMerging merging(scene, st, integ.plan(), double(w) * h);
    if (usesMerging(st.algorithm)) integ.setMerging(&merging);
    tbb::task_arena arena(1);
    struct Sink : ContributionSink {
        double sum = 0, mergeScale = 1;
        void add(const Contribution& c) override {
            sum += (c.weighted.x + c.weighted.y + c.weighted.z) / 3.0 * (c.merge ? mergeScale : 1.0);
        }
    } sink;
    sink.mergeScale = mergeScale;
    BidirectionalIntegrator::Scratch sc;
    std::vector<double> out;
    for (int it = 0; it < iterations; ++it) {
        if (usesMerging(st.algorithm)) merging.prepare(uint64_t(it), arena);
        sink.sum = 0;
        for (int y = 0; y < h; ++y)
            for (int x = 0; x < w; ++x) integ.sample(x, y, uint64_t(it), sink, sc);
        out.push_back(sink.sum / (double(w) * h));
    }
    return out;
}

constexpr double kRho = 0.6, kLe = 1.5;
constexpr int kK = 5;

RenderSettings furnaceSettings(Algorithm a, const Scene& scene) {
    RenderSettings st;
    st.algorithm = a;
    st.maxLength = kK;
    st.seed = 21;
    st.mergeRadius = 0.3 * scene.bounds().radius;
    return st;
}

}  // namespace

class VcmFurnace : public ::testing::TestWithParam<std::tuple<Algorithm, MisHeuristic>> {};

TEST_P(VcmFurnace, ImageMeanMatchesClosedForm) {
    auto [a, h] = GetParam();
    Scene scene = scenes::loadScene("furnace:albedo=0.6,emission=1.5", 12, 12);
    RenderSettings st = furnaceSettings(a, scene);
    st.heuristic = h;
    const test::MeanSe m = test::meanSe(iterationMeans(scene, st, 24));
    const double expected = kLe * (1.0 - std::pow(kRho, kK)) / (1.0 - kRho);
    std::printf("furnace %s %s: %.5f, closed form %.5f, se %.5f (%.2f se)\n", algorithmName(a), heuristicName(h),
                m.mean, expected, m.se, (m.mean - expected) / m.se);
    EXPECT_GT(m.se, 0.0);
    EXPECT_NEAR(m.mean, expected, 3 * m.se + 1e-6) << algorithmName(a) << " se " << m.se;
}

INSTANTIATE_TEST_SUITE_P(All, VcmFurnace,
                         ::testing::Combine(::testing::Values(Algorithm::PPM, Algorithm::BPM, Algorithm::VCM),
                                            ::testing::Values(MisHeuristic::Balance, MisHeuristic::Power)));

// The same estimator with the kernel 1 / (r^2 N_L) instead of 1 / (pi r^2 N_L) must fail the check.
TEST(VcmFurnace, KernelWithoutPiFails) {
    Scene scene = scenes::loadScene("furnace:albedo=0.6,emission=1.5", 12, 12);
    const double expected = kLe * (1.0 - std::pow(kRho, kK)) / (1.0 - kRho);
    for (Algorithm a : {Algorithm::PPM, Algorithm::VCM}) {
        const test::MeanSe m = test::meanSe(iterationMeans(scene, furnaceSettings(a, scene), 24, 3.14159265));
        EXPECT_GT(std::abs(m.mean - expected), 10 * m.se) << algorithmName(a);
    }
}

namespace {

Image render(const Scene& scene, RenderSettings st, int iterations) {
    ProgressiveRenderer r(scene, st, false, 2);
    for (int i = 0; i < iterations; ++i) r.renderIteration();
    return r.film().image();
}

double meanOf(const Image& img) {
    double s = 0;
    for (float v : img.rgb) s += v;
    return s / double(img.rgb.size());
}

RenderSettings cornellSettings(Algorithm a, double alpha) {
    RenderSettings st;
    st.algorithm = a;
    st.maxLength = 6;
    st.seed = 17;
    st.mergeAlpha = alpha;
    st.techniques = "all,-k1";  // the light seen directly (its edge's noise would dominate every error)
    return st;
}

}  // namespace

class VcmCornell : public ::testing::Test {
protected:
    static void SetUpTestSuite() {
        scene_ = new Scene(scenes::loadScene("cornell-smallvcm-diffuse", 32, 32));
        RenderSettings st = cornellSettings(Algorithm::BPT, 1.0);
        st.seed = 99;  // an independent reference
        reference_ = new Image(render(*scene_, st, 1024));
    }
    static void TearDownTestSuite() {
        delete scene_;
        delete reference_;
    }
    static Scene* scene_;
    static Image* reference_;
};
Scene* VcmCornell::scene_ = nullptr;
Image* VcmCornell::reference_ = nullptr;

// The image mean: the merging bias (a large radius, 0.05 of the scene radius) is below 2 %.
TEST_F(VcmCornell, ImageMeanAgreesWithBpt) {
    for (Algorithm a : {Algorithm::VCM, Algorithm::BPM}) {
        RenderSettings st = cornellSettings(a, 0.75);
        st.mergeRadius = 0.05 * scene_->bounds().radius;
        const std::vector<double> m = iterationMeans(*scene_, st, 32);
        const test::MeanSe v = test::meanSe(m);
        const double ref = meanOf(*reference_);
        EXPECT_NEAR(v.mean, ref, 3 * v.se + 0.02 * ref) << algorithmName(a) << " se " << v.se;
    }
}

// sds: the mirrored caustic. The caustic lands on the floor under the glass
// sphere, at (-0.3, 0, -0.6) below the point light and the sphere's centre;
// the mirror x = -1.6 shows it at the virtual point (-2.9, 0, -0.6).
TEST(VcmSds, MirroredCausticOnlyWithMerging) {
    Scene scene = scenes::loadScene("sds", 128, 96);
    Vec2 raster;
    ASSERT_TRUE(scene.camera.rasterPosition(scene.camera.sampleLens(0.5f, 0.5f), Vec3(-2.9f, 0.f, -0.6f), raster));
    auto regionMean = [&](const Image& img) {
        double s = 0;
        int n = 0;
        for (int y = int(raster.y) - 2; y <= int(raster.y) + 2; ++y)
            for (int x = int(raster.x) - 2; x <= int(raster.x) + 2; ++x, ++n)
                for (int c = 0; c < 3; ++c) s += img.rgb[(size_t(y) * img.width + x) * 3 + c] / 3.0;
        return s / n;
    };
    RenderSettings st;
    st.maxLength = 6;
    st.seed = 4;
    st.algorithm = Algorithm::BPT;
    const double bpt = regionMean(render(scene, st, 16));
    for (Algorithm a : {Algorithm::PPM, Algorithm::BPM, Algorithm::VCM}) {
        st.algorithm = a;
        st.mergeRadius = 0.03;
        const double merged = regionMean(render(scene, st, 16));
        std::printf("sds mirrored caustic at pixel (%.0f, %.0f): bpt %.4f, %s %.4f\n", raster.x, raster.y, bpt,
                    algorithmName(a), merged);
        EXPECT_GT(merged, 4.0 * bpt + 0.05) << algorithmName(a);
    }
}
