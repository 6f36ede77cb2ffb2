// RenderSession: the background render loop behind the GUI. Its snapshots
// must be the renderer's own numbers (compared with a ProgressiveRenderer run
// on this thread), commands must restart/pause/reset as documented, bad
// settings must be rejected with the old state kept, and switching scenes
// while rendering must neither crash nor hang.
#include <gtest/gtest.h>
#include "scenes/scene_library.h"
#include "session/render_session.h"

using namespace pl;

namespace {

std::shared_ptr<const Scene> smallScene(const std::string& name = "cornell-smallvcm-diffuse", int size = 24) {
    return std::make_shared<const Scene>(scenes::loadScene(name, size, size));
}

RenderSettings settings(int maxLength = 4) {
    RenderSettings s;
    s.maxLength = maxLength;
    s.seed = 7;
    return s;
}

}  // namespace

TEST(RenderSession, SnapshotIsTheProgressiveRenderersImage) {
    auto scene = smallScene();
    RenderSession session(2);
    // The target before the scene: set after it, the render thread could run
    // past it in between (a 24x24 iteration takes well under a millisecond).
    session.setTarget(3, 0);
    session.setScene(scene, settings());
    ASSERT_TRUE(session.waitUntilIdle(120));
    auto snap = session.snapshot();
    EXPECT_EQ(snap->stats.state, SessionState::Done);
    ASSERT_EQ(snap->stats.spp, 3u);

    ProgressiveRenderer ref(*scene, settings(), true, 2);
    for (int i = 0; i < 3; ++i) ref.renderIteration();
    Image a = snap->image, b = ref.film().image();
    ASSERT_EQ(a.rgb.size(), b.rgb.size());
    // Splats (t <= 1) are added atomically in thread order: equal up to float rounding.
    for (size_t i = 0; i < a.rgb.size(); ++i) EXPECT_NEAR(a.rgb[i], b.rgb[i], 1e-4f * (1.f + std::abs(b.rgb[i]))) << i;
    EXPECT_EQ(snap->stats.techniqueBytes, 0u);  // no technique images requested: no buffers
    EXPECT_GT(ref.film().techniqueBytes(), 0u);
    EXPECT_EQ(snap->stats.perTechnique.size(), size_t(ref.integrator().plan().slotCount()));
    EXPECT_GT(snap->stats.rays, 0u);
    EXPECT_GT(snap->stats.samplesPerSecond, 0.0);
}

TEST(RenderSession, TechniqueImagesAreTheFilmsDownsampled) {
    auto scene = smallScene();
    RenderSession session(2);
    TechniqueImageRequest req;
    req.kind = Film::TechniqueImage::Unweighted;
    req.thumbnails = {{1, 2}, {2, 1}, {0, 3}, {3, 0}};  // (3,0) is impossible with a pinhole
    req.factor = 4;
    req.large = Technique{1, 2};
    session.requestTechniqueImages(req);
    session.setTarget(2, 0);
    session.setScene(scene, settings(3));
    ASSERT_TRUE(session.waitUntilIdle(120));
    auto snap = session.snapshot();
    ASSERT_EQ(snap->techniqueSpp, 2u);
    ASSERT_EQ(snap->thumbnails.size(), 3u);  // the impossible one is left out
    ASSERT_TRUE(snap->large.has_value());
    const Image& full = snap->large->image;
    ASSERT_EQ(full.width, 24);
    const TechniqueSnapshot& t12 = snap->thumbnails[0];
    EXPECT_EQ(t12.st, (Technique{1, 2}));
    ASSERT_EQ(t12.image.width, 6);
    // A thumbnail pixel is the mean of a 4x4 block of the full-resolution image.
    for (int y = 0; y < 6; ++y)
        for (int x = 0; x < 6; ++x) {
            Rgb sum(0.f);
            for (int j = 0; j < 4; ++j)
                for (int i = 0; i < 4; ++i) sum += full.at(4 * x + i, 4 * y + j);
            Rgb mean = sum / 16.f, got = t12.image.at(x, y);
            EXPECT_NEAR(got.x, mean.x, 1e-5f + 1e-5f * mean.x);
            EXPECT_NEAR(got.z, mean.z, 1e-5f + 1e-5f * mean.z);
        }
    // The unweighted (1,2) image estimates direct light: not black.
    float total = 0.f;
    for (float v : full.rgb) total += v;
    EXPECT_GT(total, 0.f);
}

