// The render view and the colour maps, drawn headless (EGL surfaceless) and
// read back from the framebuffer: the pixels shown are the film's mean after
// exposure and the sRGB curve (computed here from the standard's formula),
// false colour and the legend follow viridis' published values, and the
// screen <-> pixel mapping of zoom/pan is exact.
#include <gtest/gtest.h>
#include <cmath>
#include "renderer/progressive_renderer.h"
#include "scenes/scene_library.h"
#include "viz/canvas.h"
#include "viz/colormap.h"
#include "viz/headless_context.h"
#include "viz/legend.h"
#include "viz/render_view.h"

using namespace pl;
using namespace pl::viz;

namespace {

// IEC 61966-2-1 sRGB transfer, written out here independently of the code under test.
int srgbByte(float linear) {
    float v = std::clamp(linear, 0.f, 1.f);
    float e = v <= 0.0031308f ? 12.92f * v : 1.055f * std::pow(v, 1.f / 2.4f) - 0.055f;
    return int(std::lround(e * 255.f));
}

// matplotlib's viridis at t = 0, 0.5, 1 (8-bit).
constexpr int kViridis0[3] = {68, 1, 84}, kViridisHalf[3] = {33, 144, 141}, kViridis1[3] = {253, 231, 37};

class VizTest : public ::testing::Test {
protected:
    static void SetUpTestSuite() { context_ = new HeadlessContext(); }
    static void TearDownTestSuite() {
        delete context_;
        context_ = nullptr;
    }
    static HeadlessContext* context_;
};
HeadlessContext* VizTest::context_ = nullptr;

Image filmImage(int spp) {
    Scene scene = scenes::loadScene("cornell-smallvcm-diffuse", 20, 16);
    RenderSettings s;
    s.maxLength = 3;
    ProgressiveRenderer r(scene, s, false, 1);
    for (int i = 0; i < spp; ++i) r.renderIteration();
    return r.film().image();
}

}  // namespace

TEST_F(VizTest, ContextIsOpenGL33Core) {
    GLint major = 0, minor = 0, mask = 0;
    glGetIntegerv(GL_MAJOR_VERSION, &major);
    glGetIntegerv(GL_MINOR_VERSION, &minor);
    glGetIntegerv(GL_CONTEXT_PROFILE_MASK, &mask);
    EXPECT_GE(major * 10 + minor, 33);
    EXPECT_TRUE(mask & GL_CONTEXT_CORE_PROFILE_BIT);
    EXPECT_FALSE(context_->description().empty());
}

TEST_F(VizTest, RenderPanelShowsTheFilmAfterExposureAndSrgb) {
    Image img = filmImage(2);
    for (float exposure : {0.f, 1.5f, -2.f}) {
        ToneMap tm;
        tm.exposure = exposure;
        RenderView view;
        view.update(img, tm);
        std::vector<std::string> info = {"line one", "line two"};
        RenderPanelLayout l = renderPanelLayout(img.width, img.height, info, tm);
        Framebuffer fb;
        fb.resize(l.width, l.height);
        fb.bind();
        Canvas c;
        c.begin(l.width, l.height);
        ImageViewport vp;
        vp.zoom = 1.f;
        drawRenderPanel(c, l, view, vp, tm, info, std::nullopt);
        c.end();
        Rgba8Image shot = fb.read();
        Rect r = view.imageRect(l.image, vp);
        ASSERT_EQ(int(r.width()), img.width);
        int nonzero = 0;
        for (int y = 0; y < img.height; ++y)
            for (int x = 0; x < img.width; ++x) {
                const uint8_t* p = shot.at(int(r.x0) + x, int(r.y0) + y);
                Rgb v = img.at(x, y) * std::exp2(exposure);
                EXPECT_NEAR(p[0], srgbByte(v.x), 1) << x << "," << y;
                EXPECT_NEAR(p[1], srgbByte(v.y), 1) << x << "," << y;
                EXPECT_NEAR(p[2], srgbByte(v.z), 1) << x << "," << y;
                nonzero += p[0] + p[1] + p[2] > 0;
            }
        EXPECT_GT(nonzero, img.width * img.height / 2);
        // The information lines are drawn as text under the image.
        int text = 0;
        for (int y = int(l.info.y0); y < int(l.info.y1); ++y)
            for (int x = 0; x < l.width; ++x) text += shot.at(x, y)[0] > 200;
        EXPECT_GT(text, 50);
    }
}

