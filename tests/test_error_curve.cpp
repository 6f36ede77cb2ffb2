// The GUI's live error against time (analysis/error_curve.h, measured by
// RenderSession): every point must be the error of the image the snapshot
// shows, checkpoints must be geometric in time, the curve of a finished
// configuration must be kept when the settings change (and dropped for a new
// scene or reference), and on the furnace (closed form) relMSE must fall as
// 1/spp. Labels must read back through `pathlab converge --algos` parsing.
#include <gtest/gtest.h>
#include <cmath>
#include "analysis/convergence.h"
#include "analysis/reference_file.h"
#include "scenes/scene_library.h"
#include "session/render_session.h"

using namespace pl;

namespace {

std::shared_ptr<const Scene> furnace(int size = 40) {
    return std::make_shared<const Scene>(scenes::loadScene("furnace", size, size));
}

RenderSettings settings(Algorithm a = Algorithm::BPT, int maxLength = 6) {
    RenderSettings s;
    s.algorithm = a;
    s.maxLength = maxLength;
    s.seed = 11;
    return s;
}

std::shared_ptr<const ReferenceImages> analytic(const Scene& scene, int maxLength = 6) {
    return std::make_shared<const ReferenceImages>(loadReferenceFor("analytic", scene, "furnace", maxLength, false));
}

// The session is paused between renders, so that the commands given since the
// last one (scene, settings, reference) all apply before its first iteration.
std::shared_ptr<const SessionSnapshot> renderTo(RenderSession& session, int spp) {
    session.setTarget(spp, 0);
    session.setPaused(false);
    EXPECT_TRUE(session.waitUntilIdle(300));
    auto snap = session.snapshot();
    session.setPaused(true);
    EXPECT_TRUE(session.waitUntilIdle(300));  // the pause published before the next commands
    return snap;
}

}  // namespace

TEST(ErrorCurve, LabelsReadBackAsTheSameConfiguration) {
    RenderSettings base;
    for (Algorithm a : {Algorithm::PT, Algorithm::LT, Algorithm::BPT})
        for (MisHeuristic h : {MisHeuristic::Balance, MisHeuristic::Power, MisHeuristic::Uniform})
            for (int flags = 0; flags < 4; ++flags)
                for (const char* mask : {"all", "all,-s0t3,-s1t2", "none,s1t2"}) {
                    RenderSettings s = base;
                    s.algorithm = a;
                    s.heuristic = h;
                    s.russianRoulette = flags & 1;
                    s.explicitMis = flags & 2;
                    s.techniques = mask;
                    const std::string label = configurationLabel(s);
                    std::vector<ConvergenceConfig> c = parseConfigurations(label, base);
                    ASSERT_EQ(c.size(), 1u) << label;
                    EXPECT_EQ(c[0].settings.algorithm, a) << label;
                    EXPECT_EQ(c[0].settings.heuristic, h) << label;
                    EXPECT_EQ(c[0].settings.russianRoulette, s.russianRoulette) << label;
                    EXPECT_EQ(c[0].settings.explicitMis, s.explicitMis) << label;
                    EXPECT_EQ(c[0].settings.techniques, s.techniques) << label;
                }
}

TEST(ErrorCurve, CheckpointsAreGeometricInTime) {
    ErrorCurve c;
    EXPECT_FALSE(c.due(0.5, 0));  // nothing rendered yet
    EXPECT_TRUE(c.due(0.01, 1));
    c.points.push_back({1.0, 4, {}});
    EXPECT_FALSE(c.due(1.1, 5));
    EXPECT_FALSE(c.due(2.0, 4));  // no new sample
    EXPECT_TRUE(c.due(1.0 * ErrorCurve::kSpacing, 5));
}