// The grid's request: every technique at thumbnail resolution, the cell
// opened large at full resolution. One opened after the render stopped shows
// its thumbnail until full-resolution samples arrive, with the thumbnail's count.
TEST(RenderSession, OnlyTheLargeTechniqueIsKeptAtFullResolution) {
    auto scene = smallScene();
    RenderSession session(2);
    TechniqueImageRequest req;
    req.thumbnails = {{1, 2}, {2, 1}};
    req.factor = 4;
    req.large = Technique{1, 2};
    session.requestTechniqueImages(req);  // before the scene: from the first iteration on
    session.setTarget(3, 0);
    session.setScene(scene, settings(3));
    ASSERT_TRUE(session.waitUntilIdle(120));
    auto snap = session.snapshot();
    ASSERT_TRUE(snap->large.has_value());
    EXPECT_EQ(snap->large->factor, 1);
    EXPECT_EQ(snap->large->spp, 3u);
    ASSERT_EQ(snap->thumbnails.size(), 2u);
    EXPECT_EQ(snap->thumbnails[1].spp, 3u);
    const size_t slots = size_t(snap->plan->slotCount());
    EXPECT_EQ(snap->stats.techniqueBytes, (24 * 24 + slots * 6 * 6) * 8 * sizeof(float));

    req.large = Technique{2, 1};
    session.requestTechniqueImages(req);
    ASSERT_TRUE(session.waitUntilIdle(120));
    snap = session.snapshot();
    ASSERT_TRUE(snap->large.has_value());
    EXPECT_EQ(snap->large->factor, 4);
    EXPECT_EQ(snap->large->spp, 3u);
    const Image& thumb = snap->thumbnails[1].image;
    ASSERT_EQ(snap->large->image.width, 24);
    for (int y = 0; y < 24; ++y)
        for (int x = 0; x < 24; ++x) EXPECT_EQ(snap->large->image.at(x, y).y, thumb.at(x / 4, y / 4).y);

    session.setTarget(5, 0);  // rendering on: (2,1) accumulates at full resolution from here
    ASSERT_TRUE(session.waitUntilIdle(120));
    snap = session.snapshot();
    EXPECT_EQ(snap->large->factor, 1);
    EXPECT_EQ(snap->large->spp, 2u);
    EXPECT_EQ(snap->thumbnails[1].spp, 5u);
}

// VCM: a merging cell opened large is kept at full resolution too.
TEST(RenderSession, AMergingCellOpenedLargeIsAtFullResolution) {
    auto scene = smallScene();
    RenderSession session(2);
    TechniqueImageRequest req;
    req.thumbnails = {{1, 2}, Technique::mergeCell(2)};
    req.factor = 4;
    req.large = Technique::mergeCell(2);
    session.requestTechniqueImages(req);
    RenderSettings st = settings(3);
    st.algorithm = Algorithm::VCM;
    session.setTarget(2, 0);
    session.setScene(scene, st);
    ASSERT_TRUE(session.waitUntilIdle(120));
    auto snap = session.snapshot();
    ASSERT_TRUE(snap->large.has_value());
    EXPECT_EQ(snap->large->st, Technique::mergeCell(2));
    EXPECT_EQ(snap->large->factor, 1);
    EXPECT_EQ(snap->large->spp, 2u);
    ASSERT_EQ(snap->thumbnails.size(), 2u);
    EXPECT_EQ(snap->thumbnails[1].st, Technique::mergeCell(2));
    EXPECT_EQ(snap->thumbnails[1].factor, 4);
}

TEST(RenderSession, DownsampleAveragesPartialBlocks) {
    Image img(3, 1);
    img.set(0, 0, Rgb(1.f));
    img.set(1, 0, Rgb(3.f));
    img.set(2, 0, Rgb(10.f));
    Image d = RenderSession::downsample(img, 2);
    ASSERT_EQ(d.width, 2);
    EXPECT_FLOAT_EQ(d.at(0, 0).x, 2.f);
    EXPECT_FLOAT_EQ(d.at(1, 0).x, 10.f);  // the partial block averages the one pixel it covers
}

