#include "plot_loglog.h"
#include <algorithm>
#include <cmath>
#include <cstdio>

namespace pl::viz {

namespace {

// "0.01", "0.1", "1", "10", "100", else "1e-5".
std::string decadeLabel(int e) {
    if (e >= -2 && e <= 3) {
        char buf[16];
        std::snprintf(buf, sizeof buf, "%g", std::pow(10.0, e));
        return buf;
    }
    return "1e" + std::to_string(e);
}

struct Range {
    double lo = INFINITY, hi = -INFINITY;  // log10
    void add(double v) {
        if (!(v > 0) || !std::isfinite(v)) return;
        lo = std::min(lo, std::log10(v));
        hi = std::max(hi, std::log10(v));
    }
    void finish() {
        if (!(lo <= hi)) lo = 0, hi = 1;
        lo = std::floor(lo + 1e-9);
        hi = std::ceil(hi - 1e-9);
        if (hi <= lo) hi = lo + 1;
    }
};

}  // namespace

Colour seriesColour(int i, bool dark) {
    // Okabe & Ito's colour-blind safe palette (black replaced by grey on dark backgrounds).
    static const Colour palette[] = {{0.90f, 0.62f, 0.00f, 1}, {0.34f, 0.71f, 0.91f, 1}, {0.00f, 0.62f, 0.45f, 1},
                                     {0.94f, 0.89f, 0.26f, 1}, {0.00f, 0.45f, 0.70f, 1}, {0.84f, 0.37f, 0.00f, 1},
                                     {0.80f, 0.47f, 0.65f, 1}, {0.60f, 0.60f, 0.60f, 1}};
    Colour c = palette[size_t(i) % 8];
    if (!dark && i % 8 == 3) c = {0.60f, 0.55f, 0.05f, 1};  // yellow is unreadable on white
    return c;
}

glm::vec2 PlotFrame::at(double x, double y) const {
    return {float(axes.x0 + (std::log10(x) - xLo) / (xHi - xLo) * axes.width()),
            float(axes.y1 - (std::log10(y) - yLo) / (yHi - yLo) * axes.height())};
}

PlotFrame plotFrame(const Rect& area, const LogLogPlot& plot, float s) {
    const float k = float(s), th = Canvas::textHeight(s);
    Range rx, ry;
    for (const PlotSeries& ser : plot.series)
        for (const PlotPoint& p : ser.points) {
            if (!(p.x > 0) || !(p.y > 0)) continue;
            rx.add(p.x);
            ry.add(p.y);
            if (p.yHi > p.yLo) {
                ry.add(p.yLo);
                ry.add(p.yHi);
            }
        }
    if (plot.floorY > 0) ry.add(plot.floorY);
    rx.finish();
    ry.finish();
    // Frame: title on top, y label above the axis, x label under the ticks, the
    // legend right of the axes when they keep 55 % of the width, else inside on the right.
    PlotFrame f;
    f.axes = {area.x0 + 62 * k, area.y0 + th * 2 + 16 * k, area.x1 - 16 * k, area.y1 - th * 2 - 22 * k};
    float lw = 0;
    for (const PlotSeries& ser : plot.series) lw = std::max(lw, Canvas::textWidth(ser.label, s));
    if (plot.guide) lw = std::max(lw, Canvas::textWidth(plot.guideLabel, s));
    if (plot.floorY > 0) lw = std::max(lw, Canvas::textWidth(plot.floorLabel, s));
    const float outside = lw + 44 * k;
    if (f.axes.width() - outside >= 0.55f * area.width()) {
        f.axes.x1 -= outside;
        f.legendOutside = true;
    }
    f.xLo = rx.lo;
    f.xHi = rx.hi;
    f.yLo = ry.lo;
    f.yHi = ry.hi;
    return f;
}

void drawLogLogPlot(Canvas& c, const Rect& area, const LogLogPlot& plot, float s) {
    const float k = float(s);
    const Colour bg = plot.dark ? Colour(0.10f, 0.10f, 0.11f, 1) : Colour(1, 1, 1, 1);
    const Colour ink = plot.dark ? Colour(0.92f, 0.92f, 0.92f, 1) : Colour(0.08f, 0.08f, 0.08f, 1);
    const Colour grid = plot.dark ? Colour(0.25f, 0.25f, 0.27f, 1) : Colour(0.86f, 0.86f, 0.86f, 1);
    const Colour minor = plot.dark ? Colour(0.17f, 0.17f, 0.19f, 1) : Colour(0.94f, 0.94f, 0.94f, 1);
    const float th = Canvas::textHeight(s);
    c.rect(area, bg);

    const PlotFrame f = plotFrame(area, plot, s);
    const Rect& r = f.axes;
    struct {
        double lo, hi;
    } rx{f.xLo, f.xHi}, ry{f.yLo, f.yHi};
    auto X = [&](double x) { return f.at(x, 1.0).x; };
    auto Y = [&](double y) { return f.at(1.0, y).y; };
    c.text(area.x0 + 8 * k, area.y0 + 6 * k, plot.title, s, ink);
    c.text(area.x0 + 8 * k, r.y0 - th - 4 * k, plot.yLabel, s, ink);
    c.text(r.x0 + (r.width() - Canvas::textWidth(plot.xLabel, s)) * 0.5f, r.y1 + th + 12 * k, plot.xLabel, s, ink);

    // Grid: minor lines at 2..9 of each decade (where decades are wide enough),
    // major ones at the decades, labelled every `step` decades so that labels
    // never overlap (a curve at float rounding spans many decades).
    const float decadeW = r.width() / float(rx.hi - rx.lo), decadeH = r.height() / float(ry.hi - ry.lo);
    const int stepX = decadeW > 0 ? std::max(1, int(std::ceil(Canvas::textWidth("1e-10", s) * 1.3f / decadeW))) : 1000;
    const int stepY = decadeH > 0 ? std::max(1, int(std::ceil(th * 1.6f / decadeH))) : 1000;
    if (decadeW > 24 * k)
        for (int e = int(rx.lo); e < int(rx.hi); ++e)
            for (int m = 2; m <= 9; ++m) {
                float x = X(m * std::pow(10.0, e));
                c.line({x, r.y0}, {x, r.y1}, 1.f, minor);
            }
    if (decadeH > 24 * k)
        for (int e = int(ry.lo); e < int(ry.hi); ++e)
            for (int m = 2; m <= 9; ++m) {
                float y = Y(m * std::pow(10.0, e));
                c.line({r.x0, y}, {r.x1, y}, 1.f, minor);
            }
    for (int e = int(rx.lo); e <= int(rx.hi); ++e) {
        if ((e - int(rx.lo)) % stepX != 0) continue;
        float x = X(std::pow(10.0, e));
        c.line({x, r.y0}, {x, r.y1}, 1.f, grid);
        const std::string l = decadeLabel(e);
        c.text(x - Canvas::textWidth(l, s) * 0.5f, r.y1 + 5 * k, l, s, ink);
    }
    for (int e = int(ry.lo); e <= int(ry.hi); ++e) {
        if ((e - int(ry.lo)) % stepY != 0) continue;
        float y = Y(std::pow(10.0, e));
        c.line({r.x0, y}, {r.x1, y}, 1.f, grid);
        const std::string l = decadeLabel(e);
        c.text(r.x0 - Canvas::textWidth(l, s) - 6 * k, y - th * 0.5f + k, l, s, ink);
    }
    c.rectOutline(r, 1.f, ink);

    c.pushClip(r);
    // The slope guide through the first point of the first series: y = y0 (x / x0)^slope.
    std::string guideText;
    Colour guideColour = plot.dark ? Colour(0.75f, 0.75f, 0.75f, 1) : Colour(0.35f, 0.35f, 0.35f, 1);
    if (plot.guide && plot.guideSeries >= 0 && size_t(plot.guideSeries) < plot.series.size()) {
        const PlotPoint* p0 = nullptr;
        for (const PlotPoint& p : plot.series[size_t(plot.guideSeries)].points)
            if (p.x > 0 && p.y > 0) {
                p0 = &p;
                break;
            }
        if (p0) {
            const double xa = std::pow(10.0, rx.lo), xb = std::pow(10.0, rx.hi);
            const double ya = p0->y * std::pow(xa / p0->x, plot.guideSlope),
                         yb = p0->y * std::pow(xb / p0->x, plot.guideSlope);
            c.dashedLine({X(xa), Y(ya)}, {X(xb), Y(yb)}, 1.5f * k, 8 * k, 5 * k, guideColour);
            guideText = plot.guideLabel;
        }
    }
    const Colour floorColour = plot.dark ? Colour(0.85f, 0.45f, 0.45f, 1) : Colour(0.70f, 0.20f, 0.20f, 1);
    if (plot.floorY > 0)
        c.dashedLine({r.x0, Y(plot.floorY)}, {r.x1, Y(plot.floorY)}, 1.f * k, 2 * k, 3 * k, floorColour);
    for (size_t i = 0; i < plot.series.size(); ++i) {
        const Colour col = seriesColour(int(i), plot.dark);
        const PlotPoint* prev = nullptr;
        for (const PlotPoint& p : plot.series[i].points) {
            if (!(p.x > 0) || !(p.y > 0)) continue;
            if (p.yHi > p.yLo && p.yLo > 0) {
                const float x = X(p.x);
                c.line({x, Y(p.yLo)}, {x, Y(p.yHi)}, 1.f * k, col);
                c.line({x - 3 * k, Y(p.yLo)}, {x + 3 * k, Y(p.yLo)}, 1.f * k, col);
                c.line({x - 3 * k, Y(p.yHi)}, {x + 3 * k, Y(p.yHi)}, 1.f * k, col);
            }
            if (prev) c.line({X(prev->x), Y(prev->y)}, {X(p.x), Y(p.y)}, 2.f * k, col);
            c.disc({X(p.x), Y(p.y)}, 3.f * k, col);
            prev = &p;
        }
    }
    c.popClip();

    // Legend, top right inside the plot.
    const std::string floorText = plot.floorY > 0 ? plot.floorLabel : "";
    float lw = std::max(Canvas::textWidth(guideText, s), Canvas::textWidth(floorText, s));
    for (const PlotSeries& ser : plot.series) lw = std::max(lw, Canvas::textWidth(ser.label, s));
    const size_t rows = plot.series.size() + (guideText.empty() ? 0 : 1) + (floorText.empty() ? 0 : 1);
    if (rows == 0) return;
    const float rowH = th + 6 * k;
    const float boxX0 = f.legendOutside ? r.x1 + 10 * k : r.x1 - lw - 44 * k;
    Rect box{boxX0, r.y0 + (f.legendOutside ? 0.f : 8 * k), boxX0 + lw + 36 * k,
             r.y0 + (f.legendOutside ? 0.f : 8 * k) + rowH * float(rows) + 6 * k};
    c.rect(box, plot.dark ? Colour(0.13f, 0.13f, 0.14f, 0.92f) : Colour(1, 1, 1, 0.92f));
    c.rectOutline(box, 1.f, grid);
    float y = box.y0 + 6 * k;
    for (size_t i = 0; i < plot.series.size(); ++i) {
        const Colour col = seriesColour(int(i), plot.dark);
        c.line({box.x0 + 6 * k, y + th * 0.5f}, {box.x0 + 26 * k, y + th * 0.5f}, 2.f * k, col);
        c.disc({box.x0 + 16 * k, y + th * 0.5f}, 3.f * k, col);
        c.text(box.x0 + 32 * k, y, plot.series[i].label, s, ink);
        y += rowH;
    }
    if (!guideText.empty()) {
        c.dashedLine({box.x0 + 6 * k, y + th * 0.5f}, {box.x0 + 26 * k, y + th * 0.5f}, 1.5f * k, 5 * k, 3 * k,
                     guideColour);
        c.text(box.x0 + 32 * k, y, guideText, s, ink);
        y += rowH;
    }
    if (!floorText.empty()) {
        c.dashedLine({box.x0 + 6 * k, y + th * 0.5f}, {box.x0 + 26 * k, y + th * 0.5f}, 1.f * k, 2 * k, 3 * k,
                     floorColour);
        c.text(box.x0 + 32 * k, y, floorText, s, ink);
    }
}

Rgba8Image renderLogLogPlot(const LogLogPlot& plot, int width, int height, float textScale) {
    Framebuffer fb;
    fb.resize(width, height);
    fb.bind();
    glClearColor(0, 0, 0, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    Canvas c;
    c.begin(width, height);
    drawLogLogPlot(c, {0, 0, float(width), float(height)}, plot, textScale);
    c.end();
    return fb.read();
}

}  // namespace pl::viz
