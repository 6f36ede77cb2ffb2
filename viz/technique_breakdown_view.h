// The technique breakdown of one pixel as bar charts: above, each technique's
// weighted mean under balance, power and uniform weights side by side (the
// grid at one pixel: which technique carries the pixel under which
// heuristic); below, its unweighted estimate f/p with +-1 standard error
// (which technique would be noisy alone). Each chart has its own linear axis
// from 0. The layout says where each bar lands (clicks, tests).
#pragma once
#include "analysis/technique_breakdown.h"
#include "canvas.h"

namespace pl::viz {

struct BreakdownLayout {
    Rect weightedAxes, unweightedAxes;
    double weightedMax = 1, unweightedMax = 1;  // the axes' tops
    int rows = 0, heuristics = 0;
    Rect weightedBar(const TechniqueBreakdown& b, int row, int heuristic) const;
    Rect unweightedBar(const TechniqueBreakdown& b, int row) const;
    // The error bar's ends (y) of a row's unweighted estimate: mean -+ one standard error.
    float errorY(const TechniqueBreakdown& b, int row, double sign) const;
    float groupX0(int row) const;
    float groupWidth() const;
};

BreakdownLayout breakdownLayout(const Rect& area, const TechniqueBreakdown& b, int scale = 1);
Colour heuristicColour(MisHeuristic h);
Colour unweightedColour();
Colour errorBarColour();
void drawTechniqueBreakdown(Canvas& c, const Rect& area, const TechniqueBreakdown& b, int scale = 1);
// The row (technique) whose bars' column holds p, -1: none.
int breakdownHit(const BreakdownLayout& layout, glm::vec2 p);

}  // namespace pl::viz
