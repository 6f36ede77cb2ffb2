#include "canvas.h"
#include <cmath>

namespace pl::viz {

namespace {
const char* kVertex = R"(#version 330 core
layout(location = 0) in vec2 aPos;
layout(location = 1) in vec2 aUv;
layout(location = 2) in vec4 aColour;
uniform vec2 uSize;
uniform vec2 uOrigin;
out vec2 vUv;
out vec4 vColour;
void main() {
    vUv = aUv;
    vColour = aColour;
    vec2 p = aPos - uOrigin;
    gl_Position = vec4(p.x / uSize.x * 2.0 - 1.0, 1.0 - p.y / uSize.y * 2.0, 0.0, 1.0);
}
)";
const char* kFragment = R"(#version 330 core
in vec2 vUv;
in vec4 vColour;
uniform sampler2D uTexture;
out vec4 fragColour;
void main() { fragColour = vColour * texture(uTexture, vUv); }
)";
}  // namespace

Canvas::Canvas() : shader_(std::make_unique<ShaderProgram>(kVertex, kFragment)) {
    glGenVertexArrays(1, &vao_);
    glGenBuffers(1, &vbo_);
    glBindVertexArray(vao_);
    glBindBuffer(GL_ARRAY_BUFFER, vbo_);
    glEnableVertexAttribArray(0);
    glVertexAttribPointer(0, 2, GL_FLOAT, GL_FALSE, sizeof(Vertex), reinterpret_cast<void*>(offsetof(Vertex, p)));
    glEnableVertexAttribArray(1);
    glVertexAttribPointer(1, 2, GL_FLOAT, GL_FALSE, sizeof(Vertex), reinterpret_cast<void*>(offsetof(Vertex, uv)));
    glEnableVertexAttribArray(2);
    glVertexAttribPointer(2, 4, GL_FLOAT, GL_FALSE, sizeof(Vertex), reinterpret_cast<void*>(offsetof(Vertex, c)));
    glBindVertexArray(0);
    const uint8_t white[4] = {255, 255, 255, 255};
    glGenTextures(1, &white_);
    glBindTexture(GL_TEXTURE_2D, white_);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, 1, 1, 0, GL_RGBA, GL_UNSIGNED_BYTE, white);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
}

Canvas::~Canvas() {
    glDeleteBuffers(1, &vbo_);
    glDeleteVertexArrays(1, &vao_);
    glDeleteTextures(1, &white_);
}

void Canvas::begin(int width, int height, glm::vec2 origin) {
    width_ = width;
    height_ = height;
    origin_ = origin;
    vertices_.clear();
    commands_.clear();
    clips_.clear();
}

void Canvas::push(const Vertex& v, GLuint tex) {
    const bool clipped = !clips_.empty();
    const Rect clip = clipped ? clips_.back() : Rect{};
    if (commands_.empty() || commands_.back().texture != tex || commands_.back().clipped != clipped ||
        (clipped && (commands_.back().clip.x0 != clip.x0 || commands_.back().clip.y0 != clip.y0 ||
                     commands_.back().clip.x1 != clip.x1 || commands_.back().clip.y1 != clip.y1)))
        commands_.push_back({tex, clip, clipped, vertices_.size(), 0});
    vertices_.push_back(v);
    ++commands_.back().count;
}

void Canvas::quad(glm::vec2 a, glm::vec2 b, glm::vec2 c, glm::vec2 d, const Colour& col, GLuint tex, glm::vec2 ua,
                  glm::vec2 ub, glm::vec2 uc, glm::vec2 ud) {
    GLuint t = tex ? tex : white_;
    push({a, ua, col}, t);
    push({b, ub, col}, t);
    push({c, uc, col}, t);
    push({a, ua, col}, t);
    push({c, uc, col}, t);
    push({d, ud, col}, t);
}

void Canvas::rect(const Rect& r, const Colour& c) { quad({r.x0, r.y0}, {r.x1, r.y0}, {r.x1, r.y1}, {r.x0, r.y1}, c); }

void Canvas::rectOutline(const Rect& r, float t, const Colour& c) {
    rect({r.x0, r.y0, r.x1, r.y0 + t}, c);
    rect({r.x0, r.y1 - t, r.x1, r.y1}, c);
    rect({r.x0, r.y0 + t, r.x0 + t, r.y1 - t}, c);
    rect({r.x1 - t, r.y0 + t, r.x1, r.y1 - t}, c);
}

void Canvas::line(glm::vec2 a, glm::vec2 b, float width, const Colour& c) {
    glm::vec2 d = b - a;
    float len = glm::length(d);
    if (!(len > 1e-6f)) return;
    glm::vec2 n = glm::vec2(-d.y, d.x) / len * (width * 0.5f);
    quad(a - n, b - n, b + n, a + n, c);
}

void Canvas::dashedLine(glm::vec2 a, glm::vec2 b, float width, float dash, float gap, const Colour& c) {
    glm::vec2 d = b - a;
    float len = glm::length(d);
    if (!(len > 1e-6f)) return;
    glm::vec2 u = d / len;
    for (float s = 0.f; s < len; s += dash + gap) line(a + u * s, a + u * std::min(s + dash, len), width, c);
}

void Canvas::triangle(glm::vec2 a, glm::vec2 b, glm::vec2 c, const Colour& col) {
    push({a, {0, 0}, col}, white_);
    push({b, {0, 0}, col}, white_);
    push({c, {0, 0}, col}, white_);
}

