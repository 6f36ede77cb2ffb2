#include "merge_overlay.h"
#include <algorithm>
#include <cmath>
#include <cstdio>
#include "renderer/srgb.h"
#include "scene_view.h"

namespace pl::viz {

namespace {
const char* kVertex = R"(#version 330 core
layout(location = 0) in vec3 aPos;
layout(location = 1) in vec3 aNormal;
layout(location = 2) in vec4 aColour;
uniform mat4 uViewProj;
uniform vec3 uEye;
uniform float uLift;
uniform float uSize;
out vec4 vColour;
void main() {
    vColour = aColour;
    vec3 toEye = normalize(uEye - aPos);
    vec3 p = aPos + uLift * toEye;
    gl_Position = uViewProj * vec4(p, 1.0);
    // The lit side turned away: behind its own surface (or on a cut-away face).
    if (dot(aNormal, toEye) < 0.0) gl_Position = vec4(2.0, 2.0, 2.0, 1.0);
    gl_PointSize = uSize;
}
)";
const char* kFragment = R"(#version 330 core
in vec4 vColour;
out vec4 fragColour;
void main() { fragColour = vec4(vColour.rgb, 1.0); }
)";

struct PointVertex {
    Vec3 p, n;
    glm::vec4 c;
};

const Colour kLegendBox{0.f, 0.f, 0.f, 0.6f};
const Colour kText{0.92f, 0.92f, 0.92f, 1.f};
const Colour kOutline{0.f, 0.f, 0.f, 0.85f};

std::string fmt(const char* f, double v) {
    char b[64];
    std::snprintf(b, sizeof b, f, v);
    return b;
}
}  // namespace

const char* lightVertexColouringName(LightVertexColouring c) {
    return c == LightVertexColouring::Depth ? "depth" : "throughput";
}

bool parseLightVertexColouring(const std::string& s, LightVertexColouring& out) {
    if (s == "depth")
        out = LightVertexColouring::Depth;
    else if (s == "throughput")
        out = LightVertexColouring::Throughput;
    else
        return false;
    return true;
}

Colour depthColour(int depth) {
    static const Colour kDepth[4] = {{1.0f, 0.92f, 0.25f, 1.f},    // y1: direct from the light
                                     {1.0f, 0.42f, 0.33f, 1.f},    // y2
                                     {0.78f, 0.47f, 1.0f, 1.f},    // y3
                                     {0.30f, 0.88f, 0.92f, 1.f}};  // y4 and deeper
    return kDepth[std::clamp(depth, 1, 4) - 1];
}

Colour throughputColour(const Rgb& beta) {
    const float m = maxComponent(beta);
    const Rgb c = m > 0.f ? beta / m : Rgb(0.f);
    return {srgbEncode(c.x), srgbEncode(c.y), srgbEncode(c.z), 1.f};
}

float lightVertexPointSize(size_t count, const Rect& area) {
    if (count == 0) return 1.f;
    const float s = std::sqrt(0.25f * area.width() * area.height() / float(count));
    return std::clamp(std::floor(s), 1.f, 3.f);
}

Colour lightVertexColour(const LightVertexPoint& v, LightVertexColouring c) {
    return c == LightVertexColouring::Depth ? depthColour(v.depth) : throughputColour(v.beta);
}

LightVertexPoints::LightVertexPoints() : shader_(std::make_unique<ShaderProgram>(kVertex, kFragment)) {
    glGenVertexArrays(1, &vao_);
    glGenBuffers(1, &vbo_);
    glBindVertexArray(vao_);
    glBindBuffer(GL_ARRAY_BUFFER, vbo_);
    glEnableVertexAttribArray(0);
    glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, sizeof(PointVertex),
                          reinterpret_cast<void*>(offsetof(PointVertex, p)));
    glEnableVertexAttribArray(1);
    glVertexAttribPointer(1, 3, GL_FLOAT, GL_FALSE, sizeof(PointVertex),
                          reinterpret_cast<void*>(offsetof(PointVertex, n)));
    glEnableVertexAttribArray(2);
    glVertexAttribPointer(2, 4, GL_FLOAT, GL_FALSE, sizeof(PointVertex),
                          reinterpret_cast<void*>(offsetof(PointVertex, c)));
    glBindVertexArray(0);
}