TEST_F(VizTest, FalseColourFollowsViridisOfLog10Luminance) {
    // Pixels with luminance exactly 10^-3, 10^-1 and 10^1 (grey: L = value).
    Image img(3, 1);
    img.set(0, 0, Rgb(1e-3f));
    img.set(1, 0, Rgb(1e-1f));
    img.set(2, 0, Rgb(10.f));
    ToneMap tm;
    tm.mode = DisplayMode::FalseColour;
    tm.falseMin = -3.f;
    tm.falseMax = 1.f;
    RenderView view;
    view.update(img, tm);
    Framebuffer fb;
    fb.resize(3, 1);
    fb.bind();
    Canvas c;
    c.begin(3, 1);
    ImageViewport vp;
    vp.zoom = 1.f;
    view.draw(c, {0, 0, 3, 1}, vp, std::nullopt);
    c.end();
    Rgba8Image shot = fb.read();
    const int* want[3] = {kViridis0, kViridisHalf, kViridis1};
    for (int x = 0; x < 3; ++x)
        for (int ch = 0; ch < 3; ++ch) EXPECT_NEAR(shot.at(x, 0)[ch], want[x][ch], 2) << x << " " << ch;
}

TEST_F(VizTest, WeightLegendIsViridisFromZeroToOneWithLabels) {
    const int W = 400, H = 80;
    Framebuffer fb;
    fb.resize(W, H);
    fb.bind();
    glClearColor(0, 0, 0, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    Canvas c;
    c.begin(W, H);
    Rect bar{120, 10, 376, 30};  // 256 columns
    drawLegend(c, bar, "MIS weight", weightTicks(), 2);
    c.end();
    Rgba8Image shot = fb.read();
    const int y = 20;
    for (int ch = 0; ch < 3; ++ch) {
        EXPECT_NEAR(shot.at(120, y)[ch], kViridis0[ch], 3);
        EXPECT_NEAR(shot.at(248, y)[ch], kViridisHalf[ch], 3);
        EXPECT_NEAR(shot.at(375, y)[ch], kViridis1[ch], 3);
    }
    // Perceptual: the lightness rises monotonically from 0 to 1.
    float last = -1.f;
    for (int x = 120; x < 376; x += 8) {
        const uint8_t* p = shot.at(x, y);
        float l = 0.2126f * p[0] + 0.7152f * p[1] + 0.0722f * p[2];
        EXPECT_GT(l, last) << x;
        last = l;
    }
    // Tick labels: text below the bar at t = 0, 0.5 and 1, the title to its left.
    auto inkIn = [&](int x0, int y0, int x1, int y1) {
        int n = 0;
        for (int yy = y0; yy < y1; ++yy)
            for (int xx = std::max(0, x0); xx < std::min(W, x1); ++xx) n += shot.at(xx, yy)[0] > 150;
        return n;
    };
    EXPECT_GT(inkIn(112, 38, 128, 60), 5);  // "0"
    EXPECT_GT(inkIn(236, 38, 260, 60), 5);  // "0.5"
    EXPECT_GT(inkIn(368, 38, 384, 60), 5);  // "1"
    EXPECT_EQ(inkIn(212, 38, 228, 60), 0);  // between the "0.25" and "0.5" labels
    EXPECT_GT(inkIn(0, 10, 118, 30), 30);   // "MIS weight"
}

TEST_F(VizTest, ScreenToPixelInvertsZoomAndPan) {
    Image img(40, 30);
    RenderView view;
    view.update(img, ToneMap{});
    Rect area{10, 20, 310, 220};
    ImageViewport vp;
    vp.zoom = 3.f;
    vp.centre = {10.f, 12.f};
    Rect r = view.imageRect(area, vp);
    // The area centre shows image point (10, 12).
    EXPECT_NEAR(r.x0 + 10.f * 3.f, 160.f, 1.f);
    EXPECT_NEAR(r.y0 + 12.f * 3.f, 120.f, 1.f);
    for (glm::ivec2 p : {glm::ivec2(12, 7), glm::ivec2(0, 0), glm::ivec2(39, 29), glm::ivec2(5, 20)}) {
        glm::vec2 screen(r.x0 + (p.x + 0.5f) * 3.f, r.y0 + (p.y + 0.5f) * 3.f);
        int x = -1, y = -1;
        if (area.contains(screen.x, screen.y)) {
            ASSERT_TRUE(view.toPixel(area, vp, screen, x, y));
            EXPECT_EQ(x, p.x);
            EXPECT_EQ(y, p.y);
        }
    }
    int x, y;
    EXPECT_FALSE(view.toPixel(area, vp, {r.x0 - 2.f, r.y0 + 5.f}, x, y));  // left of the image
    EXPECT_FALSE(view.toPixel(area, vp, {5.f, 5.f}, x, y));                // outside the panel
    ImageViewport fit;  // zoom 0 = fit: 300x200 area, 40x30 image -> zoom 20/3
    EXPECT_NEAR(view.effectiveZoom(area, fit), 200.f / 30.f, 1e-5f);
}
