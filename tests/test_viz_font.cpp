// The TrueType text of viz/ (font.h, Canvas::text): anti-aliased (edge
// pixels take grey levels between the background and the ink, which
// stb_easy_font's rectangles never did), its glyph height follows the scale,
// advance widths scale exactly linearly, and a missing font is one clear error.
#include <gtest/gtest.h>
#include <cstdlib>
#include <set>
#include "viz/canvas.h"
#include "viz/font.h"
#include "viz/headless_context.h"

using namespace pl::viz;

namespace {

// "Hamburgefonstiv" in white on black at `scale`, read back.
Rgba8Image drawText(float scale, int width, int height) {
    Framebuffer fb;
    fb.resize(width, height);
    fb.bind();
    glClearColor(0, 0, 0, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    Canvas c;
    c.begin(width, height);
    c.text(4, 4, "Hamburgefonstiv", scale, Colour(1.f));
    c.end();
    return fb.read();
}

// Rows with any ink: the glyphs' drawn height.
int inkRows(const Rgba8Image& img) {
    int first = -1, last = -1;
    for (int y = 0; y < img.height; ++y)
        for (int x = 0; x < img.width; ++x)
            if (img.at(x, y)[0] > 40) {
                if (first < 0) first = y;
                last = y;
            }
    return first < 0 ? 0 : last - first + 1;
}

}  // namespace

TEST(Font, FoundAndLinearAdvances) {
    const Font& f = Font::standard();
    EXPECT_FALSE(f.path().empty());
    // Advances are font units times pixelHeight / unitsPerEm-ish: exactly proportional.
    const std::string s = "k = 2: (s,t) = (1,2)";
    EXPECT_NEAR(f.width(s, 36.f), 3.f * f.width(s, 12.f), 1e-3f);
    EXPECT_GT(f.width("WWW", 12.f), f.width("iii", 12.f));
}

TEST(Font, TextIsAntiAliasedWithGreyLevels) {
    HeadlessContext ctx;
    const Rgba8Image img = drawText(2.f, 320, 48);
    std::set<int> levels;
    int ink = 0, partial = 0;
    for (int y = 0; y < img.height; ++y)
        for (int x = 0; x < img.width; ++x) {
            const int v = img.at(x, y)[0];
            levels.insert(v);
            ink += v > 0;
            partial += v > 16 && v < 240;
        }
    EXPECT_GT(ink, 200);
    // Rectangle glyphs would give 2 levels (0 and 255); coverage gives many, on a good share of the ink.
    EXPECT_GT(levels.size(), 20u);
    EXPECT_GT(partial, ink / 5);
}

TEST(Font, GlyphHeightScales) {
    HeadlessContext ctx;
    const int h1 = inkRows(drawText(1.f, 400, 100)), h3 = inkRows(drawText(3.f, 400, 100));
    ASSERT_GT(h1, 6);
    // Glyph outlines scale linearly; pixel rounding moves each end by at most a pixel.
    EXPECT_NEAR(double(h3), 3.0 * h1, 3.0 + 0.05 * 3.0 * h1);
    EXPECT_NEAR(Canvas::textHeight(2.5f), 2.5f * Canvas::kPixelsPerScale, 1e-6f);
}

TEST(Font, MissingFontIsOneClearError) {
    setenv("PATHLAB_FONT", "/nonexistent/Font.ttf", 1);
    try {
        (void)findFontFile();
        ADD_FAILURE() << "no error";
    } catch (const std::runtime_error& e) {
        EXPECT_NE(std::string(e.what()).find("PATHLAB_FONT=/nonexistent/Font.ttf: no such font file"),
                  std::string::npos)
            << e.what();
    }
    unsetenv("PATHLAB_FONT");
    EXPECT_THROW(Font("/nonexistent/Font.ttf"), std::runtime_error);
}
