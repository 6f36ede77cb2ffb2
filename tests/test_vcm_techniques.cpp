// Vertex merging in the technique grid: one merging cell per path length
// k >= 2 (weighted, unweighted and mean-weight images like every (s,t)
// cell); the weighted images of all connections and merges sum to the
// final image; the merging cells cover the Heckbert classes with a
// non-specular interior vertex (the sds scene's L S S D S E is no longer
// uncovered), and the statistics report the light vertex store.
#include <gtest/gtest.h>
#include <algorithm>
#include "io/render_output.h"
#include "renderer/progressive_renderer.h"
#include "test_support.h"

using namespace pl;

namespace {
RenderSettings settings(Algorithm a) {
    RenderSettings st;
    st.algorithm = a;
    st.maxLength = 5;
    st.seed = 8;
    st.mergeRadius = 0.1;
    return st;
}
}  // namespace

TEST(VcmTechniques, WeightedImagesOfConnectionsAndMergesSumToTheImage) {
    Scene scene = scenes::loadScene("cornell-smallvcm-diffuse", 16, 16);
    for (Algorithm a : {Algorithm::VCM, Algorithm::BPM, Algorithm::PPM}) {
        ProgressiveRenderer r(scene, settings(a), true, 2);
        for (int i = 0; i < 4; ++i) r.renderIteration();
        const TechniquePlan& plan = r.integrator().plan();
        const Image img = r.film().image();
        std::vector<double> sum(img.rgb.size(), 0.0);
        double mergeEnergy = 0.0, mergeWeight = 0.0;
        for (int slot = 0; slot < plan.slotCount(); ++slot) {
            const Image w = r.film().techniqueImage(slot, Film::TechniqueImage::Weighted);
            for (size_t i = 0; i < sum.size(); ++i) sum[i] += w.rgb[i];
            if (!plan.slotTechnique(slot).merge) continue;
            for (float v : w.rgb) mergeEnergy += v;
            for (float v : r.film().techniqueImage(slot, Film::TechniqueImage::Weight).rgb)
                mergeWeight = std::max(mergeWeight, double(v));
        }
        for (int k = 2; k <= 5; ++k) EXPECT_GE(plan.mergeSlot(k), 0) << algorithmName(a) << " k " << k;
        EXPECT_EQ(plan.mergeSlot(1), -1);
        EXPECT_GT(mergeEnergy, 0.0) << algorithmName(a);
        EXPECT_GT(mergeWeight, 0.0) << algorithmName(a);
        EXPECT_LE(mergeWeight, 1.0 + 1e-6) << algorithmName(a);
        for (size_t i = 0; i < sum.size(); ++i)
            ASSERT_NEAR(sum[i], img.rgb[i], 1e-4 * (1.0 + img.rgb[i])) << algorithmName(a) << " at " << i / 3;
    }
}

TEST(VcmTechniques, MergingCoversTheMirroredCausticClass) {
    Scene scene = scenes::loadScene("sds", 32, 24);
    auto classes = [&](Algorithm a) {
        BidirectionalIntegrator integ(scene, settings(a));
        return integ.plan().uncoveredPathClasses(5);
    };
    auto has = [](const std::vector<std::string>& v, const std::string& c) {
        return std::find(v.begin(), v.end(), c) != v.end();
    };
    const auto bpt = classes(Algorithm::BPT);
    EXPECT_TRUE(has(bpt, "L S S D S E"));
    for (Algorithm a : {Algorithm::PPM, Algorithm::BPM, Algorithm::VCM}) {
        const auto merged = classes(a);
        EXPECT_FALSE(has(merged, "L S S D S E")) << algorithmName(a);
        EXPECT_TRUE(has(merged, "L S S E")) << algorithmName(a);  // no vertex to merge at
        for (const std::string& c : merged) EXPECT_EQ(c.find('D'), std::string::npos) << c;
        BidirectionalIntegrator integ(scene, settings(a));
        EXPECT_TRUE(integ.plan().uncoveredLengths().empty() || integ.plan().uncoveredLengths() == std::vector<int>{1})
            << algorithmName(a);
    }
}

TEST(VcmTechniques, StatisticsReportTheLightVertexStore) {
    Scene scene = scenes::loadScene("cornell-smallvcm-diffuse", 16, 16);
    ProgressiveRenderer r(scene, settings(Algorithm::VCM), false, 1);
    r.renderIteration();
    const nlohmann::json j = renderStatsJson(r, scene);
    ASSERT_NE(r.merging(), nullptr);
    const LightVertexStore& store = r.merging()->store();
    EXPECT_GE(store.vertexCount(), size_t(16 * 16));  // y0 of every subpath at least
    EXPECT_EQ(j.at("light_vertices").get<size_t>(), store.vertexCount());
    EXPECT_EQ(j.at("light_vertex_store_bytes").get<size_t>(), store.bytes());
    EXPECT_GE(store.bytes(), store.vertexCount() * sizeof(StoredLightVertex));
    EXPECT_DOUBLE_EQ(j.at("merge_radius").get<double>(), r.merging()->radius());
    ProgressiveRenderer bpt(scene, settings(Algorithm::BPT), false, 1);
    bpt.renderIteration();
    EXPECT_FALSE(renderStatsJson(bpt, scene).contains("light_vertex_store_bytes"));
}

// Merges land on the eye sample's own pixel and the store is filled in a
// fixed order: the image does not depend on the number of threads, to the bit.
TEST(VcmTechniques, ImageIndependentOfThreadCount) {
    Scene scene = scenes::loadScene("cornell-smallvcm", 24, 24);
    for (Algorithm a : {Algorithm::VCM, Algorithm::PPM}) {
        ProgressiveRenderer one(scene, settings(a), true, 1), two(scene, settings(a), true, 2);
        for (int i = 0; i < 3; ++i) {
            one.renderIteration();
            two.renderIteration();
        }
        EXPECT_EQ(one.film().image().rgb, two.film().image().rgb) << algorithmName(a);
        const int slot = one.integrator().plan().mergeSlot(3);
        EXPECT_EQ(one.film().techniqueImage(slot, Film::TechniqueImage::Weighted).rgb,
                  two.film().techniqueImage(slot, Film::TechniqueImage::Weighted).rgb);
    }
}
