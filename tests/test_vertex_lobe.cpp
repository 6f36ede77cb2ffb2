// The lobes drawn at a vertex (renderer/vertex_lobe.h) are the renderer's own
// BSDF: a BSDF rebuilt from a path record evaluates to the fs the estimate
// used; Lambert's lobe is rho/pi cos with density cos/pi, symmetric about
// the normal; a mirror is one delta lobe in the reflected direction, glass
// two whose probabilities sum to 1; a larger Phong exponent a taller lobe.
#include <gtest/gtest.h>
#include <cmath>
#include "renderer/bpt.h"
#include "renderer/vertex_lobe.h"
#include "scenes/scene_builder.h"
#include "scenes/scene_library.h"

namespace pl {
namespace {

struct NullSink : ContributionSink {
    void add(const Contribution&) override {}
};

TEST(VertexLobe, RebuiltBsdfGivesTheRecordedFs) {
    Scene scene = scenes::loadScene("cornell-smallvcm", 48, 48);
    RenderSettings st;
    st.maxLength = 5;
    BidirectionalIntegrator integ(scene, st);
    NullSink sink;
    BidirectionalIntegrator::Scratch sc;
    int checked = 0;
    for (uint64_t i = 0; i < 40; ++i) {
        PathRecord rec;
        integ.sample(int(i % 4) * 12 + 4, 40, i, sink, sc, &rec);
        for (const TechniqueRecord& t : rec.techniques) {
            if (t.st.s < 2 || t.st.t < 2 || isBlack(t.fsEye)) continue;
            const VertexRecord& y = rec.light[size_t(t.st.s - 1)];
            const VertexRecord& z = rec.eye[size_t(t.st.t - 1)];
            const auto bz = recordedBsdf(scene, rec, false, t.st.t - 1);
            const auto by = recordedBsdf(scene, rec, true, t.st.s - 1);
            ASSERT_TRUE(bz && by);
            const Vec3 dir = glm::normalize(y.p - z.p);
            const Rgb fz = bz->evaluate(dir).f, fy = by->evaluate(-dir).f;
            for (int c = 0; c < 3; ++c) {
                EXPECT_NEAR(fz[c], t.fsEye[c], 1e-4 * t.fsEye[c] + 1e-9) << techniqueName(t.st);
                EXPECT_NEAR(fy[c], t.fsLight[c], 1e-4 * t.fsLight[c] + 1e-9) << techniqueName(t.st);
            }
            ++checked;
        }
    }
    EXPECT_GT(checked, 10);
}

Bsdf bsdfOf(const Material& m, const Vec3& wFix) {
    const Vec3 n(0.f, 0.f, 1.f);
    return Bsdf(m, m.diffuse, n, n, glm::normalize(wFix), TransportMode::Radiance);
}

TEST(VertexLobe, LambertIsRhoOverPiCosAndSymmetric) {
    const Material m = scenes::diffuse("white", Rgb(0.5f));
    const Lobe l = bsdfLobe(bsdfOf(m, Vec3(1.f, 0.f, 1.f)), Vec3(0.f, 0.f, 1.f), 12, 16);
    ASSERT_EQ(l.dirs.size(), 12u * 16u);
    for (size_t k = 0; k < l.dirs.size(); ++k) {
        const float cosT = l.dirs[k].z;
        EXPECT_NEAR(l.value[k], cosT > 0.f ? 0.5f / kPi * cosT : 0.f, 1e-5f) << k;
        EXPECT_NEAR(l.pdfW[k], cosT > 0.f ? cosT / kPi : 0.f, 1e-5f) << k;
    }
    EXPECT_TRUE(l.deltas.empty());
}

TEST(VertexLobe, MirrorIsOneDeltaInTheReflectedDirection) {
    const Lobe l = bsdfLobe(bsdfOf(scenes::mirror("mirror"), Vec3(1.f, 0.f, 1.f)), Vec3(0.f, 0.f, 1.f));
    ASSERT_EQ(l.deltas.size(), 1u);
    const Vec3 want = glm::normalize(Vec3(-1.f, 0.f, 1.f));
    EXPECT_GT(glm::dot(l.deltas[0].dir, want), 0.99999f);
    EXPECT_EQ(l.maxValue(), 0.f) << "a delta lobe has no finite f";
}

TEST(VertexLobe, GlassHasReflectionAndRefraction) {
    const Lobe l = bsdfLobe(bsdfOf(scenes::glass("glass", 1.5f), Vec3(1.f, 0.f, 1.f)), Vec3(0.f, 0.f, 1.f));
    ASSERT_EQ(l.deltas.size(), 2u);
    EXPECT_NEAR(l.deltas[0].probability + l.deltas[1].probability, 1.f, 1e-5f);
    EXPECT_LT(std::min(l.deltas[0].dir.z, l.deltas[1].dir.z), 0.f) << "one goes through the surface";
}

TEST(VertexLobe, LargerPhongExponentIsATallerLobe) {
    const Vec3 wFix(0.3f, 0.f, 1.f);
    const Lobe wide = bsdfLobe(bsdfOf(scenes::phong("p", Rgb(0.f), Rgb(0.8f), 10.f), wFix), Vec3(0, 0, 1), 48, 48);
    const Lobe narrow = bsdfLobe(bsdfOf(scenes::phong("p", Rgb(0.f), Rgb(0.8f), 200.f), wFix), Vec3(0, 0, 1), 48, 48);
    EXPECT_GT(narrow.maxValue(), 5.f * wide.maxValue());
}

}  // namespace
}  // namespace pl
