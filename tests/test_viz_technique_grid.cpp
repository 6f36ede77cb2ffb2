// The (s,t) technique grid drawn headless and read back: an enabled cell's
// thumbnail is the technique image (box-filtered here, tone mapped here with
// the sRGB formula), a disabled cell shows no image, an impossible cell is
// hatched, weight thumbnails use viridis, and a length no enabled technique
// covers is flagged.
#include <gtest/gtest.h>
#include <cmath>
#include <set>
#include "scenes/scene_library.h"
#include "session/render_session.h"
#include "viz/canvas.h"
#include "viz/colormap.h"
#include "viz/headless_context.h"
#include "viz/technique_grid.h"

using namespace pl;
using namespace pl::viz;

namespace {

int srgbByte(float linear) {
    float v = std::clamp(linear, 0.f, 1.f);
    float e = v <= 0.0031308f ? 12.92f * v : 1.055f * std::pow(v, 1.f / 2.4f) - 0.055f;
    return int(std::lround(e * 255.f));
}
int byteOf(float c) { return int(std::lround(c * 255.f)); }

struct Drawn {
    GridLayout layout;
    Rgba8Image shot;
    std::shared_ptr<const SessionSnapshot> snap;
};

// Renders 24x24 pixels, K = 3, with `techniques`, and draws the grid of `kind`
// with 12x12 thumbnails (2x2 blocks); the snapshot's `large` is technique `large`.
// With vertex merging (`algo` ppm, bpm, vcm) the grid has its merge column.
Drawn drawGrid(const std::string& techniques, Film::TechniqueImage kind, Technique large, HeadlessContext&,
               Algorithm algo = Algorithm::BPT) {
    auto scene = std::make_shared<const Scene>(scenes::loadScene("cornell-smallvcm-diffuse", 24, 24));
    RenderSettings s;
    s.maxLength = 3;
    s.techniques = techniques;
    s.algorithm = algo;
    s.mergeRadius = 0.05;
    TechniquePlan plan(*scene, s.maxLength, techniqueMask(s));
    if (usesMerging(algo)) plan.addMergeCells();
    TechniqueImageRequest req;
    req.kind = kind;
    req.factor = 2;
    for (const TechniqueInfo& i : plan.all())
        if (i.possible && i.enabled) req.thumbnails.push_back(i.st);
    for (int k = 2; k <= s.maxLength; ++k)
        if (plan.mergeSlot(k) >= 0) req.thumbnails.push_back(Technique::mergeCell(k));
    req.large = large;
    RenderSession session(2);
    session.requestTechniqueImages(req);  // the request and the target before the scene: from the first iteration on
    session.setTarget(4, 0);
    session.setScene(scene, s);
    EXPECT_TRUE(session.waitUntilIdle(120));
    Drawn d;
    d.snap = session.snapshot();
    TechniqueGrid grid;
    grid.update(d.snap->thumbnails, ToneMap{});
    d.layout = gridLayout(3, 12, 12, kind == Film::TechniqueImage::Weight, 2, usesMerging(algo));
    Framebuffer fb;
    fb.resize(d.layout.width, d.layout.height);
    fb.bind();
    Canvas c;
    c.begin(d.layout.width, d.layout.height);
    grid.draw(c, d.layout, plan, kind, "test", std::nullopt);
    c.end();
    d.shot = fb.read();
    return d;
}

// Each pixel of the 12x12 thumbnail `th` in `shot` is sRGB(mean of a 2x2
// block of `full`); returns how many are lit.
int expectBlockMeans(const Rgba8Image& shot, const Rect& th, const Image& full) {
    int lit = 0;
    for (int y = 0; y < 12; ++y)
        for (int x = 0; x < 12; ++x) {
            Rgb m = (full.at(2 * x, 2 * y) + full.at(2 * x + 1, 2 * y) + full.at(2 * x, 2 * y + 1) +
                     full.at(2 * x + 1, 2 * y + 1)) /
                    4.f;
            const uint8_t* p = shot.at(int(th.x0) + x, int(th.y0) + y);
            EXPECT_NEAR(p[0], srgbByte(m.x), 1) << x << "," << y;
            EXPECT_NEAR(p[1], srgbByte(m.y), 1) << x << "," << y;
            EXPECT_NEAR(p[2], srgbByte(m.z), 1) << x << "," << y;
            lit += p[0] + p[1] + p[2] > 30;
        }
    return lit;
}

std::set<std::array<int, 3>> coloursIn(const Rgba8Image& img, const Rect& r) {
    std::set<std::array<int, 3>> out;
    for (int y = int(r.y0); y < int(r.y1); ++y)
        for (int x = int(r.x0); x < int(r.x1); ++x) {
            const uint8_t* p = img.at(x, y);
            out.insert({p[0], p[1], p[2]});
        }
    return out;
}

class GridTest : public ::testing::Test {
protected:
    static void SetUpTestSuite() { context_ = new HeadlessContext(); }
    static void TearDownTestSuite() {
        delete context_;
        context_ = nullptr;
    }
    static HeadlessContext* context_;
};
HeadlessContext* GridTest::context_ = nullptr;

}  // namespace

