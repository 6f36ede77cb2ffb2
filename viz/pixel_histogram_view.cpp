#include "pixel_histogram_view.h"
#include <algorithm>
#include <cmath>
#include <cstdio>
#include "plot_loglog.h"

namespace pl::viz {

namespace {
const Colour kBackground(0.10f, 0.10f, 0.11f, 1), kInk(0.92f, 0.92f, 0.92f, 1), kDim(0.60f, 0.60f, 0.62f, 1),
    kGrid(0.25f, 0.25f, 0.27f, 1);

std::string format(const char* fmt, double v) {
    char buf[64];
    std::snprintf(buf, sizeof buf, fmt, v);
    return buf;
}

const TechniqueStatistics* statsOf(const PixelStudy& p, const Technique& st) {
    for (const TechniqueStatistics& t : p.statistics.techniques)
        if (t.st == st) return &t;
    return nullptr;
}
}  // namespace

Colour layerColour(int layer) { return seriesColour(layer, true); }

HistogramLayout histogramLayout(const Rect& area, const PixelStudy& p, int scale) {
    HistogramLayout l;
    const float line = Canvas::textHeight(scale) + 4.f * scale;
    const float textWidth = std::min(area.width() * 0.45f, 420.f * scale);
    l.axes = {area.x0 + 60.f * scale, area.y0 + line * 1.5f, area.x1 - textWidth - 16.f * scale, area.y1 - line * 2.5f};
    l.text = {l.axes.x1 + 16.f * scale, area.y0 + line * 1.5f, area.x1 - 4.f * scale, area.y1};
    for (int b = 0; b < p.histogram.bins; ++b) l.countMax = std::max(l.countMax, p.histogram.binTotal(b));
    // The list of largest contributions starts below the statistics lines (mean, variance, shares).
    const int lines = 3 + p.histogram.layers();
    float y = l.text.y0 + line * float(lines + 1);
    for (size_t i = 0; i < p.statistics.largest.size(); ++i, y += line)
        l.sampleRows.push_back({l.text.x0, y, l.text.x1, y + line});
    return l;
}

Rect HistogramLayout::bar(const PixelHistogram& h, int bin, int layer) const {
    const float w = axes.width() / float(std::max(h.bins, 1));
    uint64_t below = 0;
    for (int j = 0; j < layer; ++j) below += h.counts[size_t(j)][size_t(bin)];
    const uint64_t n = h.counts[size_t(layer)][size_t(bin)];
    auto y = [&](uint64_t c) { return axes.y1 - axes.height() * float(c) / float(countMax); };
    return {axes.x0 + w * float(bin) + 1.f, y(below + n), axes.x0 + w * float(bin + 1) - 1.f, y(below)};
}

void drawPixelHistogram(Canvas& c, const Rect& area, const PixelStudy& p, int scale) {
    const HistogramLayout l = histogramLayout(area, p, scale);
    const PixelHistogram& h = p.histogram;
    const float line = Canvas::textHeight(scale) + 4.f * scale;
    c.rect(area, kBackground);
    c.text(area.x0 + 4.f * scale, area.y0 + 2.f * scale,
           "contributions w f/p landing in the pixel, " + std::to_string(p.statistics.iterations) +
               " samples (log axis, stacked by technique)",
           scale, kInk);
    // Decade ticks along x, counts along y.
    for (int d = int(h.log10Min); d <= int(h.log10Max); ++d) {
        const float x = l.axes.x0 + l.axes.width() * float((d - h.log10Min) / (h.log10Max - h.log10Min));
        c.line({x, l.axes.y0}, {x, l.axes.y1}, 1.f, kGrid);
        const std::string label = "1e" + std::to_string(d);
        c.text(x - Canvas::textWidth(label, scale) / 2, l.axes.y1 + 3.f * scale, label, scale, kDim);
    }
    c.text(l.axes.x0, l.axes.y1 + line * 1.2f, "w f/p (mean of RGB)", scale, kDim);
    c.text(area.x0 + 4.f * scale, l.axes.y0, std::to_string(l.countMax), scale, kDim);
    c.text(area.x0 + 4.f * scale, l.axes.y1 - line, "0", scale, kDim);
    for (int b = 0; b < h.bins; ++b)
        for (int j = 0; j < h.layers(); ++j)
            if (h.counts[size_t(j)][size_t(b)]) c.rect(l.bar(h, b, j), layerColour(j));
    c.rectOutline(l.axes, 1.f, kDim);
    // Statistics: the pixel, then each technique's share of the variance, then the largest samples.
    const PixelStatistics& s = p.statistics;
    float y = l.text.y0;
    c.text(l.text.x0, y, "mean " + format("%.5g", s.value) + "   variance " + format("%.4g", s.variance), scale, kInk);
    y += line;
    if (h.zeros) c.text(l.text.x0, y, std::to_string(h.zeros) + " zero-weight contributions not drawn", scale, kDim);
    y += line;
    c.text(l.text.x0, y, "technique   mean      variance share", scale, kDim);
    y += line;
    double otherValue = 0, otherShare = 0;  // the "other" layer: sums over the techniques not named
    for (const TechniqueStatistics& t : s.techniques)
        if (t.count > 0 && h.layerOf(t.st) == int(h.techniques.size())) {
            otherValue += t.value;
            otherShare += t.share;
        }
    for (int j = 0; j < h.layers(); ++j) {
        c.rect({l.text.x0, y + 2.f, l.text.x0 + 8.f * scale, y + line - 4.f}, layerColour(j));
        char buf[128];
        if (size_t(j) < h.techniques.size()) {
            const TechniqueStatistics* t = statsOf(p, h.techniques[size_t(j)]);
            std::snprintf(buf, sizeof buf, "%-7s %9.4g %9.3g %5.1f%%", techniqueLabel(t->st).c_str(), t->value,
                          t->variance, 100.0 * t->share);
        } else {
            std::snprintf(buf, sizeof buf, "%-7s %9.4g %9s %5.1f%%", "other", otherValue, "", 100.0 * otherShare);
        }
        c.text(l.text.x0 + 12.f * scale, y, buf, scale, kInk);
        y += line;
    }
    c.text(l.text.x0, l.sampleRows.empty() ? y : l.sampleRows[0].y0 - line, "largest (click to inspect):", scale, kDim);
    for (size_t i = 0; i < l.sampleRows.size(); ++i) {
        const RegionContribution& r = p.samples.contributions[size_t(s.largest[i])];
        char buf[160];
        std::snprintf(buf, sizeof buf, "%-7s %9.4g  sample %llu of %d,%d", techniqueLabel(r.c.technique()).c_str(),
                      contributionValue(r.c.weighted), (unsigned long long)r.sample, r.sourceX, r.sourceY);
        c.text(l.sampleRows[i].x0, l.sampleRows[i].y0, buf, scale, kInk);
    }
}

int largestInBin(const PixelStudy& p, int bin, int layer) {
    const PixelHistogram& h = p.histogram;
    if (layer < 0 || layer >= h.layers()) return -1;
    int best = -1;
    double bestValue = -1;
    for (size_t i = 0; i < p.samples.contributions.size(); ++i) {
        const Contribution& c = p.samples.contributions[i].c;
        const double v = contributionValue(c.weighted);
        if (h.layerOf(c.technique()) == layer && h.binOf(v) == bin && v > bestValue) {
            best = int(i);
            bestValue = v;
        }
    }
    return best;
}

HistogramHit histogramHit(const HistogramLayout& l, const PixelStudy& p, glm::vec2 q) {
    HistogramHit hit;
    for (size_t i = 0; i < l.sampleRows.size(); ++i)
        if (l.sampleRows[i].contains(q.x, q.y)) {
            hit.contribution = p.statistics.largest[i];
            return hit;
        }
    const PixelHistogram& h = p.histogram;
    for (int b = 0; b < h.bins; ++b)
        for (int j = 0; j < h.layers(); ++j) {
            if (!h.counts[size_t(j)][size_t(b)] || !l.bar(h, b, j).contains(q.x, q.y)) continue;
            hit.bin = b;
            hit.layer = j;
            hit.contribution = largestInBin(p, b, j);
            return hit;
        }
    return hit;
}

}  // namespace pl::viz