TEST(ErrorCurve, PointsAreTheErrorOfTheShownImage) {
    auto scene = furnace();
    auto ref = analytic(*scene);
    RenderSession session(2);
    session.setPaused(true);  // commands between renders take effect together (renderTo)
    session.setScene(scene, settings());
    session.setReference(ref);
    auto snap = renderTo(session, 48);
    ASSERT_EQ(snap->stats.spp, 48u);
    ASSERT_EQ(snap->reference, ref);
    EXPECT_TRUE(snap->referenceNote.empty()) << snap->referenceNote;
    const ErrorCurve& c = snap->errorCurve;
    EXPECT_EQ(c.label, "bpt:power");
    EXPECT_EQ(c.generation, snap->stats.generation);
    ASSERT_GE(c.points.size(), 3u);
    // The last point is the final image, measured exactly as error_metrics.h does.
    const ErrorPoint& last = c.points.back();
    EXPECT_EQ(last.spp, 48u);
    EXPECT_EQ(last.seconds, snap->stats.seconds);
    const ErrorMetrics e = errorMetrics(snap->image, ref->image);
    EXPECT_EQ(last.error.relMse, e.relMse);
    EXPECT_EQ(last.error.rmse, e.rmse);
    EXPECT_EQ(last.error.mape, e.mape);
    // Geometric spacing (the final point may come sooner: the render stopped).
    for (size_t i = 1; i + 1 < c.points.size(); ++i) {
        EXPECT_GT(c.points[i].spp, c.points[i - 1].spp);
        EXPECT_GE(c.points[i].seconds, c.points[i - 1].seconds * ErrorCurve::kSpacing * (1 - 1e-12));
    }
    // Unbiased: relMSE ~ 1/spp. A 40x40x3 furnace averages 4800 terms, so one
    // run's slope is within about +-0.05 of -1; the tolerance is 0.15.
    std::vector<double> spp, rel;
    for (const ErrorPoint& p : c.points) {
        spp.push_back(double(p.spp));
        rel.push_back(p.error.relMse);
    }
    ASSERT_GE(spp.back() / spp.front(), 4.0);
    EXPECT_NEAR(logLogSlope(spp, rel), -1.0, 0.15);
}

TEST(ErrorCurve, EarlierConfigurationsAreKept) {
    auto scene = furnace(24);
    RenderSession session(2);
    session.setPaused(true);  // commands between renders take effect together (renderTo)
    session.setScene(scene, settings());
    session.setReference(analytic(*scene));
    auto first = renderTo(session, 16);
    const ErrorCurve bpt = first->errorCurve;
    ASSERT_GE(bpt.points.size(), 2u);
    ASSERT_TRUE(first->errorHistory);
    EXPECT_TRUE(first->errorHistory->empty());

    session.setSettings(settings(Algorithm::PT));
    auto second = renderTo(session, 16);
    ASSERT_EQ(second->errorHistory->size(), 1u);
    const ErrorCurve& kept = second->errorHistory->front();
    EXPECT_EQ(kept.label, "bpt:power");
    EXPECT_EQ(kept.generation, bpt.generation);
    ASSERT_EQ(kept.points.size(), bpt.points.size());
    EXPECT_EQ(kept.points.back().error.relMse, bpt.points.back().error.relMse);
    EXPECT_EQ(second->errorCurve.label, "pt:power");
    EXPECT_NE(second->errorCurve.generation, bpt.generation);

    session.reset();  // the same configuration again: a second curve of it
    auto third = renderTo(session, 16);
    ASSERT_EQ(third->errorHistory->size(), 2u);
    EXPECT_EQ((*third->errorHistory)[1].label, "pt:power");

    session.clearErrorHistory();
    auto cleared = renderTo(session, 17);
    EXPECT_TRUE(cleared->errorHistory->empty());
    EXPECT_FALSE(cleared->errorCurve.points.empty());  // the running one goes on

    // At most kErrorHistory earlier curves, the oldest dropped first.
    for (size_t i = 0; i < RenderSession::kErrorHistory + 2; ++i) {
        RenderSettings s = settings(i % 2 ? Algorithm::PT : Algorithm::LT);
        s.seed = 100 + i;
        session.setSettings(s);
        renderTo(session, 2);
    }
    auto many = session.snapshot();
    EXPECT_EQ(many->errorHistory->size(), RenderSession::kErrorHistory);
    EXPECT_EQ(many->errorHistory->back().settings.seed, 100 + RenderSession::kErrorHistory);

    // A new scene: earlier curves are not comparable any more.
    session.setScene(furnace(24), settings());
    auto fresh = renderTo(session, 2);
    EXPECT_TRUE(fresh->errorHistory->empty());
}

