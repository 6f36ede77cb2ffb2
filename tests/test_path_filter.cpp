// `--paths EXPR` restricts the film to the paths of a class: the images for
// EXPR and for !EXPR sum to the unrestricted image, pixel by pixel and
// technique by technique (the same samples split in two; float sums of a
// different grouping: relative 1e-5), and each part is neither empty nor all.
#include <gtest/gtest.h>
#include <cmath>
#include "renderer/progressive_renderer.h"
#include "scenes/scene_library.h"

namespace pl {
namespace {

struct Rendered {
    Image image;
    std::vector<Image> techniques;  // weighted image of every slot
};

Rendered render(const Scene& scene, RenderSettings st, const std::string& paths) {
    st.paths = paths;
    ProgressiveRenderer r(scene, st, true, 1);
    for (int i = 0; i < 4; ++i) r.renderIteration();
    Rendered out{r.film().image(), {}};
    for (int slot = 0; slot < r.integrator().plan().slotCount(); ++slot)
        out.techniques.push_back(r.film().techniqueImage(slot, Film::TechniqueImage::Weighted));
    return out;
}

double total(const Image& im) {
    double s = 0;
    for (float v : im.rgb) s += v;
    return s;
}

void expectSum(const Image& a, const Image& b, const Image& all, const std::string& what) {
    ASSERT_EQ(a.rgb.size(), all.rgb.size());
    double maxAll = 0;
    for (float v : all.rgb) maxAll = std::max(maxAll, double(std::abs(v)));
    int bad = 0;
    for (size_t i = 0; i < all.rgb.size(); ++i) {
        const double sum = double(a.rgb[i]) + double(b.rgb[i]), want = all.rgb[i];
        if (std::abs(sum - want) > 1e-5 * std::abs(want) + 1e-7 * maxAll && bad++ < 3)
            ADD_FAILURE() << what << " value " << i << ": " << sum << " != " << want;
    }
}

struct Case {
    const char* scene;
    const char* expr;
};

class PathFilter : public ::testing::TestWithParam<std::tuple<Case, Algorithm>> {};

TEST_P(PathFilter, ExpressionAndComplementSumToAll) {
    const auto [c, algo] = GetParam();
    Scene scene = scenes::loadScene(c.scene, 32, 24);
    RenderSettings st;
    st.algorithm = algo;
    st.maxLength = 6;
    st.seed = 3;
    const Rendered all = render(scene, st, ""), in = render(scene, st, c.expr),
                   out = render(scene, st, std::string("!") + c.expr);
    const std::string what = std::string(c.scene) + " " + algorithmName(algo) + " " + c.expr;
    expectSum(in.image, out.image, all.image, what + " image");
    ASSERT_EQ(in.techniques.size(), all.techniques.size());
    for (size_t s = 0; s < all.techniques.size(); ++s)
        expectSum(in.techniques[s], out.techniques[s], all.techniques[s],
                  what + " technique slot " + std::to_string(s));
    // PT samples a caustic only when an eye path hits the small light through the glass (s = 0):
    // too rare for 4 spp at 32x24, so there the class may be empty.
    if (algo != Algorithm::PT || std::string(c.expr) != "L S+ D E") {
        EXPECT_GT(total(in.image), 0.0) << what << ": the class is empty";
    }
    EXPECT_GT(total(out.image), 0.0) << what << ": the class is everything";
}

INSTANTIATE_TEST_SUITE_P(Scenes, PathFilter,
                         ::testing::Combine(::testing::Values(Case{"cornell-smallvcm", "L .* S .* E"},
                                                              Case{"cornell-smallvcm", "L D E"},
                                                              Case{"caustic", "L S+ D E"}),
                                            ::testing::Values(Algorithm::PT, Algorithm::LT, Algorithm::BPT)));

TEST(PathFilter, NoExpressionIsTheSameImageBitForBit) {
    // "L .* E" matches every path: the image equals the unrestricted one exactly.
    Scene scene = scenes::loadScene("caustic", 32, 24);
    RenderSettings st;
    st.maxLength = 6;
    const Rendered all = render(scene, st, ""), every = render(scene, st, "L .* E");
    EXPECT_EQ(all.image.rgb, every.image.rgb);
}

TEST(PathFilter, ABadExpressionIsRefusedInOneLine) {
    Scene scene = scenes::loadScene("caustic", 16, 16);
    RenderSettings st;
    st.paths = "L S+ (D E";
    EXPECT_THROW(BidirectionalIntegrator(scene, st), std::invalid_argument);
}

}  // namespace
}  // namespace pl
