// pathlab-bench's own reference (--reference-algorithm pathlab): PathLab's BPT
// with a seed no equal-time run uses, so its errors are independent of the
// images it judges. One sample per pixel at that seed and at the equal-time
// run's seed must differ pixel by pixel (the same seed would give the same
// image: the check that catches it) and agree in mean within 4 standard
// errors of the per-pixel differences (both unbiased estimates of one image).
#include <gtest/gtest.h>
#include <cmath>
#include "bench/equal_time.h"
#include "renderer/progressive_renderer.h"
#include "renderer/render_settings.h"
#include "scenes/scene_library.h"

using namespace pl;

namespace {

Image oneIteration(const RenderSettings& st) {
    Scene scene = scenes::loadScene("cornell-smallvcm", 512, 512);
    ProgressiveRenderer r(scene, st, false, 2);
    r.renderIteration();
    return r.film().image();
}

}  // namespace

// The reference's settings are the equal-time run's but for the seed.
TEST(BenchReference, TheEqualTimeSettingsButTheSeed) {
    const RenderSettings run = bench::equalTimeSettings(), ref = bench::referenceSettings();
    EXPECT_NE(ref.seed, run.seed);
    EXPECT_EQ(ref.algorithm, run.algorithm);
    EXPECT_EQ(ref.heuristic, run.heuristic);
    EXPECT_EQ(ref.russianRoulette, run.russianRoulette);
    EXPECT_EQ(ref.maxLength, run.maxLength);
    EXPECT_EQ(ref.sampler, run.sampler);
    EXPECT_EQ(ref.connectionRoulette, run.connectionRoulette);
    EXPECT_EQ(run.algorithm, Algorithm::BPT);
    EXPECT_EQ(run.heuristic, MisHeuristic::Power);
    EXPECT_TRUE(run.russianRoulette);
}

TEST(BenchReference, SeedOfItsOwn) {
    const Image ref = bench::renderPathLabReference(1, 2);
    const Image run = oneIteration(bench::equalTimeSettings());
    ASSERT_EQ(ref.rgb.size(), run.rgb.size());
    size_t equal = 0, n = ref.rgb.size();
    double sum = 0, sum2 = 0;
    for (size_t i = 0; i < n; ++i) {
        const double d = double(ref.rgb[i]) - double(run.rgb[i]);
        equal += d == 0.0 && ref.rgb[i] > 0.f;
        sum += d;
        sum2 += d * d;
    }
    EXPECT_LT(equal, n / 100) << "the reference repeats the equal-time run's samples";
    const double mean = sum / double(n), se = std::sqrt((sum2 / double(n) - mean * mean) / double(n));
    EXPECT_LT(std::abs(mean), 4.0 * se) << "mean difference " << mean << ", standard error " << se;
}
