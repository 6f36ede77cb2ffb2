// Perceptual colour map for values in [0, 1] (MIS weights, false colour):
// matplotlib's viridis (van der Walt & Smith), sRGB-encoded, interpolated
// linearly between nine control points at t = i/8.
#pragma once
#include <array>
#include <cstdint>
#include "renderer/vecmath.h"

namespace pl::viz {

// Display (sRGB-encoded) colour in [0,1]^3; t is clamped to [0, 1].
Rgb viridis(float t);
std::array<uint8_t, 3> viridisBytes(float t);

}  // namespace pl::viz
