// The scene view and path inspector drawn headless and read back: every
// vertex of the sample's eye and light subpaths is drawn where the renderer's
// PathRecord puts it (projected here with glm's lookAt/perspective from the
// orbit camera's eye, target and field of view), connections carry the
// colour of the weight the render used, blocked shadow rays are dashed, and
// the step-by-step reveal follows the sampling order.
#include <gtest/gtest.h>
#include <glm/gtc/matrix_transform.hpp>
#include "renderer/bpt.h"
#include "renderer/sample_replay.h"
#include "scenes/scene_library.h"
#include "viz/canvas.h"
#include "viz/colormap.h"
#include "viz/headless_context.h"
#include "viz/path_steps.h"
#include "viz/scene_view.h"

using namespace pl;
using namespace pl::viz;

namespace {

struct Null : ContributionSink {
    void add(const Contribution&) override {}
};

// The first sample of pixel (x,y) whose record satisfies `want`.
PathRecord findRecord(const Scene& scene, const RenderSettings& s, int x, int y, auto want) {
    BidirectionalIntegrator integ(scene, s);
    Null sink;
    BidirectionalIntegrator::Scratch sc;
    PathRecord rec;
    for (uint64_t i = 0; i < 5000; ++i) {
        integ.sample(x, y, i, sink, sc, &rec);
        if (want(rec)) return rec;
    }
    ADD_FAILURE() << "no sample found";
    return rec;
}

bool near(const uint8_t* p, const Colour& c, int tol = 2) {
    return std::abs(p[0] - int(std::lround(c.x * 255))) <= tol && std::abs(p[1] - int(std::lround(c.y * 255))) <= tol &&
           std::abs(p[2] - int(std::lround(c.z * 255))) <= tol;
}

// Screen position by the textbook pipeline: clip = P V p, NDC, then pixels (y down).
glm::vec2 projectHere(const OrbitCamera& cam, int w, int h, const Vec3& p) {
    glm::mat4 V = glm::lookAt(cam.eye(), cam.target, cam.up);
    glm::mat4 P = glm::perspective(glm::radians(cam.fovY), float(w) / float(h), 0.01f, 1000.f);
    glm::vec4 c = P * V * glm::vec4(p, 1.f);
    return {(c.x / c.w * 0.5f + 0.5f) * float(w), (0.5f - c.y / c.w * 0.5f) * float(h)};
}

class SceneViewTest : public ::testing::Test {
protected:
    static void SetUpTestSuite() { context_ = new HeadlessContext(); }
    static void TearDownTestSuite() {
        delete context_;
        context_ = nullptr;
    }
    static HeadlessContext* context_;

    Rgba8Image draw(std::shared_ptr<const Scene> scene, const OrbitCamera& cam, const PathOverlay& overlay, int w,
                    int h, ProjectedPath* projected = nullptr) {
        SceneView view;
        view.setScene(scene);
        Framebuffer fb;
        fb.resize(w, h);
        fb.bind();
        Canvas c;
        c.begin(w, h);
        SceneViewOptions opt;
        opt.legend = false;
        ProjectedPath p = view.draw(c, {0, 0, float(w), float(h)}, h, cam, opt, overlay);
        c.end();
        if (projected) *projected = p;
        return fb.read();
    }
};
HeadlessContext* SceneViewTest::context_ = nullptr;

}  // namespace

TEST_F(SceneViewTest, SubpathVerticesAreDrawnWhereTheRecordSaysTheyAre) {
    auto scene = std::make_shared<const Scene>(scenes::loadScene("cornell-smallvcm-diffuse", 32, 32));
    RenderSettings s;
    s.maxLength = 6;
    PathRecord rec =
        findRecord(*scene, s, 16, 20, [](const PathRecord& r) { return r.eye.size() >= 4 && r.light.size() >= 3; });
    const int W = 640, H = 480;
    for (float yaw : {0.3f, 2.2f}) {
        OrbitCamera cam = defaultOrbit(*scene);
        cam.yaw += yaw;
        PathOverlay overlay;
        overlay.record = &rec;
        overlay.labels = false;
        ProjectedPath projected;
        Rgba8Image shot = draw(scene, cam, overlay, W, H, &projected);
        int checked = 0;
        // A marker may be hidden under a later one (light vertices in order, then eye vertices).
        auto hidden = [&](char side, size_t i, glm::vec2 p) {
            for (size_t j = 0; j < rec.eye.size(); ++j)
                if ((side == 'y' || j > i) && glm::length(projectHere(cam, W, H, rec.eye[j].p) - p) < 10.f) return true;
            for (size_t j = i + 1; side == 'y' && j < rec.light.size(); ++j)
                if (glm::length(projectHere(cam, W, H, rec.light[j].p) - p) < 10.f) return true;
            return false;
        };
        auto check = [&](const std::vector<VertexRecord>& vs, const Colour& colour, const char* side) {
            for (size_t i = 0; i < vs.size(); ++i) {
                glm::vec2 p = projectHere(cam, W, H, vs[i].p);
                if (p.x < 8 || p.y < 8 || p.x > W - 8 || p.y > H - 8) continue;
                if (hidden(side[0], i, p)) continue;
                const uint8_t* px = shot.at(int(p.x), int(p.y));
                EXPECT_TRUE(near(px, colour)) << side << i << " at " << p.x << "," << p.y << ": " << int(px[0]) << " "
                                              << int(px[1]) << " " << int(px[2]);
                ++checked;
            }
        };
        check(rec.light, kLightPathColour, "y");
        check(rec.eye, kEyePathColour, "z");  // drawn last: on top where they overlap
        EXPECT_GE(checked, 5);
    }
    // Without a record, nothing in the path colours is drawn at those places.
    OrbitCamera cam = defaultOrbit(*scene);
    Rgba8Image bare = draw(scene, cam, PathOverlay{}, W, H);
    for (size_t i = 1; i < rec.eye.size(); ++i) {
        glm::vec2 p = projectHere(cam, W, H, rec.eye[i].p);
        if (p.x < 8 || p.y < 8 || p.x > W - 8 || p.y > H - 8) continue;
        EXPECT_FALSE(near(bare.at(int(p.x), int(p.y)), kEyePathColour)) << i;
    }
}