TEST(ErrorCurve, MismatchedReferenceIsRejectedAndTheOldOneKept) {
    auto scene = furnace(24);
    auto ref = analytic(*scene);
    RenderSession session(2);
    session.setPaused(true);  // commands between renders take effect together (renderTo)
    session.setScene(scene, settings());
    session.setReference(ref);
    auto other = analytic(*furnace(16));
    try {
        session.setReference(other);
        FAIL() << "a 16x16 reference was accepted for a 24x24 render";
    } catch (const std::invalid_argument& e) {
        EXPECT_NE(std::string(e.what()).find("16x16"), std::string::npos) << e.what();
        EXPECT_NE(std::string(e.what()).find("24x24"), std::string::npos) << e.what();
    }
    auto snap = renderTo(session, 2);
    EXPECT_EQ(snap->reference, ref);
    EXPECT_FALSE(snap->errorCurve.points.empty());

    // A reference made for another max length: measured, with a caveat.
    RenderSettings longer = settings(Algorithm::BPT, 9);
    session.setSettings(longer);
    snap = renderTo(session, 2);
    EXPECT_NE(snap->referenceNote.find("k <= 6"), std::string::npos) << snap->referenceNote;

    session.setReference(nullptr);
    snap = renderTo(session, 3);
    EXPECT_FALSE(snap->reference);
    EXPECT_TRUE(snap->errorCurve.points.empty());
}

TEST(ErrorCurve, ReferenceLoaderErrorsNameTheProblem) {
    auto scene = std::make_shared<const Scene>(scenes::loadScene("cornell-smallvcm-diffuse", 16, 16));
    try {
        loadReferenceFor("analytic", *scene, "cornell-smallvcm-diffuse", 5, false);
        FAIL();
    } catch (const std::exception& e) {
        EXPECT_NE(std::string(e.what()).find("no closed form"), std::string::npos) << e.what();
    }
    try {
        loadReferenceFor("/nonexistent/ref.exr", *scene, "cornell-smallvcm-diffuse", 5, false);
        FAIL();
    } catch (const std::exception& e) {
        EXPECT_NE(std::string(e.what()).find("/nonexistent/ref.exr"), std::string::npos) << e.what();
    }
}

TEST(ErrorCurve, ANewLengthsReferenceCanKeepTheCurves) {
    auto scene = furnace(24);
    RenderSession session(2);
    session.setPaused(true);  // commands between renders take effect together (renderTo)
    session.setScene(scene, settings(Algorithm::BPT, 6));
    session.setReference(analytic(*scene, 6));
    renderTo(session, 8);
    // The GUI's order when K changes with the closed form: settings, then the reference for the new K.
    session.setSettings(settings(Algorithm::BPT, 4));
    session.setReference(analytic(*scene, 4), true);
    auto snap = renderTo(session, 8);
    ASSERT_EQ(snap->errorHistory->size(), 1u);
    EXPECT_EQ(snap->errorHistory->front().settings.maxLength, 6);
    EXPECT_TRUE(snap->referenceNote.empty()) << snap->referenceNote;  // measured against the K = 4 closed form
    ASSERT_FALSE(snap->errorCurve.points.empty());
    EXPECT_EQ(snap->errorCurve.points.back().error.relMse, errorMetrics(snap->image, snap->reference->image).relMse);
    // "Clear earlier curves", then a restart: the curve running at the click is kept.
    session.clearErrorHistory();
    session.setSettings(settings(Algorithm::PT, 4));
    snap = renderTo(session, 8);
    ASSERT_EQ(snap->errorHistory->size(), 1u);
    EXPECT_EQ(snap->errorHistory->front().label, "bpt:power");
    EXPECT_EQ(snap->errorHistory->front().settings.maxLength, 4);
    // A different reference without keepHistory: the curves start afresh.
    session.setReference(analytic(*scene, 4));
    snap = renderTo(session, 9);
    EXPECT_TRUE(snap->errorHistory->empty());
}
