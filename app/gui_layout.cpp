#include "gui_layout.h"
#include <algorithm>

namespace pl::app {

WindowLayout defaultLayout(const std::string& title, glm::vec2 d, float fontSize, bool withErrorPlot) {
    const float controls = std::clamp(22.f * fontSize, 0.18f * d.x, 0.32f * d.x);
    const float x = controls, rest = d.x - controls, top = 0.56f * d.y;
    const float renderW = 0.45f * rest, gridW = 0.5f * rest;
    auto box = [](float x0, float y0, float w, float h) { return WindowLayout{{x0, y0}, {w, h}, true}; };
    if (title == "Controls") return box(0, 0, controls, d.y);
    if (title == "Render") return box(x, 0, renderW, top);
    if (title == "Scene") return box(x + renderW, 0, rest - renderW, withErrorPlot ? 0.5f * top : top);
    if (title == "Error vs time") return box(x + renderW, 0.5f * top, rest - renderW, 0.5f * top);
    if (title == "Techniques") return box(x, top, gridW, d.y - top);
    if (title == "Path inspector") return box(x + gridW, top, rest - gridW, d.y - top);
    return box(0.3f * d.x, 0.1f * d.y, 0.4f * d.x, 0.6f * d.y);
}

WindowLayout fitInside(WindowLayout w, glm::vec2 display) {
    if (!(display.x > 0.f) || !(display.y > 0.f)) return w;
    w.size = glm::clamp(w.size, glm::vec2(32.f), display);
    w.pos = glm::clamp(w.pos, glm::vec2(0.f), display - w.size);
    return w;
}

void fitLayout(std::map<std::string, WindowLayout>& layout, glm::vec2 from, glm::vec2 display) {
    const bool scale = from.x > 0.f && from.y > 0.f;
    for (auto& [name, w] : layout) {
        if (scale) {
            const glm::vec2 k = display / from;
            w.pos *= k;
            w.size *= k;
        }
        w = fitInside(w, display);
    }
}

}  // namespace pl::app
