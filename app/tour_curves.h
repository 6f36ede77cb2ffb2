// The error curves a step compares (its lowerError claims' configurations):
// relMSE against the claim's reference after 1, 2, 4, ... samples per pixel
// up to twice the claim's samples, with the render time each took, for the
// handout's error plot.
#pragma once
#include <cstdint>
#include <string>
#include <vector>
#include "tour.h"

namespace pl::app {

struct CurvePoint {
    uint64_t spp = 0;
    double seconds = 0;  // the renderer's own time for those samples
    double relMse = 0;
};
struct TourCurve {
    std::string label;
    std::vector<CurvePoint> points;
};

// Empty when the step has no lowerError claim. width, height: the render size.
std::vector<TourCurve> stepErrorCurves(const Tour& tour, size_t i, int width, int height, int threads = 0);

}  // namespace pl::app
