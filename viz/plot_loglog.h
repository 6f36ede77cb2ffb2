// A log-log plot of error against time (or samples): one curve per
// configuration (the mean of its runs, with the spread of the runs as error
// bars), a dashed guide of slope -1 (unbiased Monte Carlo: MSE ~ 1/N, so
// ~ 1/time), decade ticks and grid, axis labels and a legend. Drawn with the
// Canvas into any rectangle (the GUI's live panel), or offscreen into an
// image (`pathlab converge`, convergence.png).
#pragma once
#include <string>
#include <vector>
#include "canvas.h"

namespace pl::viz {

struct PlotPoint {
    double x = 0, y = 0;
    double yLo = 0, yHi = 0;  // spread (error bar); yHi <= yLo: none
};

struct PlotSeries {
    std::string label;
    std::vector<PlotPoint> points;  // x ascending; points with x or y <= 0 are skipped
};

struct LogLogPlot {
    std::string title, xLabel, yLabel;
    std::vector<PlotSeries> series;
    bool guide = true;  // the slope guide, through the first point of series guideSeries
    int guideSeries = 0;
    double guideSlope = -1.0;
    std::string guideLabel = "slope -1 (MSE ~ 1/t)";
    bool dark = true;   // GUI colours; false: dark ink on white (for files)
    double floorY = 0;  // > 0: a dotted horizontal line (e.g. the reference's own noise)
    std::string floorLabel;
};

// Where a plot's data land: the axes' rectangle and the decade ranges
// (log10) that drawLogLogPlot uses for this plot in this area.
struct PlotFrame {
    Rect axes;
    double xLo = 0, xHi = 1, yLo = 0, yHi = 1;  // log10 of the axis ends
    bool legendOutside = false;                 // the legend right of the axes (where it fits), never over a curve
    glm::vec2 at(double x, double y) const;     // data -> pixel
};
PlotFrame plotFrame(const Rect& area, const LogLogPlot& plot, float textScale = 1);

// The i-th curve's colour (a categorical palette that stays readable on both backgrounds).
Colour seriesColour(int index, bool dark);

void drawLogLogPlot(Canvas& c, const Rect& area, const LogLogPlot& plot, float textScale = 1);

// Needs a current OpenGL context (HeadlessContext): draws into a framebuffer and reads it back.
Rgba8Image renderLogLogPlot(const LogLogPlot& plot, int width, int height, float textScale = 1);

}  // namespace pl::viz