TEST_F(SceneViewTest, ConnectionsAreColouredByTheirWeightAndBlockedOnesDashed) {
    auto scene = std::make_shared<const Scene>(scenes::loadScene("cornell-smallvcm", 32, 32));
    RenderSettings s;
    s.maxLength = 5;
    // A sample with a blocked connection (the mirror sphere shadows) and a visible one.
    auto blockedAndVisible = [](const PathRecord& r) {
        bool blocked = false, visible = false;
        for (auto& t : r.techniques) {
            if (t.hasSegment && t.st.s >= 2 && t.st.t >= 2 && !t.visible) blocked = true;
            if (t.hasSegment && t.st.s >= 2 && t.st.t >= 2 && t.visible && t.weight > 0.05) visible = true;
        }
        return blocked && visible;
    };
    PathRecord rec = findRecord(*scene, s, 16, 24, blockedAndVisible);
    const int W = 800, H = 600;
    OrbitCamera cam = defaultOrbit(*scene);
    int testedBlocked = 0, testedVisible = 0;
    for (size_t j = 0; j < rec.techniques.size(); ++j) {
        const TechniqueRecord& t = rec.techniques[j];
        if (!t.hasSegment || t.st.s < 2 || t.st.t < 2) continue;
        // Draw this one connection alone (a reveal showing only it) to see its pixels unobstructed.
        PathReveal only;
        only.light.assign(rec.light.size(), false);
        only.eye.assign(rec.eye.size(), false);
        only.technique.assign(rec.techniques.size(), false);
        only.technique[j] = true;
        PathOverlay overlay;
        overlay.record = &rec;
        overlay.reveal = &only;
        overlay.labels = false;
        Rgba8Image shot = draw(scene, cam, overlay, W, H);
        glm::vec2 a = projectHere(cam, W, H, t.from), b = projectHere(cam, W, H, t.to);
        if (glm::length(b - a) < 80.f) continue;
        const Colour want = t.visible ? Colour(viridis(float(t.weight)), 1.f) : kBlockedColour;
        int on = 0, off = 0;
        for (float u = 0.2f; u <= 0.8f; u += 0.005f) {
            glm::vec2 p = a + u * (b - a);
            if (p.x < 0 || p.y < 0 || p.x >= W || p.y >= H) continue;
            (near(shot.at(int(p.x), int(p.y)), want, 3) ? on : off)++;
        }
        (t.visible ? testedVisible : testedBlocked)++;
        if (t.visible) {
            EXPECT_GT(on, 0.9 * (on + off)) << techniqueName(t.st) << " w=" << t.weight;
        } else {  // dashes: both the colour and gaps along the segment
            EXPECT_GT(on, 0.3 * (on + off)) << techniqueName(t.st);
            EXPECT_GT(off, 0.15 * (on + off)) << techniqueName(t.st);
        }
    }
    EXPECT_GE(testedBlocked, 1);
    EXPECT_GE(testedVisible, 1);
}

TEST_F(SceneViewTest, EmptyRecordAndZeroContributionDrawWithoutPath) {
    auto scene = std::make_shared<const Scene>(scenes::loadScene("cornell-smallvcm-diffuse", 16, 16));
    PathRecord empty;  // e.g. a sample whose subpaths ended at once
    std::vector<PathStep> steps = pathSteps(empty);
    ASSERT_EQ(steps.size(), 1u);  // only the combination
    PathReveal rv = revealSteps(empty, steps, -1);
    PathOverlay overlay;
    overlay.record = &empty;
    overlay.reveal = &rv;
    ProjectedPath projected;
    draw(scene, defaultOrbit(*scene), overlay, 320, 240, &projected);
    EXPECT_TRUE(projected.eye.empty());
    EXPECT_TRUE(projected.connections.empty());
}