TEST_F(GridTest, ThumbnailsAreTheTechniqueImagesDisabledAndImpossibleCellsAreMarked) {
    Drawn d = drawGrid("all,-s1t2", Film::TechniqueImage::Weighted, {2, 1}, *context_);
    ASSERT_TRUE(d.snap->large.has_value());
    const Image& full = d.snap->large->image;  // (2,1) at full resolution, from the film
    // (2,1) is k = 2, s = 2: each thumbnail pixel = sRGB(mean of a 2x2 block).
    Rect th = d.layout.thumbnail(2, 2);
    ASSERT_EQ(int(th.width()), 12);
    const int lit = expectBlockMeans(d.shot, th, full);
    EXPECT_GT(lit, 20);  // light tracing's (2,1) lights the walls: not a black thumbnail

    // (1,2) is switched off: its cell shows the disabled colour (and the word "off"), no image.
    auto disabled = coloursIn(d.shot, d.layout.thumbnail(2, 1));
    std::array<int, 3> off = {byteOf(kDisabledCell.x), byteOf(kDisabledCell.y), byteOf(kDisabledCell.z)};
    EXPECT_TRUE(disabled.count(off));
    // Background and the word "off": anti-aliased text blends the two, so every colour
    // lies between the background and the text's grey (0.55, 0.55, 0.58), no image pixel.
    const std::array<float, 3> ink = {0.55f * 255.f, 0.55f * 255.f, 0.58f * 255.f};
    for (const auto& c : disabled) {
        const float a = (float(c[0]) - float(off[0])) / (ink[0] - float(off[0]));
        EXPECT_GE(a, -0.02f);
        EXPECT_LE(a, 1.02f);
        for (int i = 0; i < 3; ++i)
            EXPECT_NEAR(float(c[size_t(i)]), float(off[size_t(i)]) + a * (ink[size_t(i)] - float(off[size_t(i)])), 2.f)
                << c[0] << "," << c[1] << "," << c[2];
    }
    // ... and its on/off box is empty while an enabled cell's box is ticked (green).
    auto boxColours = [&](int k, int s) { return coloursIn(d.shot, d.layout.checkbox(k, s)); };
    auto hasGreen = [](const std::set<std::array<int, 3>>& cs) {
        for (auto& c : cs)
            if (c[1] > 150 && c[0] < 120 && c[2] < 140) return true;
        return false;
    };
    EXPECT_FALSE(hasGreen(boxColours(2, 1)));
    EXPECT_TRUE(hasGreen(boxColours(2, 2)));

    // (3,0) needs a lens, the camera is a pinhole: hatched in exactly the two hatch greys.
    auto impossible = coloursIn(d.shot, d.layout.thumbnail(2, 3));
    std::set<std::array<int, 3>> hatch = {
        {byteOf(kImpossibleCell.x), byteOf(kImpossibleCell.y), byteOf(kImpossibleCell.z)},
        {byteOf(kImpossibleHatch.x), byteOf(kImpossibleHatch.y), byteOf(kImpossibleHatch.z)}};
    EXPECT_EQ(impossible, hatch);
}

