// The per-pixel sample explorer (analysis/pixel_samples.h, pixel_study.h):
// the recorded contributions sum, in the film's order, to the rendered pixel
// bit for bit; the statistics obey their identities; a listed sample replays
// to the same contribution.
#include <gtest/gtest.h>
#include "analysis/pixel_study.h"
#include "renderer/progressive_renderer.h"
#include "scenes/scene_library.h"

namespace pl {
namespace {

Image render(const Scene& scene, const RenderSettings& s, int spp) {
    ProgressiveRenderer r(scene, s, false, 2);
    for (int i = 0; i < spp; ++i) r.renderIteration();
    return r.film().image();
}

RenderSettings settingsFor(Algorithm a, MisHeuristic h = MisHeuristic::Power) {
    RenderSettings s;
    s.algorithm = a;
    s.heuristic = h;
    s.seed = 7;
    return s;
}

struct Case {
    const char* scene;
    Algorithm algo;
    int x, y, w, h;  // the region
};

class PixelTotal : public ::testing::TestWithParam<Case> {};

// The identity: sum of the recorded w f/p in the film's order == the film.
TEST_P(PixelTotal, EqualsTheRenderedPixelBitForBit) {
    const Case c = GetParam();
    const Scene scene = scenes::loadScene(c.scene, 24, 24);
    const RenderSettings s = settingsFor(c.algo);
    const int spp = 12;
    const Image img = render(scene, s, spp);
    const PixelSamples ps = recordPixelSamples(scene, s, {c.x, c.y, c.w, c.h}, spp);
    ASSERT_EQ(ps.iterations, spp);
    bool splats = false;
    for (const RegionContribution& r : ps.contributions) splats = splats || r.c.splat;
    EXPECT_TRUE(splats) << "the region receives splats from other pixels";
    for (int y = c.y; y < c.y + c.h; ++y)
        for (int x = c.x; x < c.x + c.w; ++x) {
            const Rgb v = filmValue(ps, x, y), want = img.at(x, y);
            EXPECT_TRUE(v == want) << "pixel " << x << "," << y << ": (" << v.x << " " << v.y << " " << v.z
                                   << ") != rendered (" << want.x << " " << want.y << " " << want.z << ")";
            EXPECT_GT(want.x + want.y + want.z, 0.f);
        }
}

INSTANTIATE_TEST_SUITE_P(Scenes, PixelTotal,
                         ::testing::Values(Case{"cornell-smallvcm", Algorithm::BPT, 2, 8, 1, 1},
                                           Case{"cornell-smallvcm", Algorithm::LT, 2, 8, 1, 1},
                                           Case{"cornell-smallvcm", Algorithm::BPT, 5, 9, 3, 2},
                                           Case{"caustic", Algorithm::BPT, 15, 13, 1, 1},
                                           Case{"caustic", Algorithm::LT, 15, 13, 1, 1}));

// Each heuristic's technique means add up to its pixel value, the variance
// shares to 1, and the unweighted f/p does not depend on the heuristic.
TEST(PixelStudy, IdentitiesOfTheStatistics) {
    const Scene scene = scenes::loadScene("cornell-smallvcm", 16, 16);
    PixelStudyRequest q;
    q.settings = settingsFor(Algorithm::BPT);
    q.region = {1, 5, 1, 1};
    q.iterations = 16;
    q.compareHeuristics = true;
    const PixelStudy p = studyPixel(scene, q);
    ASSERT_TRUE(p.complete);
    ASSERT_EQ(p.breakdown.heuristics.size(), 3u);
    double shares = 0, means = 0;
    for (const TechniqueStatistics& t : p.statistics.techniques) {
        shares += t.share;
        means += t.value;
    }
    EXPECT_NEAR(shares, 1.0, 1e-9);
    EXPECT_NEAR(means, p.statistics.value, 1e-12 * std::max(1.0, p.statistics.value));
    const double total = (double(p.statistics.total.x) + p.statistics.total.y + p.statistics.total.z) / 3.0;
    EXPECT_NEAR(p.statistics.value, total, 1e-6 * total) << "double sums against the film's float sums";
    for (size_t h = 0; h < 3; ++h) {
        double sum = 0;
        for (const auto& r : p.breakdown.rows) sum += r.weighted[h];
        EXPECT_NEAR(sum, p.breakdown.totals[h], 1e-12 * std::max(1.0, sum));
    }
    // Unweighted: rerun under another heuristic, the f/p sums are the same numbers.
    RenderSettings other = q.settings;
    other.heuristic = MisHeuristic::Uniform;
    const TechniquePlan plan(scene, other.maxLength, techniqueMask(other));
    const PixelStatistics u = pixelStatistics(recordPixelSamples(scene, other, q.region, q.iterations), plan);
    for (size_t j = 0; j < u.techniques.size(); ++j)
        EXPECT_EQ(u.techniques[j].unweighted, p.statistics.techniques[j].unweighted) << j;
    // The largest contributions come largest first and the first is the overall max.
    ASSERT_FALSE(p.statistics.largest.empty());
    double best = 0;
    for (const TechniqueStatistics& t : p.statistics.techniques) best = std::max(best, t.max);
    EXPECT_EQ(contributionValue(p.samples.contributions[size_t(p.statistics.largest[0])].c.weighted), best);
}

// The histogram's layers count every positive contribution once, in the bin of its value.
TEST(PixelStudy, HistogramCountsEveryContribution) {
    const Scene scene = scenes::loadScene("cornell-smallvcm", 16, 16);
    PixelStudyRequest q;
    q.settings = settingsFor(Algorithm::BPT);
    q.region = {1, 5, 1, 1};
    q.iterations = 8;
    const PixelStudy p = studyPixel(scene, q);
    uint64_t n = p.histogram.zeros;
    for (int b = 0; b < p.histogram.bins; ++b) n += p.histogram.binTotal(b);
    EXPECT_EQ(n, p.samples.contributions.size());
    for (const RegionContribution& r : p.samples.contributions) {
        const double v = contributionValue(r.c.weighted);
        if (v <= 0) continue;
        const int b = p.histogram.binOf(v);
        EXPECT_LE(p.histogram.binLow(b), std::log10(v) + 1e-12);
        EXPECT_GT(p.histogram.binLow(b + 1), std::log10(v) - 1e-12);
    }
}

// A listed contribution replays: the source pixel's sample, recorded as the
// inspector records it, holds the same technique with the same numbers, landing here.
TEST(PixelStudy, ListedSampleReplaysInTheInspector) {
    const Scene scene = scenes::loadScene("cornell-smallvcm", 16, 16);
    const RenderSettings s = settingsFor(Algorithm::BPT);
    const PixelSamples ps = recordPixelSamples(scene, s, {1, 5, 1, 1}, 16);
    const TechniquePlan plan(scene, s.maxLength, techniqueMask(s));
    const PixelStatistics st = pixelStatistics(ps, plan, 20);
    const BidirectionalIntegrator integ(scene, s);
    // The listed largest, and each technique's maximum (splats among them).
    std::vector<int> replay = st.largest;
    for (const TechniqueStatistics& t : st.techniques)
        if (t.maxIndex >= 0) replay.push_back(t.maxIndex);
    int splats = 0;
    for (int i : replay) {
        const RegionContribution& r = ps.contributions[size_t(i)];
        splats += r.c.splat;
        struct Null : ContributionSink {
            void add(const Contribution&) override {}
        } sink;
        BidirectionalIntegrator::Scratch sc;
        PathRecord rec;
        integ.sample(r.sourceX, r.sourceY, r.sample, sink, sc, &rec);
        bool found = false;
        for (const TechniqueRecord& t : rec.techniques)
            if (t.st == r.c.st && t.pixelX == 1 && t.pixelY == 5 && t.weighted == r.c.weighted &&
                t.unweighted == r.c.unweighted)
                found = true;
        EXPECT_TRUE(found) << "(" << r.c.st.s << "," << r.c.st.t << ") sample " << r.sample << " of " << r.sourceX
                           << "," << r.sourceY;
    }
    EXPECT_GT(splats, 0) << "some are splats from other pixels";
}

TEST(PixelStudy, BadRequestsAreRefused) {
    const Scene scene = scenes::loadScene("cornell-smallvcm", 16, 16);
    PixelStudyRequest q;
    q.region = {16, 0, 1, 1};
    EXPECT_THROW(studyPixel(scene, q), std::invalid_argument);
    q.region = {14, 14, 3, 1};
    EXPECT_THROW(studyPixel(scene, q), std::invalid_argument);
    q.region = {0, 0, 1, 1};
    q.iterations = 0;
    EXPECT_THROW(studyPixel(scene, q), std::invalid_argument);
}

}  // namespace
}  // namespace pl
