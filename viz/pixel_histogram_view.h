// The per-pixel sample explorer's histogram: the pixel's contributions on a
// log axis (decades of w f/p), stacked by technique (s,t), beside the
// pixel's mean and variance, each technique's share of the variance and the
// largest contributions (technique, value, sample, source pixel). Drawn with
// the Canvas into any rectangle; the layout says where every bar and listed
// sample lands (for clicks, and for the tests).
#pragma once
#include <vector>
#include "analysis/pixel_study.h"
#include "canvas.h"

namespace pl::viz {

struct HistogramLayout {
    Rect axes;                     // the bars
    Rect text;                     // statistics and the largest contributions
    uint64_t countMax = 1;         // the count axis' top
    std::vector<Rect> sampleRows;  // one per PixelStatistics::largest entry
    // Layer `layer` of bin `bin` (empty when it counts nothing).
    Rect bar(const PixelHistogram& h, int bin, int layer) const;
};

HistogramLayout histogramLayout(const Rect& area, const PixelStudy& study, int scale = 1);
Colour layerColour(int layer);  // the histogram layer's (technique's) colour
void drawPixelHistogram(Canvas& c, const Rect& area, const PixelStudy& study, int scale = 1);

// What lies under point p: a bar (bin and layer) or a listed sample; the
// contribution to replay: a listed sample's, or the largest one in the bar.
struct HistogramHit {
    int bin = -1, layer = -1;
    int contribution = -1;  // index into study.samples.contributions, -1: nothing
};
HistogramHit histogramHit(const HistogramLayout& layout, const PixelStudy& study, glm::vec2 p);
// The largest contribution of the layer's technique in the bin (-1: none).
int largestInBin(const PixelStudy& study, int bin, int layer);

}  // namespace pl::viz