LightVertexPoints::~LightVertexPoints() {
    glDeleteBuffers(1, &vbo_);
    glDeleteVertexArrays(1, &vao_);
}

void LightVertexPoints::set(std::shared_ptr<const LightVertexCloud> cloud, LightVertexColouring colouring) {
    if (cloud == cloud_ && colouring == colouring_) return;
    cloud_ = std::move(cloud);
    colouring_ = colouring;
    std::vector<PointVertex> v;
    if (cloud_) {
        v.reserve(cloud_->points.size());
        for (const LightVertexPoint& p : cloud_->points) v.push_back({p.p, p.n, lightVertexColour(p, colouring_)});
    }
    count_ = v.size();
    glBindBuffer(GL_ARRAY_BUFFER, vbo_);
    glBufferData(GL_ARRAY_BUFFER, GLsizeiptr(v.size() * sizeof(PointVertex)), v.empty() ? nullptr : v.data(),
                 GL_DYNAMIC_DRAW);
    glBindBuffer(GL_ARRAY_BUFFER, 0);
}

void LightVertexPoints::draw(const glm::mat4& viewProj, const Vec3& eye, float lift, float pointSize) const {
    if (count_ == 0) return;
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);
    glDisable(GL_BLEND);
    glEnable(GL_PROGRAM_POINT_SIZE);
    shader_->use();
    glUniformMatrix4fv(shader_->uniform("uViewProj"), 1, GL_FALSE, &viewProj[0][0]);
    glUniform3f(shader_->uniform("uEye"), eye.x, eye.y, eye.z);
    glUniform1f(shader_->uniform("uLift"), lift);
    glUniform1f(shader_->uniform("uSize"), pointSize);
    glBindVertexArray(vao_);
    glDrawArrays(GL_POINTS, 0, GLsizei(count_));
    glBindVertexArray(0);
    glDisable(GL_PROGRAM_POINT_SIZE);
    glDisable(GL_DEPTH_TEST);
}

std::vector<float> drawMergeDiscs(Canvas& canvas, const glm::mat4& vp, const Rect& area, const MergeOverlay& o) {
    std::vector<float> radii;
    if (!o.merges) return radii;
    const MergeQueryResult& m = *o.merges;
    const float r = float(m.radius);
    for (size_t k = 0; k < m.query.at.size(); ++k) {
        if (o.only >= 0 && int(k) != o.only) {
            radii.push_back(0.f);
            continue;
        }
        const Vec3 c = m.query.at[k];
        const Vec3 n = k < o.normals.size() && glm::length(o.normals[k]) > 0.f ? glm::normalize(o.normals[k])
                                                                               : Vec3(0.f, 0.f, 1.f);
        const Frame f(n);  // the tangent plane: the kernel's disc (merge_radius.h)
        const auto centre = SceneView::project(vp, area, c);
        constexpr int kRim = 64;
        std::vector<glm::vec2> rim;
        for (int i = 0; i < kRim; ++i) {
            const float a = 2.f * kPi * float(i) / kRim;
            if (auto p = SceneView::project(vp, area, c + r * (std::cos(a) * f.s + std::sin(a) * f.t)))
                rim.push_back(*p);
        }
        if (!centre || rim.size() != kRim) {
            radii.push_back(0.f);
            continue;
        }
        float mean = 0.f;
        for (const glm::vec2& p : rim) mean += glm::length(p - *centre) / float(kRim);
        radii.push_back(mean);
        const Colour fill(kMergeDiscColour.x, kMergeDiscColour.y, kMergeDiscColour.z, 0.3f);
        for (int i = 0; i < kRim; ++i) canvas.triangle(*centre, rim[size_t(i)], rim[size_t((i + 1) % kRim)], fill);
        for (int i = 0; i < kRim; ++i) canvas.line(rim[size_t(i)], rim[size_t((i + 1) % kRim)], 2.f, kMergeDiscColour);
        if (mean < 4.f) canvas.ring(*centre, 9.f, 1.5f, kMergeDiscColour);  // too small to see: mark where it is
        // The light vertices the store's query found within r: the merge's partners.
        for (const LightVertexPoint& v : m.found[k])
            if (auto p = SceneView::project(vp, area, v.p)) {
                canvas.disc(*p, 7.f, kOutline);
                canvas.disc(*p, 5.5f, kMergeFoundOutline);
                canvas.disc(*p, 4.f, lightVertexColour(v, o.colouring));
            }
        if (o.labels) {
            std::string text = "r = " + fmt("%.4g", m.radius) + ": " + std::to_string(m.found[k].size()) + " found";
            canvas.label(centre->x + std::max(mean, 9.f) + 6.f, centre->y - 8.f, text, 1.6f, kMergeDiscColour,
                         kOutline);
        }
    }
    return radii;
}