TEST(RenderSession, SettingsRestartAndBadSettingsAreRejected) {
    auto scene = smallScene();
    RenderSession session(2);
    session.setTarget(2, 0);
    session.setScene(scene, settings());
    ASSERT_TRUE(session.waitUntilIdle(120));
    const uint64_t g0 = session.snapshot()->stats.generation;

    RenderSettings bad = settings();
    bad.techniques = "s0x";
    EXPECT_THROW(session.setSettings(bad), std::invalid_argument);
    EXPECT_EQ(session.settings().techniques, "all");  // kept

    RenderSettings pt = settings();
    pt.algorithm = Algorithm::PT;
    session.setSettings(pt);
    ASSERT_TRUE(session.waitUntilIdle(120));
    auto snap = session.snapshot();
    EXPECT_GT(snap->stats.generation, g0);
    EXPECT_EQ(snap->settings.algorithm, Algorithm::PT);
    EXPECT_EQ(snap->stats.spp, 2u);
    EXPECT_FALSE(snap->plan->active(2, 1));  // light tracing's (s,1) is not part of PT
    EXPECT_TRUE(snap->plan->active(1, 2));
}

TEST(RenderSession, PauseKeepsTheAccumulationAndResetClearsIt) {
    auto scene = smallScene();
    RenderSession session(2);
    session.setTarget(2, 0);
    session.setScene(scene, settings());
    ASSERT_TRUE(session.waitUntilIdle(120));
    session.setPaused(true);
    session.setTarget(0, 0);  // no limit, but paused
    ASSERT_TRUE(session.waitUntilIdle(120));
    auto paused = session.snapshot();
    EXPECT_EQ(paused->stats.state, SessionState::Paused);
    EXPECT_EQ(paused->stats.spp, 2u);
    session.setTarget(3, 0);
    session.setPaused(false);
    ASSERT_TRUE(session.waitUntilIdle(120));
    EXPECT_EQ(session.snapshot()->stats.spp, 3u);
    session.reset();
    ASSERT_TRUE(session.waitUntilIdle(120));
    auto after = session.snapshot();
    EXPECT_GT(after->stats.generation, paused->stats.generation);
    EXPECT_EQ(after->stats.spp, 3u);  // reset, then rendered to the target again
}

TEST(RenderSession, SwitchingScenesWhileRenderingNeitherCrashesNorHangs) {
    std::vector<std::shared_ptr<const Scene>> scenes = {smallScene("cornell-smallvcm", 48), smallScene("furnace", 16),
                                                        smallScene("point-over-plane", 16),
                                                        smallScene("cornell-smallvcm-diffuse", 32)};
    RenderSession session(2);
    session.setTarget(1, 0);
    for (int round = 0; round < 3; ++round)
        for (auto& s : scenes) session.setScene(s, settings(6));  // no waiting: each cancels the last
    ASSERT_TRUE(session.waitUntilIdle(120));
    auto snap = session.snapshot();
    EXPECT_EQ(snap->scene, scenes.back());
    EXPECT_EQ(snap->stats.width, 32);
    EXPECT_EQ(snap->stats.spp, 1u);
}

TEST(RenderSession, InspectReplaysTheRendersSample) {
    auto scene = smallScene();
    RenderSession session(1);
    session.setScene(scene, settings());
    PathRecord a, b;
    ASSERT_TRUE(session.inspect(12, 15, 5, a));
    BidirectionalIntegrator integ(*scene, settings());
    struct Null : ContributionSink {
        void add(const Contribution&) override {}
    } sink;
    BidirectionalIntegrator::Scratch sc;
    integ.sample(12, 15, 5, sink, sc, &b);
    EXPECT_EQ(a.light.size(), b.light.size());
    EXPECT_EQ(a.eye.size(), b.eye.size());
    ASSERT_EQ(a.techniques.size(), b.techniques.size());
    for (size_t i = 0; i < a.techniques.size(); ++i) EXPECT_EQ(a.techniques[i].weight, b.techniques[i].weight);
    EXPECT_EQ(a.pixelSum, b.pixelSum);
    EXPECT_FALSE(session.inspect(-1, 0, 0, a));  // outside the image
    EXPECT_FALSE(session.inspect(24, 0, 0, a));
}