TEST_F(GridTest, WeightThumbnailsUseViridisAndStayInZeroOne) {
    Drawn d = drawGrid("all", Film::TechniqueImage::Weight, {1, 2}, *context_);
    ASSERT_TRUE(d.snap->large.has_value());
    const Image& w = d.snap->large->image;
    Rect th = d.layout.thumbnail(2, 1);  // (1,2)
    const TechniqueSnapshot* t12 = nullptr;
    for (const TechniqueSnapshot& t : d.snap->thumbnails)
        if (t.st == Technique{1, 2}) t12 = &t;
    ASSERT_NE(t12, nullptr);
    for (int y = 0; y < 12; y += 3)
        for (int x = 0; x < 12; x += 3) {
            // The block's weight sum over its sample count: at most the largest
            // per-pixel mean weight of its 2x2 pixels.
            float m = t12->image.at(x, y).x;
            float largest = std::max(std::max(w.at(2 * x, 2 * y).x, w.at(2 * x + 1, 2 * y).x),
                                     std::max(w.at(2 * x, 2 * y + 1).x, w.at(2 * x + 1, 2 * y + 1).x));
            ASSERT_GE(m, 0.f);
            ASSERT_LE(m, largest + 1e-5f);
            ASSERT_LE(m, 1.f + 1e-5f);
            Rgb c = viridis(m);
            const uint8_t* p = d.shot.at(int(th.x0) + x, int(th.y0) + y);
            EXPECT_NEAR(p[0], byteOf(c.x), 1);
            EXPECT_NEAR(p[1], byteOf(c.y), 1);
            EXPECT_NEAR(p[2], byteOf(c.z), 1);
        }
    EXPECT_GT(d.layout.legend.width(), 0.f);  // the 0..1 legend is part of the weight grid
}

TEST_F(GridTest, UncoveredLengthIsWarned) {
    Drawn d = drawGrid("all,-k2", Film::TechniqueImage::Weighted, {1, 2}, *context_);
    Scene scene = scenes::loadScene("cornell-smallvcm-diffuse", 8, 8);
    RenderSettings s;
    s.maxLength = 3;
    s.techniques = "all,-k2";
    TechniquePlan plan(scene, 3, techniqueMask(s));
    EXPECT_NE(uncoveredWarning(plan).find("k = 2"), std::string::npos);
    EXPECT_EQ(uncoveredWarning(TechniquePlan(scene, 3, TechniqueMask::all(3))), "");
    // Red text in the warning line and on the row header k=2, not on k=1.
    auto redIn = [&](const Rect& r) {
        int n = 0;
        for (const auto& c : coloursIn(d.shot, r)) n += c[0] > 200 && c[1] < 150 && c[2] < 140;
        return n;
    };
    EXPECT_GT(redIn(d.layout.warning), 0);
    EXPECT_GT(redIn(d.layout.rowHeader(2)), 0);
    EXPECT_EQ(redIn(d.layout.rowHeader(1)), 0);
}

// VCM: the merge column's k = 2 cell shows the merging cell's image (2x2
// block means, sRGB), the same as the film's full-resolution merge image.
TEST_F(GridTest, MergeColumnShowsTheMergingCellsImage) {
    Drawn d = drawGrid("all", Film::TechniqueImage::Weighted, Technique::mergeCell(2), *context_, Algorithm::VCM);
    ASSERT_TRUE(d.snap->large.has_value());
    ASSERT_EQ(d.snap->large->st, Technique::mergeCell(2));
    const Image& full = d.snap->large->image;
    Rect th = d.layout.thumbnail(2, d.layout.mergeIndex());
    ASSERT_EQ(int(th.width()), 12);
    const int lit = expectBlockMeans(d.shot, th, full);
    EXPECT_GT(lit, 10);  // merges light the box's walls at k = 2
    GridHit h = gridHit(d.layout, {th.x0 + 2, th.y0 + 2});
    EXPECT_EQ(h.kind, GridHit::Cell);
    EXPECT_TRUE(h.merge);
    EXPECT_EQ(h.k, 2);
    // The (s,t) grid without merging has no merge column: narrower.
    EXPECT_LT(gridLayout(3, 12, 12, false).width, d.layout.width);
}