void drawMergeLegend(Canvas& c, const Rect& area, const LightVertexCloud* cloud, const MergeOverlay& o,
                     LightVertexColouring colouring) {
    if (!cloud && !o.merges) return;
    const float scale = 1.6f, line = Canvas::textHeight(scale) + 4.f;
    std::vector<std::string> lines;
    if (cloud) {
        lines.push_back("light vertices of sample " + std::to_string(cloud->iteration) + ": " +
                        std::to_string(cloud->points.size()) + " of " + std::to_string(cloud->mergeable) +
                        " mergeable" + (cloud->points.size() < cloud->mergeable ? " (evenly subsampled)" : ""));
        lines.push_back(colouring == LightVertexColouring::Depth ? "colour: depth" : "colour: hue of the throughput");
    }
    if (o.merges) {
        size_t found = 0, discs = 0;
        for (size_t k = 0; k < o.merges->found.size(); ++k)
            if (o.only < 0 || int(k) == o.only) {
                found += o.merges->found[k].size();
                ++discs;
            }
        lines.push_back("merge radius r = " + fmt("%.4g", o.merges->radius) + " of sample " +
                        std::to_string(o.merges->query.sample) + ": " + std::to_string(found) +
                        " of its light vertices within r of " + std::to_string(discs) +
                        (discs == 1 ? " eye vertex" : " eye vertices") + " (white rings)");
    }
    float w = 0.f;
    for (const std::string& s : lines) w = std::max(w, Canvas::textWidth(s, scale));
    if (cloud && colouring == LightVertexColouring::Depth)  // the swatches after "colour: depth"
        w = std::max(w, Canvas::textWidth(lines[1], scale) + 4 * 26.f + Canvas::textWidth("y1y2y3y4+", scale));
    const float x = area.x0 + 8.f, y = area.y0 + 8.f;
    c.rect({x - 4.f, y - 4.f, x + w + 8.f, y + line * float(lines.size()) + 2.f}, kLegendBox);
    for (size_t i = 0; i < lines.size(); ++i) {
        const float ty = y + line * float(i);
        float tx = x + c.text(x, ty, lines[i], scale, kText);
        if (cloud && i == 1 && colouring == LightVertexColouring::Depth) {
            const char* names[4] = {"y1", "y2", "y3", "y4+"};
            for (int d = 1; d <= 4; ++d) {
                tx += 12.f;
                c.disc({tx + 5.f, ty + line * 0.45f}, 5.f, depthColour(d));
                tx += 14.f;
                tx += c.text(tx, ty, names[d - 1], scale, kText);
            }
        }
    }
}

}  // namespace pl::viz