TEST(RenderSession, SceneAndSettingsAreTheLastCommandedAtEveryMoment) {
    // Also while the render thread rebuilds its renderer (large technique buffers).
    auto big = smallScene("cornell-smallvcm", 256), small = smallScene("furnace", 16);
    RenderSession session(2);
    RenderSettings s = settings(10);
    for (int i = 0; i < 20; ++i) {
        auto scene = i % 2 ? small : big;
        s.seed = uint64_t(i);
        session.setScene(scene, s);
        for (int j = 0; j < 50; ++j) {
            ASSERT_EQ(session.scene(), scene);
            ASSERT_EQ(session.settings().seed, uint64_t(i));
            PathRecord rec;
            ASSERT_TRUE(session.inspect(3, 3, 0, rec));
        }
    }
    session.setTarget(1, 0);
    ASSERT_TRUE(session.waitUntilIdle(120));
    EXPECT_EQ(session.snapshot()->scene, small);
    EXPECT_EQ(session.snapshot()->settings.seed, 19u);
}

namespace {

RenderSettings vcmSettings(double radius = 0.0) {
    RenderSettings s = settings(4);
    s.algorithm = Algorithm::VCM;
    s.mergeRadius = radius;
    return s;
}

// A ProgressiveRenderer on this thread after `iterations` iterations: its store is that of sample iterations - 1.
std::unique_ptr<ProgressiveRenderer> renderedBy(const Scene& scene, const RenderSettings& s, int iterations) {
    auto r = std::make_unique<ProgressiveRenderer>(scene, s, false, 2);
    for (int i = 0; i < iterations; ++i) r->renderIteration();
    return r;
}

bool samePoint(const LightVertexPoint& a, const StoredLightVertex& b) {
    return a.p == b.p && a.beta == b.beta && a.depth == b.depth;
}

// The cloud is the store's mergeable vertices j * M / n (all of them when n = M), in order.
bool cloudIsStore(const LightVertexCloud& c, const LightVertexStore& store) {
    const size_t m = store.mergeableCount(), n = c.points.size();
    if (c.mergeable != m || n > m) return false;
    for (size_t j = 0; j < n; ++j)
        if (!samePoint(c.points[j], store.vertex(store.mergeable(n == m ? j : j * m / n)))) return false;
    return true;
}

}  // namespace

TEST(RenderSession, LightVerticesAreTheLastFinishedIterationsStore) {
    auto scene = smallScene();
    RenderSession session(2);
    session.setTarget(3, 0);
    session.setScene(scene, vcmSettings());
    session.requestLightVertices(size_t(1) << 30);
    ASSERT_TRUE(session.waitUntilIdle(120));
    auto snap = session.snapshot();
    ASSERT_EQ(snap->stats.spp, 3u);
    ASSERT_TRUE(snap->lightVertices);
    const LightVertexCloud& cloud = *snap->lightVertices;
    EXPECT_EQ(cloud.iteration, 2u);
    EXPECT_EQ(cloud.generation, snap->stats.generation);

    auto ref = renderedBy(*scene, vcmSettings(), 3);
    const LightVertexStore& store = ref->merging()->store();
    ASSERT_GT(store.mergeableCount(), 100u);
    EXPECT_EQ(cloud.stored, store.vertexCount());
    EXPECT_EQ(cloud.points.size(), store.mergeableCount());  // under the budget: every mergeable vertex
    EXPECT_TRUE(cloudIsStore(cloud, store));
    EXPECT_EQ(cloud.radius, ref->merging()->radius());
    // The check can fail: the previous iteration's store is another one.
    auto previous = renderedBy(*scene, vcmSettings(), 2);
    EXPECT_FALSE(cloudIsStore(cloud, previous->merging()->store()));

    // A budget: that many, evenly spread over the store.
    session.requestLightVertices(50);
    ASSERT_TRUE(session.waitUntilIdle(120));
    snap = session.snapshot();
    ASSERT_TRUE(snap->lightVertices);
    EXPECT_EQ(snap->lightVertices->points.size(), 50u);
    EXPECT_EQ(snap->lightVertices->budget, 50u);
    EXPECT_TRUE(cloudIsStore(*snap->lightVertices, store));

    // Off, and for an algorithm without merging: none.
    session.requestLightVertices(0);
    ASSERT_TRUE(session.waitUntilIdle(120));
    EXPECT_FALSE(session.snapshot()->lightVertices);
    session.requestLightVertices(1000);
    session.setSettings(settings(4));
    ASSERT_TRUE(session.waitUntilIdle(120));
    EXPECT_EQ(session.snapshot()->stats.spp, 3u);
    EXPECT_FALSE(session.snapshot()->lightVertices);
}