TEST(GridLayoutTest, HitsFindCellsBoxesAndHeaders) {
    GridLayout l = gridLayout(4, 20, 16, false);
    Rect c = l.cell(3, 2), b = l.checkbox(3, 2);
    GridHit h = gridHit(l, {c.x0 + 3, c.y0 + 3});
    EXPECT_EQ(h.kind, GridHit::Cell);
    EXPECT_EQ(h.s, 2);
    EXPECT_EQ(h.t, 2);
    EXPECT_EQ(h.k, 3);
    EXPECT_EQ(gridHit(l, {(b.x0 + b.x1) / 2, (b.y0 + b.y1) / 2}).kind, GridHit::Checkbox);
    EXPECT_EQ(gridHit(l, {10, (l.rowHeader(4).y0 + l.rowHeader(4).y1) / 2}).k, 4);
    Rect ch = l.columnHeader(5);
    GridHit col = gridHit(l, {(ch.x0 + ch.x1) / 2, (ch.y0 + ch.y1) / 2});
    EXPECT_EQ(col.kind, GridHit::Column);
    EXPECT_EQ(col.s, 5);
    Rect empty = l.cell(1, 4);  // k = 1 has only s = 0..2
    EXPECT_EQ(gridHit(l, {empty.x0 + 3, empty.y0 + 3}).kind, GridHit::None);
}

// A header click: off when any possible technique of the row is on, else on
// (a row with its (0,3) off switches off, not back on).
TEST(TechniqueGrid, HeaderToggleSwitchesOffWhenAnyIsOn) {
    const Scene scene = scenes::loadScene("cornell-smallvcm-diffuse", 8, 8);
    const int K = 3;
    const std::vector<Technique> row2{{0, 3}, {1, 2}, {2, 1}, {3, 0}};
    TechniqueMask mask = TechniqueMask::parse("all,-s0t3", K);
    TechniquePlan plan(scene, K, mask);
    TechniqueMask off = headerToggle(mask, plan, row2);
    for (const Technique& t : row2) EXPECT_FALSE(off.enabled(t.s, t.t)) << t.s << "," << t.t;
    EXPECT_TRUE(off.enabled(1, 1));  // other rows untouched
    EXPECT_NE(headerToggleText(mask, plan, row2).find("click switches them off"), std::string::npos);
    TechniqueMask on = headerToggle(off, plan, row2);
    for (const Technique& t : row2) EXPECT_TRUE(on.enabled(t.s, t.t)) << t.s << "," << t.t;
    EXPECT_NE(headerToggleText(off, plan, row2).find("0 of"), std::string::npos);
}

// A merging cell's box: a hit on it is a Checkbox of the merge, and a row
// header with its merging cell switches the merges of that length too (mN).
TEST(TechniqueGrid, MergeCellHasAnOnOffBox) {
    const Scene scene = scenes::loadScene("cornell-smallvcm-diffuse", 8, 8);
    const int K = 3;
    GridLayout l = gridLayout(K, 20, 16, false, 2, true);
    Rect b = l.checkbox(3, l.mergeIndex()), c = l.cell(3, l.mergeIndex());
    GridHit box = gridHit(l, {(b.x0 + b.x1) / 2, (b.y0 + b.y1) / 2});
    EXPECT_EQ(box.kind, GridHit::Checkbox);
    EXPECT_TRUE(box.merge);
    EXPECT_EQ(box.k, 3);
    EXPECT_EQ(gridHit(l, {c.x0 + 3, c.y0 + 3}).kind, GridHit::Cell);
    TechniqueMask mask = TechniqueMask::parse("all,-m3", K);
    TechniquePlan plan(scene, K, mask);
    plan.addMergeCells();
    EXPECT_FALSE(plan.mergeEnabled(3));
    EXPECT_EQ(plan.mergeSlot(3), -1);
    EXPECT_GE(plan.mergeSlot(2), 0);
    const std::vector<Technique> row3{{0, 4}, {1, 3}, {2, 2}, {3, 1}, {4, 0}, Technique::mergeCell(3)};
    TechniqueMask off = headerToggle(mask, plan, row3);
    EXPECT_FALSE(off.mergeEnabled(3));
    EXPECT_FALSE(off.enabled(1, 3));
    TechniqueMask on = headerToggle(off, plan, row3);
    EXPECT_TRUE(on.mergeEnabled(3));
    EXPECT_TRUE(on.enabled(1, 3));
    EXPECT_TRUE(on.mergeEnabled(2));
}
