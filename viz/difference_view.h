// The difference of two images of the same size for a side-by-side
// comparison: per pixel d = lum(a) - lum(b), shown red where a is brighter
// and blue where b is, with |d| * 2^exposure mapped to 0..1 through sqrt
// (small differences stay visible); black where they agree.
#pragma once
#include "gl_resources.h"
#include "renderer/image.h"
#include "renderer/vecmath.h"

namespace pl::viz {

struct DifferenceStats {
    double meanAbs = 0, maxAbs = 0;  // of the luminance difference
};

// Throws std::invalid_argument when the sizes differ.
Rgba8Image differenceImage(const Image& a, const Image& b, float exposure, DifferenceStats* stats = nullptr);

}  // namespace pl::viz
