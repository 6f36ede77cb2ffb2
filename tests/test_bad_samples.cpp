// NaN, Inf and negative samples are counted per technique and never reach the
// image. Three small spheres in the diffuse Cornell box carry materials that
// no loader would accept but the renderer's Scene does: a NaN in the green
// reflectance (NaN samples), a red reflectance of 3e38 (f/p overflows to Inf)
// and a negative green reflectance (negative samples). Every contribution the
// integrator hands out is classified here independently (NaN if a component
// or the weight is NaN, else Inf if one is not finite, else negative if one is
// below 0); the film's per-technique counters must equal those counts, the
// image must be finite, non-negative and equal to the mean of the accepted
// contributions, and `render --stats` (renderStatsJson) must report the same
// numbers, per technique.
#include <gtest/gtest.h>
#include <map>
#include "io/render_output.h"
#include "renderer/progressive_renderer.h"
#include "test_support.h"

using namespace pl;

namespace {
constexpr int kW = 16, kH = 16, kIterations = 4;

Scene badMaterialScene() {
    Scene sc = scenes::cornellSmallVcm(false, false);
    const float nan = std::numeric_limits<float>::quiet_NaN();
    const Rgb bad[3] = {Rgb(0.5f, nan, 0.5f), Rgb(3e38f, 0.5f, 0.5f), Rgb(0.5f, -0.3f, 0.5f)};
    for (int i = 0; i < 3; ++i) {
        Material m;
        m.name = "bad " + std::to_string(i);
        m.diffuse = bad[i];
        sc.materials.push_back(m);
        Sphere s;
        s.center = Vec3(-0.7f + 0.7f * float(i), 0.2f, -0.95f);
        s.radius = 0.3f;
        s.material = int(sc.materials.size()) - 1;
        sc.spheres.push_back(s);
    }
    sc.camera = sc.camera.withSize(kW, kH);
    sc.commit();
    return sc;
}

enum class Kind { Good, NaN, Inf, Negative };
Kind classify(const Contribution& c) {
    const Rgb& u = c.unweighted;
    if (std::isnan(u.x) || std::isnan(u.y) || std::isnan(u.z) || std::isnan(c.weight)) return Kind::NaN;
    if (!std::isfinite(u.x) || !std::isfinite(u.y) || !std::isfinite(u.z) || !std::isfinite(c.weight)) return Kind::Inf;
    if (u.x < 0.f || u.y < 0.f || u.z < 0.f || c.weight < 0.f) return Kind::Negative;
    return Kind::Good;
}
}  // namespace

TEST(BadSamples, CountedPerTechniqueAndNeverInTheImage) {
    Scene scene = badMaterialScene();
    for (Algorithm a : {Algorithm::PT, Algorithm::LT, Algorithm::BPT}) {
        RenderSettings st;
        st.algorithm = a;
        st.maxLength = 5;
        st.seed = 3;
        ProgressiveRenderer r(scene, st, true, 2);
        for (int i = 0; i < kIterations; ++i) r.renderIteration();
        const Film& film = r.film();
        const TechniquePlan& plan = r.integrator().plan();

        // The same samples, one by one: the expected counts and image.
        std::vector<SampleCounters> expected(size_t(plan.slotCount()));
        std::vector<double> image(size_t(kW) * kH * 3, 0.0);
        test::forEachSample(r.integrator(), kW, kH, kIterations, [&](int, const Contribution& c) {
            SampleCounters& e = expected[size_t(c.slot)];
            switch (classify(c)) {
            case Kind::NaN: ++e.nan; break;
            case Kind::Inf: ++e.inf; break;
            case Kind::Negative: ++e.negative; break;
            case Kind::Good:
                for (int ch = 0; ch < 3; ++ch) image[(size_t(c.y) * kW + c.x) * 3 + ch] += c.weighted[ch] / kIterations;
            }
        });
        SampleCounters total;
        for (int slot = 0; slot < plan.slotCount(); ++slot) {
            const SampleCounters got = film.counters(slot), want = expected[size_t(slot)];
            const std::string name = std::string(algorithmName(a)) + " " + techniqueName(plan.slotTechnique(slot));
            EXPECT_EQ(got.nan, want.nan) << name;
            EXPECT_EQ(got.inf, want.inf) << name;
            EXPECT_EQ(got.negative, want.negative) << name;
            total.nan += want.nan;
            total.inf += want.inf;
            total.negative += want.negative;
        }
        EXPECT_EQ(film.counters(-1).nan, total.nan);
        EXPECT_EQ(film.counters(-1).inf, total.inf);
        EXPECT_EQ(film.counters(-1).negative, total.negative);
        // Each kind happened (else the test tests nothing).
        EXPECT_GT(total.nan, 0u) << algorithmName(a);
        EXPECT_GT(total.inf, 0u) << algorithmName(a);
        EXPECT_GT(total.negative, 0u) << algorithmName(a);

        // The image holds the accepted samples only.
        const Image img = film.image();
        for (size_t i = 0; i < img.rgb.size(); ++i) {
            ASSERT_TRUE(std::isfinite(img.rgb[i])) << algorithmName(a) << " value " << i;
            ASSERT_GE(img.rgb[i], 0.f) << algorithmName(a) << " value " << i;
            EXPECT_NEAR(img.rgb[i], image[i], 1e-5 * (image[i] + 1e-3)) << algorithmName(a) << " value " << i;
        }
        for (int slot = 0; slot < plan.slotCount(); ++slot)
            for (auto kind :
                 {Film::TechniqueImage::Weighted, Film::TechniqueImage::Unweighted, Film::TechniqueImage::Weight})
                for (float v : film.techniqueImage(slot, kind).rgb) ASSERT_TRUE(std::isfinite(v) && v >= 0.f);

        // `render --stats`: the same numbers, per technique.
        const nlohmann::json j = renderStatsJson(r, scene);
        EXPECT_EQ(j["nan"].get<uint64_t>(), total.nan);
        EXPECT_EQ(j["inf"].get<uint64_t>(), total.inf);
        EXPECT_EQ(j["negative"].get<uint64_t>(), total.negative);
        std::map<std::pair<int, int>, SampleCounters> listed;
        for (const nlohmann::json& e : j["bad_samples_by_technique"])
            listed[{e["s"].get<int>(), e["t"].get<int>()}] = {e["nan"].get<uint64_t>(), e["inf"].get<uint64_t>(),
                                                              e["negative"].get<uint64_t>()};
        for (int slot = 0; slot < plan.slotCount(); ++slot) {
            const Technique& t = plan.slotTechnique(slot);
            const SampleCounters want = expected[size_t(slot)];
            auto it = listed.find({t.s, t.t});
            if (want.nan + want.inf + want.negative == 0) {
                EXPECT_EQ(it, listed.end()) << techniqueName(t) << " listed without bad samples";
                continue;
            }
            ASSERT_NE(it, listed.end()) << techniqueName(t) << " missing from bad_samples_by_technique";
            EXPECT_EQ(it->second.nan, want.nan);
            EXPECT_EQ(it->second.inf, want.inf);
            EXPECT_EQ(it->second.negative, want.negative);
        }
    }
}

// A normal scene has none.
TEST(BadSamples, NoneInTheCornellBox) {
    Scene scene = scenes::loadScene("cornell-smallvcm", kW, kH);
    RenderSettings st;
    st.maxLength = 6;
    ProgressiveRenderer r(scene, st, false, 2);
    for (int i = 0; i < kIterations; ++i) r.renderIteration();
    const SampleCounters c = r.film().counters(-1);
    EXPECT_EQ(c.nan + c.inf + c.negative, 0u);
}