TEST(RenderSession, MergeQueryIsTheStoresOwnAnswer) {
    auto scene = smallScene();
    const RenderSettings s = vcmSettings(0.08);  // large enough to find several vertices at 24x24
    RenderSession session(2);
    session.setTarget(3, 0);
    session.setScene(scene, s);
    ASSERT_TRUE(session.waitUntilIdle(120));  // the three iterations done: the live store is the third's
    auto ref = renderedBy(*scene, s, 3);
    auto first = renderedBy(*scene, s, 1);
    const LightVertexStore& store = ref->merging()->store();
    // Query at some stored vertices (so that something is found) and one point in the air.
    MergeQuery q;
    for (size_t j = 0; j < store.mergeableCount(); j += store.mergeableCount() / 5)
        q.at.push_back(store.vertex(store.mergeable(j)).p);
    q.at.push_back(scene->bounds().center);
    for (uint64_t sample : {2u, 0u}) {  // the render's own store (the last iteration), then a replay
        q.sample = sample;
        session.requestMergeQuery(q);
        ASSERT_TRUE(session.waitUntilIdle(120));
        auto snap = session.snapshot();
        ASSERT_TRUE(snap->merges);
        const MergeQueryResult& m = *snap->merges;
        EXPECT_TRUE(m.query == q);
        EXPECT_EQ(m.live, sample == 2);
        const VertexMerging& vm = *(sample == 2 ? ref : first)->merging();
        EXPECT_EQ(m.radius, vm.radius());
        ASSERT_EQ(m.found.size(), q.at.size());
        size_t total = 0;
        std::vector<uint32_t> expect;
        for (size_t k = 0; k < q.at.size(); ++k) {
            vm.store().query(q.at[k], float(vm.radius()), expect);
            ASSERT_EQ(m.found[k].size(), expect.size()) << k;
            for (size_t i = 0; i < expect.size(); ++i)
                EXPECT_TRUE(samePoint(m.found[k][i], vm.store().vertex(expect[i])));
            // Independently: the mergeable vertices within r, by brute force.
            size_t within = 0;
            for (size_t j = 0; j < vm.store().mergeableCount(); ++j) {
                const Vec3 d = vm.store().vertex(vm.store().mergeable(j)).p - q.at[k];
                within += glm::dot(d, d) < float(vm.radius()) * float(vm.radius());
            }
            EXPECT_EQ(m.found[k].size(), within) << k;
            if (sample == 2 && k + 1 < q.at.size()) {  // at least itself
                EXPECT_GE(m.found[k].size(), 1u) << k;
            }
            total += m.found[k].size();
        }
        EXPECT_GT(total, 0u);
    }
    // A new seed restarts: the answer is taken again, from the new store.
    RenderSettings s2 = s;
    s2.seed = 8;
    auto old = session.snapshot()->merges;
    session.setSettings(s2);
    ASSERT_TRUE(session.waitUntilIdle(120));
    auto snap = session.snapshot();
    ASSERT_TRUE(snap->merges);
    EXPECT_EQ(snap->merges->generation, snap->stats.generation);
    EXPECT_NE(snap->merges->generation, old->generation);
    session.requestMergeQuery(std::nullopt);
    ASSERT_TRUE(session.waitUntilIdle(120));
    EXPECT_FALSE(session.snapshot()->merges);
}
