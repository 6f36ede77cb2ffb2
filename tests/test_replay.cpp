// The path record of (pixel, sample) holds the numbers the render used, bit
// for bit: replaying with a record hands the film exactly the same
// contributions as the render; and the records of every pixel of an
// iteration, summed where they landed, rebuild the rendered image.
#include <gtest/gtest.h>
#include "renderer/progressive_renderer.h"
#include "test_support.h"

using namespace pl;

TEST(Replay, RecordedContributionsAreTheRenderedOnes) {
    // Path tracing and light tracing walk without the reverse densities when
    // no observer watches (WalkSettings::reverseDensities), with them when it does.
    for (const char* name : {"cornell-smallvcm", "cornell-smallvcm-diffuse", "furnace", "cornell-smallvcm+sobol",
                             "cornell-smallvcm+crr", "cornell-smallvcm+pt", "cornell-smallvcm+lt"}) {
        const std::string scenePart = std::string(name).substr(0, std::string(name).find('+'));
        Scene scene = scenes::loadScene(scenePart, 20, 20);
        RenderSettings st;
        if (std::string(name).ends_with("+sobol")) st.sampler = SamplerKind::Sobol;
        if (std::string(name).ends_with("+crr")) st.connectionRoulette = 0.3;  // connection roulette
        if (std::string(name).ends_with("+pt")) st.algorithm = Algorithm::PT;
        if (std::string(name).ends_with("+lt")) st.algorithm = Algorithm::LT;
        st.maxLength = 7;
        st.seed = 3;
        BidirectionalIntegrator integ(scene, st);
        BidirectionalIntegrator::Scratch sc;
        int compared = 0;
        for (int py = 0; py < 20; py += 3)
            for (int px = 0; px < 20; px += 3)
                for (uint64_t sample : {0ull, 5ull}) {
                    test::CollectSink plain, recorded;
                    integ.sample(px, py, sample, plain, sc);
                    PathRecord rec;
                    integ.sample(px, py, sample, recorded, sc, &rec);
                    ASSERT_EQ(plain.all.size(), recorded.all.size());
                    size_t r = 0;
                    for (size_t i = 0; i < plain.all.size(); ++i) {
                        const Contribution &a = plain.all[i], &b = recorded.all[i];
                        EXPECT_EQ(a.st, b.st);
                        EXPECT_EQ(a.x, b.x);
                        EXPECT_EQ(a.y, b.y);
                        EXPECT_EQ(a.weighted, b.weighted);  // bit for bit
                        EXPECT_EQ(a.unweighted, b.unweighted);
                        EXPECT_EQ(a.weight, b.weight);
                        // The record lists the same contribution with the same numbers.
                        while (r < rec.techniques.size() &&
                               !(rec.techniques[r].st == a.st && rec.techniques[r].visible &&
                                 !isBlack(rec.techniques[r].unweighted)))
                            ++r;
                        ASSERT_LT(r, rec.techniques.size());
                        const TechniqueRecord& tr = rec.techniques[r];
                        EXPECT_EQ(tr.unweighted, a.unweighted);
                        EXPECT_EQ(float(tr.weight), a.weight);
                        EXPECT_EQ(tr.weighted, a.weighted);
                        EXPECT_EQ(tr.pixelX, a.x);
                        EXPECT_EQ(tr.pixelY, a.y);
                        ++r;
                        ++compared;
                    }
                }
        EXPECT_GT(compared, 50) << name;
    }
}

TEST(Replay, RecordsRebuildTheRenderedImage) {
    Scene scene = scenes::loadScene("cornell-smallvcm", 16, 16);
    RenderSettings st;
    st.maxLength = 6;
    ProgressiveRenderer r(scene, st, false, 2);
    r.renderIteration();
    Image rendered = r.film().image();
    Image rebuilt(16, 16);
    BidirectionalIntegrator::Scratch sc;
    test::CollectSink sink;
    for (int y = 0; y < 16; ++y)
        for (int x = 0; x < 16; ++x) {
            PathRecord rec;
            r.integrator().sample(x, y, 0, sink, sc, &rec);
            for (const TechniqueRecord& t : rec.techniques)
                if (t.visible && t.pixelX >= 0)
                    rebuilt.set(t.pixelX, t.pixelY, rebuilt.at(t.pixelX, t.pixelY) + t.weighted);
        }
    double energy = 0;
    for (size_t i = 0; i < rendered.rgb.size(); ++i) {
        EXPECT_NEAR(rebuilt.rgb[i], rendered.rgb[i], 1e-5f * (1.f + std::abs(rendered.rgb[i])));
        energy += rendered.rgb[i];
    }
    EXPECT_GT(energy, 1.0);
}