void Canvas::disc(glm::vec2 centre, float radius, const Colour& c) {
    const int n = 24;
    for (int i = 0; i < n; ++i) {
        float a0 = 2.f * 3.14159265f * i / n, a1 = 2.f * 3.14159265f * (i + 1) / n;
        triangle(centre, centre + radius * glm::vec2(std::cos(a0), std::sin(a0)),
                 centre + radius * glm::vec2(std::cos(a1), std::sin(a1)), c);
    }
}

void Canvas::ring(glm::vec2 centre, float radius, float width, const Colour& c) {
    const int n = 32;
    for (int i = 0; i < n; ++i) {
        float a0 = 2.f * 3.14159265f * i / n, a1 = 2.f * 3.14159265f * (i + 1) / n;
        glm::vec2 d0(std::cos(a0), std::sin(a0)), d1(std::cos(a1), std::sin(a1));
        quad(centre + d0 * (radius - width * 0.5f), centre + d1 * (radius - width * 0.5f),
             centre + d1 * (radius + width * 0.5f), centre + d0 * (radius + width * 0.5f), c);
    }
}

float Canvas::textWidth(const std::string& s, float scale) { return Font::standard().width(s, textHeight(scale)); }

float Canvas::textHeight(float scale) { return kPixelsPerScale * scale; }

const Canvas::Atlas& Canvas::atlas(float pixelHeight) {
    const int key = std::max(1, int(std::lround(pixelHeight * 4.f)));
    auto& slot = atlases_[key];
    if (!slot) {
        slot = std::make_unique<Atlas>();
        slot->glyphs = Font::standard().rasterise(float(key) * 0.25f);
        // White, with the glyph coverage as alpha (the shader multiplies by the colour).
        Rgba8Image img(slot->glyphs.width, slot->glyphs.height);
        for (size_t i = 0; i < slot->glyphs.coverage.size(); ++i) {
            uint8_t* p = &img.pixels[i * 4];
            p[0] = p[1] = p[2] = 255;
            p[3] = slot->glyphs.coverage[i];
        }
        slot->texture.upload(img, true);
    }
    return *slot;
}

float Canvas::text(float x, float y, const std::string& s, float scale, const Colour& c) {
    if (s.empty() || !(scale > 0.f)) return 0.f;
    const Atlas& a = atlas(textHeight(scale));
    // Pen on whole pixels: the glyphs' coverage lands on the pixel grid as rasterised.
    float penX = std::round(x);
    const float baseline = std::round(y + a.glyphs.ascent);
    for (uint32_t cp : decodeUtf8(s)) {
        const Glyph& g = a.glyphs.glyph(cp);
        if (g.x1 > g.x0) {
            const float gx = std::round(penX);
            quad({gx + g.x0, baseline + g.y0}, {gx + g.x1, baseline + g.y0}, {gx + g.x1, baseline + g.y1},
                 {gx + g.x0, baseline + g.y1}, c, a.texture.id(), {g.u0, g.v0}, {g.u1, g.v0}, {g.u1, g.v1},
                 {g.u0, g.v1});
        }
        penX += g.advance;
    }
    return penX - std::round(x);
}

float Canvas::label(float x, float y, const std::string& s, float scale, const Colour& c, const Colour& box) {
    float w = textWidth(s, scale);
    rect({x - 2.f * scale, y - 1.f * scale, x + w + 2.f * scale, y + textHeight(scale) + 1.f * scale}, box);
    return text(x, y, s, scale, c);
}

void Canvas::image(GLuint texture, const Rect& r, glm::vec2 uv0, glm::vec2 uv1, const Colour& tint) {
    quad({r.x0, r.y0}, {r.x1, r.y0}, {r.x1, r.y1}, {r.x0, r.y1}, tint, texture, uv0, {uv1.x, uv0.y}, uv1,
         {uv0.x, uv1.y});
}

void Canvas::pushClip(const Rect& r) { clips_.push_back(r); }
void Canvas::popClip() {
    if (!clips_.empty()) clips_.pop_back();
}

void Canvas::end() {
    if (vertices_.empty()) return;
    glDisable(GL_DEPTH_TEST);
    glDisable(GL_CULL_FACE);
    glEnable(GL_BLEND);
    glBlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
    shader_->use();
    glUniform2f(shader_->uniform("uSize"), float(width_), float(height_));
    glUniform2f(shader_->uniform("uOrigin"), origin_.x, origin_.y);
    glUniform1i(shader_->uniform("uTexture"), 0);
    glActiveTexture(GL_TEXTURE0);
    glBindVertexArray(vao_);
    glBindBuffer(GL_ARRAY_BUFFER, vbo_);
    glBufferData(GL_ARRAY_BUFFER, GLsizeiptr(vertices_.size() * sizeof(Vertex)), vertices_.data(), GL_STREAM_DRAW);
    for (const Command& c : commands_) {
        if (c.clipped) {
            glEnable(GL_SCISSOR_TEST);
            // GL scissor counts rows from the bottom.
            glScissor(int(std::floor(c.clip.x0 - origin_.x)), int(std::floor(float(height_) - (c.clip.y1 - origin_.y))),
                      int(c.clip.width()), int(c.clip.height()));
        } else {
            glDisable(GL_SCISSOR_TEST);
        }
        glBindTexture(GL_TEXTURE_2D, c.texture);
        glDrawArrays(GL_TRIANGLES, GLint(c.first), GLsizei(c.count));
    }
    glDisable(GL_SCISSOR_TEST);
    glBindVertexArray(0);
    glDisable(GL_BLEND);
    vertices_.clear();
    commands_.clear();
}

}  // namespace pl::viz
