// The image is a pure function of scene, settings, seed and samples per pixel:
// 1, 2 and 4 threads give the same bits, technique images included, for the
// techniques that splat onto other pixels (t <= 1) too.
#include <gtest/gtest.h>
#include <cstring>
#include <utility>
#include "renderer/progressive_renderer.h"
#include "analysis/sample_audit.h"
#include "scenes/scene_library.h"

namespace pl {
namespace {

struct Rendered {
    Image image;
    std::vector<Image> techniques;  // weighted, unweighted and weight images of every slot
};

Rendered render(const Scene& scene, const RenderSettings& st, int threads, int spp) {
    ProgressiveRenderer r(scene, st, true, threads);
    for (int i = 0; i < spp; ++i) r.renderIteration();
    Rendered out{r.film().image(), {}};
    for (int slot = 0; slot < r.integrator().plan().slotCount(); ++slot)
        for (auto kind :
             {Film::TechniqueImage::Weighted, Film::TechniqueImage::Unweighted, Film::TechniqueImage::Weight})
            out.techniques.push_back(r.film().techniqueImage(slot, kind));
    return out;
}

bool sameBits(const Image& a, const Image& b) {
    return a.rgb.size() == b.rgb.size() && std::memcmp(a.rgb.data(), b.rgb.data(), a.rgb.size() * sizeof(float)) == 0;
}

void expectSameBits(const Rendered& a, const Rendered& b, const std::string& what) {
    EXPECT_TRUE(sameBits(a.image, b.image)) << what << ": image";
    ASSERT_EQ(a.techniques.size(), b.techniques.size());
    for (size_t i = 0; i < a.techniques.size(); ++i)
        EXPECT_TRUE(sameBits(a.techniques[i], b.techniques[i])) << what << ": technique image " << i;
}

struct Case {
    const char* scene;
    Algorithm algorithm;
    SamplerKind sampler = SamplerKind::Independent;
};

class Determinism : public ::testing::TestWithParam<Case> {};

TEST_P(Determinism, SameBitsForOneTwoAndFourThreads) {
    const Case c = GetParam();
    Scene scene = scenes::loadScene(c.scene, 128, 96);
    RenderSettings st;
    st.algorithm = c.algorithm;
    st.maxLength = 6;
    st.seed = 7;
    st.sampler = c.sampler;
    const Rendered one = render(scene, st, 1, 2);
    double energy = 0;
    for (float v : one.image.rgb) energy += v;
    ASSERT_GT(energy, 0.0) << "a black image proves nothing";
    expectSameBits(one, render(scene, st, 2, 2), std::string(c.scene) + " 2 threads");
    expectSameBits(one, render(scene, st, 4, 2), std::string(c.scene) + " 4 threads");
}

INSTANTIATE_TEST_SUITE_P(Scenes, Determinism,
                         ::testing::Values(Case{"cornell-smallvcm", Algorithm::BPT},
                                           Case{"cornell-smallvcm", Algorithm::LT},
                                           Case{"furnace:lens=0.1", Algorithm::BPT}, Case{"caustic", Algorithm::LT},
                                           Case{"cornell-smallvcm", Algorithm::BPT, SamplerKind::Sobol},
                                           Case{"caustic", Algorithm::LT, SamplerKind::Sobol}));

// The stress suite's audited render adds its splats in the same order, and
// folds each iteration into the sums on one thread, where the progressive
// render folds bands of values in parallel (Film::endIteration): the same
// means and standard errors. 192 x 128 pixels are several bands.
TEST(Determinism, AuditedRenderSameBitsForAnyThreadCount) {
    ASSERT_GT(size_t(192 * 128 * 3), 2 * Film::kFoldGrain) << "the image must span several bands";
    Scene scene = scenes::loadScene("cornell-smallvcm", 192, 128);
    RenderSettings st;
    st.maxLength = 5;
    BidirectionalIntegrator integ(scene, st);
    auto run = [&](int threads) {
        Film film(192, 128, &integ.plan(), true);
        auditedRender(integ, film, 0, 3, 0, threads);
        return std::make_pair(film.image(), film.standardError());
    };
    const auto one = run(1);
    EXPECT_TRUE(sameBits(one.first, run(2).first));
    EXPECT_TRUE(sameBits(one.first, run(4).first));
    ProgressiveRenderer r(scene, st, false, 2);
    for (int i = 0; i < 3; ++i) r.renderIteration();
    EXPECT_TRUE(sameBits(one.first, r.film().image())) << "audited and progressive renders differ";
    EXPECT_TRUE(sameBits(one.second, r.film().standardError())) << "their standard errors differ";
}

}  // namespace
}  // namespace pl
