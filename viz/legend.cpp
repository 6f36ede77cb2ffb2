#include "legend.h"
#include <cmath>
#include <cstdio>
#include "colormap.h"

namespace pl::viz {

Rect drawLegend(Canvas& c, const Rect& bar, const std::string& title, const std::vector<LegendTick>& ticks,
                float scale) {
    const Colour text(0.92f, 0.92f, 0.92f, 1.f);
    const int columns = std::max(1, int(bar.width()));
    for (int i = 0; i < columns; ++i) {
        // One column per pixel, coloured by the value at its centre.
        float t = (float(i) + 0.5f) / float(columns);
        Rgb v = viridis(t);
        c.rect({bar.x0 + float(i), bar.y0, bar.x0 + float(i + 1), bar.y1}, Colour(v, 1.f));
    }
    c.rectOutline({bar.x0 - 1, bar.y0 - 1, bar.x1 + 1, bar.y1 + 1}, 1.f, Colour(0.6f, 0.6f, 0.6f, 1.f));
    const float th = Canvas::textHeight(scale);
    float titleW = Canvas::textWidth(title, scale);
    float ty = bar.y0 + (bar.height() - th) * 0.5f + scale;
    c.text(bar.x0 - titleW - 6.f * scale, ty, title, scale, text);
    float bottom = bar.y1;
    for (const LegendTick& tk : ticks) {
        float x = bar.x0 + tk.t * bar.width();
        c.rect({x - 0.5f * scale, bar.y1, x + 0.5f * scale, bar.y1 + 3.f * scale}, text);
        float w = Canvas::textWidth(tk.label, scale);
        c.text(x - w * 0.5f, bar.y1 + 4.f * scale, tk.label, scale, text);
        bottom = bar.y1 + 4.f * scale + th;
    }
    return {bar.x0 - titleW - 6.f * scale, bar.y0 - 1, bar.x1 + Canvas::textWidth("0.00", scale) * 0.5f + 2, bottom};
}

std::vector<LegendTick> weightTicks() {
    return {{0.f, "0"}, {0.25f, "0.25"}, {0.5f, "0.5"}, {0.75f, "0.75"}, {1.f, "1"}};
}

std::vector<LegendTick> decadeTicks(float lo, float hi) {
    std::vector<LegendTick> out;
    if (!(hi > lo)) return out;
    for (int e = int(std::ceil(lo)); e <= int(std::floor(hi)); ++e) {
        char buf[16];
        std::snprintf(buf, sizeof buf, "1e%d", e);
        out.push_back({(float(e) - lo) / (hi - lo), buf});
    }
    return out;
}

}  // namespace pl::viz
