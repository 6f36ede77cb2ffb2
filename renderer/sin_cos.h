// sin and cos of an angle given in turns, phi = 2 pi u, for the warping
// functions (sampling.h): their angles come from a sample in [0, 1), the
// concentric disk's from [-1/8, 3/8]. The turn splits exactly into a quarter
// turn q and a remainder f in [-1/2, 1/2] quarter turns (4u - q is exact in
// float), so the polynomials need only |x| <= pi/4 and no argument
// reduction; both are Cephes' sinf/cosf minimax polynomials. Within 1.1e-7
// of the exact sin and cos of 2 pi u, closer than std::sin(2 pi u) in float
// (4e-7: 2 pi u rounds first), and inline and branch-free, a fraction of a
// libm call (tests/test_sin_cos.cpp).
#pragma once
#include <bit>
#include <cstdint>
#include "vecmath.h"

namespace pl {

struct SinCos {
    float sin = 0.f;
    float cos = 1.f;
};

// sin(2 pi u), cos(2 pi u) for |u| < 2^20.
inline SinCos sinCosTurns(float u) {
    const float t = 4.f * u;
    const float qf = (t + 0x1.8p23f) - 0x1.8p23f;  // the nearest quarter turn: float's own rounding to an integer
    const int q = int(qf);
    const float x = (t - qf) * (0.5f * kPi);  // |x| <= pi/4
    const float z = x * x;
    const float s = x + x * z * (-1.6666654611e-1f + z * (8.3321608736e-3f + z * -1.9515295891e-4f));
    const float c =
        1.f - 0.5f * z + z * z * (4.166664568298827e-2f + z * (-1.388731625493765e-3f + z * 2.443315711809948e-5f));
    // Rotate by q quarter turns: odd q swaps sin and cos, then the signs of the quadrant.
    const uint32_t swap = 0u - (uint32_t(q) & 1u);
    const uint32_t si = std::bit_cast<uint32_t>(s), ci = std::bit_cast<uint32_t>(c);
    const uint32_t sOut = ((si & ~swap) | (ci & swap)) ^ ((uint32_t(q) & 2u) << 30);
    const uint32_t cOut = ((ci & ~swap) | (si & swap)) ^ ((uint32_t(q + 1) & 2u) << 30);
    return {std::bit_cast<float>(sOut), std::bit_cast<float>(cOut)};
}

}  // namespace pl