TEST(PathStepsTest, StepsFollowTheSamplingOrder) {
    Scene scene = scenes::loadScene("cornell-smallvcm-diffuse", 16, 16);
    RenderSettings s;
    s.maxLength = 5;
    PathRecord rec = findRecord(scene, s, 8, 10, [](const PathRecord& r) {
        bool s0 = false;
        for (auto& t : r.techniques) s0 |= t.st.s == 0;
        return s0 && r.light.size() >= 2 && r.eye.size() >= 3;
    });
    std::vector<PathStep> steps = pathSteps(rec);
    ASSERT_EQ(steps.size(), rec.light.size() + rec.eye.size() + rec.techniques.size() + 1);
    EXPECT_EQ(steps.front().kind, StepKind::LightVertex);  // emission first
    EXPECT_EQ(steps.front().index, 0);
    EXPECT_EQ(steps.back().kind, StepKind::Combination);
    size_t firstEye = 0;
    while (steps[firstEye].kind != StepKind::EyeVertex) ++firstEye;
    // The whole light subpath is traced before the eye subpath.
    for (size_t i = 0; i < firstEye; ++i) EXPECT_NE(steps[i].kind, StepKind::EyeVertex);
    for (size_t i = 0; i < steps.size(); ++i) {
        if (steps[i].kind != StepKind::Technique) continue;
        const TechniqueRecord& t = rec.techniques[size_t(steps[i].index)];
        if (t.st.s == 0) {  // right after the eye vertex z_{t-1} that found the light
            ASSERT_GT(i, 0u);
            size_t j = i - 1;
            while (steps[j].kind == StepKind::Technique) --j;
            EXPECT_EQ(steps[j].kind, StepKind::EyeVertex);
            EXPECT_EQ(steps[j].index, t.st.t - 1);
        } else {
            EXPECT_GT(i, firstEye);  // connections need both subpaths
        }
    }
    // Revealing is cumulative and ends with everything visible.
    size_t lastShown = 0;
    for (int k = 0; k < int(steps.size()); ++k) {
        PathReveal r = revealSteps(rec, steps, k);
        size_t shown = std::count(r.light.begin(), r.light.end(), true) + std::count(r.eye.begin(), r.eye.end(), true) +
                       std::count(r.technique.begin(), r.technique.end(), true) + (r.combination ? 1 : 0);
        EXPECT_EQ(shown, size_t(k) + 1);
        EXPECT_GT(shown, lastShown);
        lastShown = shown;
    }
    PathReveal all = revealSteps(rec, steps, -1);
    EXPECT_TRUE(all.combination);
    // The texts carry the renderer's numbers.
    EXPECT_NE(steps.front().detail.find(formatNumber(rec.light[0].pdfFwd)), std::string::npos);
}

// Under VCM every merge is a step of its own, after the connections and in
// the render's order, with the render's numbers; stepping reveals one merge at a time.
TEST(PathStepsTest, MergesAreStepsWithTheRendersNumbers) {
    Scene scene = scenes::loadScene("cornell-smallvcm-diffuse", 16, 16);
    RenderSettings s;
    s.algorithm = Algorithm::VCM;
    s.maxLength = 5;
    s.mergeRadius = 0.2;
    SampleReplay replay(scene, s, 1);
    PathRecord rec;
    for (uint64_t i = 0; i < 64 && rec.merges.size() < 2; ++i) replay.record(8, 10, i, rec);
    ASSERT_GE(rec.merges.size(), 2u);
    const std::vector<PathStep> steps = pathSteps(rec);
    ASSERT_EQ(steps.size(), rec.light.size() + rec.eye.size() + rec.techniques.size() + rec.merges.size() + 1);
    const size_t first = steps.size() - 1 - rec.merges.size();
    for (size_t i = 0; i < first; ++i) EXPECT_NE(steps[i].kind, StepKind::Merge);
    for (size_t j = 0; j < rec.merges.size(); ++j) {
        const PathStep& step = steps[first + j];
        const MergeRecord& m = rec.merges[j];
        ASSERT_EQ(step.kind, StepKind::Merge);
        EXPECT_EQ(step.index, int(j));
        EXPECT_NE(step.title.find(m.eyeVertex), std::string::npos) << step.title;
        for (double v : {m.weight, m.kernel, m.distance})
            EXPECT_NE(step.detail.find(formatNumber(v)), std::string::npos) << step.detail;
        EXPECT_NE(step.detail.find(formatRgb(m.weighted)), std::string::npos) << step.detail;
        const PathReveal r = revealSteps(rec, steps, int(first + j));
        EXPECT_EQ(r.currentMerge, int(j));
        EXPECT_EQ(r.currentTechnique, -1);
        for (size_t q = 0; q < rec.merges.size(); ++q) EXPECT_EQ(r.merge[q], q <= j);
        EXPECT_FALSE(r.combination);
    }
    EXPECT_EQ(steps.back().kind, StepKind::Combination);
    EXPECT_NE(steps.back().detail.find(formatRgb(rec.mergeSum)), std::string::npos) << steps.back().detail;
    const PathReveal before = revealSteps(rec, steps, int(first) - 1);
    EXPECT_EQ(std::count(before.merge.begin(), before.merge.end(), true), 0);
}
