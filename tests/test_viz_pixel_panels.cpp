// The per-pixel histogram and the technique breakdown (viz/pixel_histogram_view.h,
// viz/technique_breakdown_view.h) draw the study's own numbers: every
// non-empty stacked segment in its technique's colour where the layout puts
// it, empty bins empty, each heuristic's bar and each unweighted bar with
// its error bar where the data say.
#include <gtest/gtest.h>
#include <cstdlib>
#include "analysis/pixel_study.h"
#include "scenes/scene_library.h"
#include "viz/canvas.h"
#include "viz/gl_resources.h"
#include "viz/headless_context.h"
#include "viz/pixel_histogram_view.h"
#include "viz/technique_breakdown_view.h"

using namespace pl;
using namespace pl::viz;

namespace {

template <class Draw>
Rgba8Image draw(int w, int h, Draw&& f) {
    Framebuffer fb;
    fb.resize(w, h);
    fb.bind();
    Canvas c;
    c.begin(w, h);
    f(c);
    c.end();
    return fb.read();
}

bool is(const Rgba8Image& img, glm::vec2 p, const Colour& c) {
    const uint8_t* px = img.at(int(p.x), int(p.y));
    return std::abs(px[0] - c.x * 255.f) < 3 && std::abs(px[1] - c.y * 255.f) < 3 && std::abs(px[2] - c.z * 255.f) < 3;
}

glm::vec2 centre(const Rect& r) { return {(r.x0 + r.x1) / 2, (r.y0 + r.y1) / 2}; }

PixelStudy study() {
    const Scene scene = scenes::loadScene("cornell-smallvcm", 16, 16);
    PixelStudyRequest q;
    q.settings.seed = 3;
    q.region = {1, 5, 1, 1};
    q.iterations = 32;
    q.compareHeuristics = true;
    return studyPixel(scene, q);
}

}  // namespace

TEST(PixelPanels, HistogramBarsAreWhereTheCountsSay) {
    HeadlessContext gl;
    const PixelStudy p = study();
    const int W = 1000, H = 420;
    const Rect area{0, 0, float(W), float(H)};
    Rgba8Image img = draw(W, H, [&](Canvas& c) { drawPixelHistogram(c, area, p, 1); });
    if (const char* dump = std::getenv("PATHLAB_DUMP_HISTOGRAM")) writePng(dump, img);
    const HistogramLayout l = histogramLayout(area, p, 1);
    const PixelHistogram& h = p.histogram;
    ASSERT_GE(h.techniques.size(), 2u);
    EXPECT_TRUE(h.other) << "more techniques contribute than there are named layers";
    int checked = 0, empty = 0;
    for (int b = 0; b < h.bins; ++b) {
        for (int j = 0; j < h.layers(); ++j) {
            const Rect r = l.bar(h, b, j);
            if (h.counts[size_t(j)][size_t(b)] == 0 || r.height() < 3 || r.width() < 3) continue;
            EXPECT_TRUE(is(img, centre(r), layerColour(j))) << "bin " << b << " layer " << j;
            ++checked;
            // A click on the segment replays the largest contribution of that technique in that bin.
            const HistogramHit hit = histogramHit(l, p, centre(r));
            ASSERT_GE(hit.contribution, 0);
            const Contribution& c = p.samples.contributions[size_t(hit.contribution)].c;
            EXPECT_EQ(h.layerOf(c.st), j);
            EXPECT_EQ(h.binOf(contributionValue(c.weighted)), b);
        }
        if (h.binTotal(b) == 0) {  // nothing drawn in the column (above the grid line's pixel)
            const float x = l.axes.x0 + l.axes.width() * (float(b) + 0.5f) / float(h.bins);
            EXPECT_TRUE(is(img, {x, l.axes.y1 - 3}, Colour(0.10f, 0.10f, 0.11f, 1)) ||
                        is(img, {x, l.axes.y1 - 3}, Colour(0.25f, 0.25f, 0.27f, 1)))
                << "empty bin " << b;
            ++empty;
        }
    }
    EXPECT_GT(checked, 4);
    EXPECT_GT(empty, 0);
    // The listed largest samples are clickable rows, in order.
    ASSERT_EQ(l.sampleRows.size(), p.statistics.largest.size());
    EXPECT_EQ(histogramHit(l, p, centre(l.sampleRows[0])).contribution, p.statistics.largest[0]);
}

TEST(PixelPanels, BreakdownBarsAreWhereTheMeansSay) {
    HeadlessContext gl;
    const PixelStudy p = study();
    const TechniqueBreakdown& b = p.breakdown;
    ASSERT_EQ(b.heuristics.size(), 3u);
    const int W = 1000, H = 480;
    const Rect area{0, 0, float(W), float(H)};
    Rgba8Image img = draw(W, H, [&](Canvas& c) { drawTechniqueBreakdown(c, area, b, 1); });
    if (const char* dump = std::getenv("PATHLAB_DUMP_BREAKDOWN")) writePng(dump, img);
    const BreakdownLayout l = breakdownLayout(area, b, 1);
    int bars = 0, errors = 0;
    for (int r = 0; r < l.rows; ++r) {
        for (int h = 0; h < 3; ++h) {
            const Rect bar = l.weightedBar(b, r, h);
            // Its top is where the mean is on the axis.
            const float want = l.weightedAxes.y1 -
                               l.weightedAxes.height() * float(b.rows[size_t(r)].weighted[size_t(h)] / l.weightedMax);
            EXPECT_NEAR(bar.y0, want, 0.01f);
            if (bar.height() < 3 || bar.width() < 2) continue;
            EXPECT_TRUE(is(img, centre(bar), heuristicColour(b.heuristics[size_t(h)]))) << "row " << r << " h " << h;
            ++bars;
        }
        const Rect u = l.unweightedBar(b, r);
        if (u.height() >= 6 && u.width() >= 6) {
            EXPECT_TRUE(is(img, {u.x0 + 1, (u.y0 + u.y1) / 2 + 1}, unweightedColour())) << "row " << r;
            ++bars;
        }
        const float top = l.errorY(b, r, 1.0), bottom = l.errorY(b, r, -1.0);
        if (bottom - top >= 4) {  // the error bar's vertical stroke at the column's centre
            EXPECT_TRUE(is(img, {l.groupX0(r) + l.groupWidth() / 2, (top + bottom) / 2}, errorBarColour())) << r;
            ++errors;
        }
        EXPECT_EQ(breakdownHit(l, centre(u)), r);
    }
    EXPECT_GT(bars, 6);
    EXPECT_GT(errors, 0);
}
