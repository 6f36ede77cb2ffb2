// 2D drawing in pixel coordinates (origin top-left, y down) into the bound
// framebuffer: rectangles, lines (solid and dashed), discs, textured quads
// and anti-aliased text in the TrueType font of font.h at any scale (one
// glyph atlas per text size, rasterised on first use). Everything is batched
// and drawn in order by end().
#pragma once
#include <glm/glm.hpp>
#include <map>
#include <memory>
#include <string>
#include <vector>
#include "font.h"
#include "gl_resources.h"

namespace pl::viz {

using Colour = glm::vec4;  // display-encoded RGBA in [0,1]

struct Rect {
    float x0 = 0, y0 = 0, x1 = 0, y1 = 0;
    float width() const { return x1 - x0; }
    float height() const { return y1 - y0; }
    bool contains(float x, float y) const { return x >= x0 && x < x1 && y >= y0 && y < y1; }
};

class Canvas {
public:
    Canvas();
    ~Canvas();
    Canvas(const Canvas&) = delete;
    Canvas& operator=(const Canvas&) = delete;

    // `origin`: the drawing coordinates that land at the framebuffer's top-left
    // corner (to draw only the visible part of a large panel).
    void begin(int width, int height, glm::vec2 origin = {0.f, 0.f});
    void end();  // draws into the bound framebuffer (viewport = width x height)

    void rect(const Rect& r, const Colour& c);
    void rectOutline(const Rect& r, float thickness, const Colour& c);
    void line(glm::vec2 a, glm::vec2 b, float width, const Colour& c);
    void dashedLine(glm::vec2 a, glm::vec2 b, float width, float dash, float gap, const Colour& c);
    void disc(glm::vec2 centre, float radius, const Colour& c);
    void ring(glm::vec2 centre, float radius, float width, const Colour& c);
    void triangle(glm::vec2 a, glm::vec2 b, glm::vec2 c, const Colour& col);
    // Text with its top-left corner at (x, y), textHeight(scale) pixels high
    // (any scale > 0, not only whole ones); returns the advance width.
    float text(float x, float y, const std::string& s, float scale, const Colour& c);
    // Text on a dark box, for labels over images.
    float label(float x, float y, const std::string& s, float scale, const Colour& c, const Colour& box);
    void image(GLuint texture, const Rect& r, glm::vec2 uv0 = {0, 0}, glm::vec2 uv1 = {1, 1},
               const Colour& tint = Colour(1.f));
    void pushClip(const Rect& r);
    void popClip();

    // In Font::standard(); the text height in pixels is kPixelsPerScale * scale.
    static constexpr float kPixelsPerScale = 12.f;
    static float textWidth(const std::string& s, float scale);
    static float textHeight(float scale);  // one line, ascender to descender

private:
    struct Vertex {
        glm::vec2 p, uv;
        Colour c;
    };
    struct Command {
        GLuint texture;
        Rect clip;
        bool clipped;
        size_t first, count;
    };
    void quad(glm::vec2 a, glm::vec2 b, glm::vec2 c, glm::vec2 d, const Colour& col, GLuint tex = 0,
              glm::vec2 ua = {0, 0}, glm::vec2 ub = {0, 0}, glm::vec2 uc = {0, 0}, glm::vec2 ud = {0, 0});
    void push(const Vertex& v, GLuint tex);

    struct Atlas {
        GlyphAtlas glyphs;
        Texture texture;
    };
    const Atlas& atlas(float pixelHeight);

    std::unique_ptr<ShaderProgram> shader_;
    std::map<int, std::unique_ptr<Atlas>> atlases_;  // by pixel height in quarter pixels
    GLuint vao_ = 0, vbo_ = 0, white_ = 0;
    int width_ = 0, height_ = 0;
    glm::vec2 origin_{0.f};
    std::vector<Vertex> vertices_;
    std::vector<Command> commands_;
    std::vector<Rect> clips_;
};

}  // namespace pl::viz
