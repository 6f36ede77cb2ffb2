// Colour-map legends: a horizontal viridis bar with tick labels, for MIS
// weights (0 .. 1) and for the false-colour view (powers of ten).
#pragma once
#include <string>
#include <vector>
#include "canvas.h"

namespace pl::viz {

struct LegendTick {
    float t;            // position along the bar, 0 .. 1
    std::string label;  // drawn below the bar
};

// Draws the bar in `bar` (left = t 0, right = t 1) with the title on its left
// and the ticks below it. Returns the rectangle everything covers.
Rect drawLegend(Canvas& c, const Rect& bar, const std::string& title, const std::vector<LegendTick>& ticks,
                float scale);

std::vector<LegendTick> weightTicks();                                // 0, 0.25, 0.5, 0.75, 1
std::vector<LegendTick> decadeTicks(float log10Min, float log10Max);  // 1e-3 .. 1e1

}  // namespace pl::viz
