#include "lobe_view.h"
#include <algorithm>
#include "scene_view.h"

namespace pl::viz {

namespace {
struct Projector {
    const glm::mat4& vp;
    const Rect& area;
    bool operator()(const Vec3& p, glm::vec2& out) const {
        auto s = SceneView::project(vp, area, p);
        if (s) out = *s;
        return s.has_value();
    }
};

// The polar surface r(w) = size value(w) / max value: its rings, and every fourth meridian.
void surface(Canvas& c, const Projector& project, const LobeOverlay& o, const std::vector<float>& values,
             float maxValue, float width, const Colour& col) {
    const Lobe& l = *o.lobe;
    if (!(maxValue > 0.f)) return;
    auto point = [&](int i, int j) {
        const size_t k = size_t(i * l.segments + j);
        return o.at + l.dirs[k] * (o.size * values[k] / maxValue);
    };
    auto edge = [&](int i0, int j0, int i1, int j1) {
        glm::vec2 a, b;
        if (values[size_t(i0 * l.segments + j0)] <= 0.f && values[size_t(i1 * l.segments + j1)] <= 0.f) return;
        if (project(point(i0, j0), a) && project(point(i1, j1), b)) c.line(a, b, width, col);
    };
    for (int i = 0; i < l.rings; ++i)
        for (int j = 0; j < l.segments; ++j) {
            edge(i, j, i, (j + 1) % l.segments);
            if (i + 1 < l.rings && j % 4 == 0) edge(i, j, i + 1, j);
        }
}
}  // namespace

void drawLobe(Canvas& c, const glm::mat4& viewProj, const Rect& area, const LobeOverlay& o) {
    if (!o.lobe) return;
    const Lobe& l = *o.lobe;
    const Projector project{viewProj, area};
    if (o.density) surface(c, project, o, l.pdfW, l.maxPdf(), 1.f, kLobePdfColour);
    surface(c, project, o, l.value, l.maxValue(), 2.f, kLobeColour);
    glm::vec2 a, b;
    const bool atOnScreen = project(o.at, a);
    auto ray = [&](const Vec3& dir, float length, float width, const Colour& col, bool dashed) {
        if (!atOnScreen || !project(o.at + dir * length, b)) return;
        if (dashed)
            c.dashedLine(a, b, width, 8.f, 5.f, col);
        else
            c.line(a, b, width, col);
    };
    // A delta lobe is a spike; its length is the probability of choosing it (at least a quarter).
    for (const Lobe::Delta& d : l.deltas) ray(d.dir, o.size * std::max(d.probability, 0.25f), 5.f, kLobeColour, false);
    for (const Vec3& d : o.connections) ray(d, o.size * 1.4f, 2.f, kConnectionDirColour, true);
    for (const Vec3& d : o.sampled) ray(d, o.size * 1.4f, 3.f, kSampledColour, false);
}

}  // namespace pl::viz
