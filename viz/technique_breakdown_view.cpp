#include "technique_breakdown_view.h"
#include <algorithm>
#include <cstdio>

namespace pl::viz {

namespace {
const Colour kBackground(0.10f, 0.10f, 0.11f, 1), kInk(0.92f, 0.92f, 0.92f, 1), kDim(0.60f, 0.60f, 0.62f, 1);

std::string format(double v) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.3g", v);
    return buf;
}

float yOf(const Rect& axes, double v, double top) {
    return axes.y1 - axes.height() * float(std::clamp(v / top, 0.0, 1.0));
}
}  // namespace

Colour heuristicColour(MisHeuristic h) {
    switch (h) {
    case MisHeuristic::Balance: return {0.35f, 0.65f, 0.95f, 1};
    case MisHeuristic::Power: return {0.95f, 0.60f, 0.20f, 1};
    default: return {0.55f, 0.85f, 0.40f, 1};
    }
}
Colour unweightedColour() { return {0.75f, 0.45f, 0.90f, 1}; }
Colour errorBarColour() { return {0.98f, 0.98f, 0.98f, 1}; }

BreakdownLayout breakdownLayout(const Rect& area, const TechniqueBreakdown& b, int scale) {
    BreakdownLayout l;
    l.rows = int(b.rows.size());
    l.heuristics = int(b.heuristics.size());
    const float line = Canvas::textHeight(scale) + 4.f * scale;
    const float left = area.x0 + 56.f * scale, right = area.x1 - 8.f * scale;
    const float top = area.y0 + line * 1.5f, bottom = area.y1 - line * 1.5f;
    const float mid = (top + bottom) / 2;
    l.weightedAxes = {left, top, right, mid - line * 1.5f};
    l.unweightedAxes = {left, mid + line * 0.5f, right, bottom};
    double wMax = 0, uMax = 0;
    for (const auto& r : b.rows) {
        for (double v : r.weighted) wMax = std::max(wMax, v);
        uMax = std::max(uMax, r.unweighted + r.unweightedStdError);
    }
    l.weightedMax = wMax > 0 ? wMax * 1.05 : 1.0;
    l.unweightedMax = uMax > 0 ? uMax * 1.05 : 1.0;
    return l;
}

float BreakdownLayout::groupWidth() const { return weightedAxes.width() / float(std::max(rows, 1)); }
float BreakdownLayout::groupX0(int row) const { return weightedAxes.x0 + groupWidth() * float(row); }

Rect BreakdownLayout::weightedBar(const TechniqueBreakdown& b, int row, int h) const {
    const float gw = groupWidth(), pad = std::max(1.f, gw * 0.1f);
    const float w = (gw - 2 * pad) / float(std::max(heuristics, 1));
    const float x0 = groupX0(row) + pad + w * float(h);
    return {x0, yOf(weightedAxes, b.rows[size_t(row)].weighted[size_t(h)], weightedMax), x0 + w, weightedAxes.y1};
}

Rect BreakdownLayout::unweightedBar(const TechniqueBreakdown& b, int row) const {
    const float gw = groupWidth(), pad = std::max(1.f, gw * 0.2f);
    return {groupX0(row) + pad, yOf(unweightedAxes, b.rows[size_t(row)].unweighted, unweightedMax),
            groupX0(row) + gw - pad, unweightedAxes.y1};
}

float BreakdownLayout::errorY(const TechniqueBreakdown& b, int row, double sign) const {
    const auto& r = b.rows[size_t(row)];
    return yOf(unweightedAxes, r.unweighted + sign * r.unweightedStdError, unweightedMax);
}

void drawTechniqueBreakdown(Canvas& c, const Rect& area, const TechniqueBreakdown& b, int scale) {
    const BreakdownLayout l = breakdownLayout(area, b, scale);
    const float line = Canvas::textHeight(scale) + 4.f * scale;
    c.rect(area, kBackground);
    float x = area.x0 + 4.f * scale;
    x += c.text(x, area.y0 + 2.f * scale, "weighted means w f/p per technique:  ", scale, kInk);
    for (size_t h = 0; h < b.heuristics.size(); ++h) {
        c.rect({x, area.y0 + 4.f * scale, x + 10.f * scale, area.y0 + line - 2.f * scale},
               heuristicColour(b.heuristics[h]));
        x += 14.f * scale;
        x += c.text(x, area.y0 + 2.f * scale,
                    std::string(heuristicName(b.heuristics[h])) + " (sum " + format(b.totals[h]) + ")   ", scale, kInk);
    }
    c.text(area.x0 + 4.f * scale, l.unweightedAxes.y0 - line * 1.3f,
           "unweighted f/p per technique (its estimate alone), +-1 standard error", scale, kInk);
    for (int r = 0; r < l.rows; ++r) {
        for (int h = 0; h < l.heuristics; ++h) c.rect(l.weightedBar(b, r, h), heuristicColour(b.heuristics[size_t(h)]));
        c.rect(l.unweightedBar(b, r), unweightedColour());
        const float cx = l.groupX0(r) + l.groupWidth() / 2;
        if (b.rows[size_t(r)].unweightedStdError > 0) {
            const float y0 = l.errorY(b, r, 1.0), y1 = l.errorY(b, r, -1.0), hw = l.groupWidth() * 0.15f;
            c.line({cx, y0}, {cx, y1}, 1.5f, errorBarColour());
            c.line({cx - hw, y0}, {cx + hw, y0}, 1.5f, errorBarColour());
            c.line({cx - hw, y1}, {cx + hw, y1}, 1.5f, errorBarColour());
        }
        const auto& st = b.rows[size_t(r)].st;
        const std::string name = techniqueLabel(st);
        if (Canvas::textWidth(name, scale) < l.groupWidth() + 2)
            for (const Rect* axes : {&l.weightedAxes, &l.unweightedAxes})
                c.text(cx - Canvas::textWidth(name, scale) / 2, axes->y1 + 2.f * scale, name, scale, kDim);
    }
    for (const auto& [axes, top] :
         {std::pair{l.weightedAxes, l.weightedMax}, std::pair{l.unweightedAxes, l.unweightedMax}}) {
        c.rectOutline(axes, 1.f, kDim);
        c.text(area.x0 + 4.f * scale, axes.y0, format(top), scale, kDim);
        c.text(area.x0 + 4.f * scale, axes.y1 - line, "0", scale, kDim);
    }
}

int breakdownHit(const BreakdownLayout& l, glm::vec2 p) {
    for (const Rect& axes : {l.weightedAxes, l.unweightedAxes})
        if (axes.contains(p.x, p.y)) {
            const int row = int((p.x - axes.x0) / l.groupWidth());
            return row >= 0 && row < l.rows ? row : -1;
        }
    return -1;
}

}  // namespace pl::viz
