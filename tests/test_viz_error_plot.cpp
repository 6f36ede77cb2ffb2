// The live error plot (viz/error_plot.h) draws the session's own numbers:
// each measured point of each curve lands, in its curve's colour, where
// plotFrame() maps it; the running configuration is the last series and
// carries the slope guide; the reference noise floor is drawn.
#include <gtest/gtest.h>
#include <cstdlib>
#include "analysis/reference_file.h"
#include "scenes/scene_library.h"
#include "session/render_session.h"
#include "viz/canvas.h"
#include "viz/error_plot.h"
#include "viz/gl_resources.h"
#include "viz/headless_context.h"

using namespace pl;
using namespace pl::viz;

namespace {

Rgba8Image draw(const LogLogPlot& plot, int w, int h) {
    Framebuffer fb;
    fb.resize(w, h);
    fb.bind();
    Canvas c;
    c.begin(w, h);
    drawLogLogPlot(c, {0, 0, float(w), float(h)}, plot, 1);
    c.end();
    return fb.read();
}

// Rgba8Image rows are top-down (Framebuffer::read).
bool near(const Rgba8Image& img, glm::vec2 p, const Colour& c, int radius = 1) {
    for (int dy = -radius; dy <= radius; ++dy)
        for (int dx = -radius; dx <= radius; ++dx) {
            int x = int(p.x) + dx, y = int(p.y) + dy;
            if (x < 0 || y < 0 || x >= img.width || y >= img.height) continue;
            const uint8_t* px = img.at(x, y);
            if (std::abs(px[0] - c.x * 255.f) < 3 && std::abs(px[1] - c.y * 255.f) < 3 &&
                std::abs(px[2] - c.z * 255.f) < 3)
                return true;
        }
    return false;
}

}  // namespace

TEST(ErrorPlot, DrawsTheSessionsPointsWhereTheFrameMapsThem) {
    HeadlessContext gl;
    auto scene = std::make_shared<const Scene>(scenes::loadScene("furnace", 24, 24));
    RenderSettings s;
    s.maxLength = 5;
    auto ref = std::make_shared<ReferenceImages>(loadReferenceFor("analytic", *scene, "furnace", 5, false));
    ref->relMseFloor = 3e-7;  // as a rendered reference's sidecar would say
    RenderSession session(2);
    session.setPaused(true);  // paused while configuring: the reference applies from the first iteration on
    session.setScene(scene, s);
    session.setReference(ref);
    session.setTarget(24, 0);
    session.setPaused(false);
    ASSERT_TRUE(session.waitUntilIdle(300));
    s.algorithm = Algorithm::LT;
    session.setSettings(s);
    ASSERT_TRUE(session.waitUntilIdle(300));
    auto snap = session.snapshot();
    ASSERT_EQ(snap->errorHistory->size(), 1u);
    ASSERT_GE(snap->errorCurve.points.size(), 2u);

    LogLogPlot plot = liveErrorPlot(*snap->errorHistory, snap->errorCurve, ref->relMseFloor);
    ASSERT_EQ(plot.series.size(), 2u);
    EXPECT_EQ(plot.series[0].label, "bpt:power k<=5");
    EXPECT_EQ(plot.series[1].label, "now: lt:power k<=5");
    EXPECT_EQ(plot.guideSeries, 1);
    const int W = 900, H = 560;
    Rgba8Image img = draw(plot, W, H);
    if (const char* dump = std::getenv("PATHLAB_DUMP_PLOT")) writePng(dump, img);
    PlotFrame f = plotFrame({0, 0, float(W), float(H)}, plot, 1);
    const ErrorCurve* curves[] = {&snap->errorHistory->front(), &snap->errorCurve};
    for (int i = 0; i < 2; ++i) {
        ASSERT_EQ(plot.series[size_t(i)].points.size(), curves[i]->points.size());
        for (const ErrorPoint& p : curves[i]->points) {
            glm::vec2 at = f.at(p.seconds, p.error.relMse);
            ASSERT_TRUE(at.x >= f.axes.x0 - 0.5f && at.x <= f.axes.x1 + 0.5f && at.y >= f.axes.y0 - 0.5f &&
                        at.y <= f.axes.y1 + 0.5f);
            // A later curve may cover an earlier one's marker: check the earlier ones only where uncovered.
            bool covered = false;
            if (i == 0)
                for (const ErrorPoint& q : snap->errorCurve.points)
                    covered = covered || glm::length(f.at(q.seconds, q.error.relMse) - at) < 8.f;
            if (!covered) {
                EXPECT_TRUE(near(img, at, seriesColour(i, true))) << "curve " << i << " point at " << p.seconds << " s";
            }
        }
    }
    // The noise floor: a dotted line across the axes at y = 3e-7.
    const float yFloor = f.at(1.0, 3e-7).y;
    int hits = 0;
    for (float x = f.axes.x0 + 2; x < f.axes.x1 - 2; x += 1.f)
        hits += near(img, {x, yFloor}, Colour(0.85f, 0.45f, 0.45f, 1), 1);
    EXPECT_GT(hits, int(f.axes.width() * 0.2f));
}

TEST(ErrorPlot, FrameCoversEveryPointAndTheFloor) {
    LogLogPlot plot;
    plot.series.push_back({"a", {{0.03, 2e-3}, {0.5, 1e-4}}});
    plot.series.push_back({"b", {{2.0, 5e-5}, {40.0, 3e-6}}});
    plot.floorY = 4e-8;
    PlotFrame f = plotFrame({0, 0, 800, 500}, plot, 1);
    EXPECT_LE(f.xLo, std::log10(0.03));
    EXPECT_GE(f.xHi, std::log10(40.0));
    EXPECT_LE(f.yLo, std::log10(4e-8));
    EXPECT_GE(f.yHi, std::log10(2e-3));
    // Decades: whole numbers, and the mapping is monotone.
    EXPECT_EQ(f.xLo, std::floor(f.xLo));
    EXPECT_LT(f.at(0.03, 1).x, f.at(40.0, 1).x);
    EXPECT_GT(f.at(1, 4e-8).y, f.at(1, 2e-3).y);
}
