// sin and cos of 2 pi u (renderer/sin_cos.h) against the double-precision
// functions: a grid of 2^23 + 1 points of [-1, 1] (step 2^-22), the 64 floats
// either side of every eighth of a turn (where the nearest quarter turn
// changes), the quarter turns exactly, and the unit length the warping
// functions rely on.
#include <gtest/gtest.h>
#include <cmath>
#include <numbers>
#include "renderer/sin_cos.h"

using namespace pl;

namespace {
constexpr double kTolerance = 1.1e-7;  // the polynomials on |x| <= pi/4 and the rounding of x (1.07e-7 at worst)

double errorAt(float u) {
    const SinCos r = sinCosTurns(u);
    const double phi = 2.0 * std::numbers::pi * double(u);
    return std::max(std::abs(double(r.sin) - std::sin(phi)), std::abs(double(r.cos) - std::cos(phi)));
}
}  // namespace

TEST(SinCosTurns, WithinToleranceOfDoubleOnAllOfMinusOneToOne) {
    double worst = 0.0;
    float worstU = 0.f;
    constexpr int kSteps = 1 << 22;
    for (int i = -kSteps; i <= kSteps; ++i) {
        const float u = float(i) / float(kSteps);
        const double e = errorAt(u);
        if (e > worst) worst = e, worstU = u;
    }
    EXPECT_LE(worst, kTolerance) << "at u = " << worstU;
}

TEST(SinCosTurns, FloatsNextToTheQuadrantBoundaries) {
    // The last floats before and the first after each multiple of 1/8 (where
    // the nearest quarter turn changes) and of 1/4 (where sin or cos is 0).
    for (int k = -8; k <= 8; ++k) {
        float u = float(k) / 8.f;
        float below = u, above = u;
        for (int j = 0; j < 64; ++j) {
            below = std::nextafter(below, -2.f);
            above = std::nextafter(above, 2.f);
            if (below >= -1.f) {
                EXPECT_LE(errorAt(below), kTolerance) << below;
            }
            if (above <= 1.f) {
                EXPECT_LE(errorAt(above), kTolerance) << above;
            }
        }
        EXPECT_LE(errorAt(u), kTolerance) << u;
    }
}

TEST(SinCosTurns, QuarterTurnsAreExact) {
    const float expectSin[] = {0.f, 1.f, 0.f, -1.f, 0.f}, expectCos[] = {1.f, 0.f, -1.f, 0.f, 1.f};
    for (int q = 0; q <= 4; ++q) {
        const SinCos r = sinCosTurns(0.25f * float(q));
        EXPECT_EQ(r.sin, expectSin[q]) << q;
        EXPECT_EQ(r.cos, expectCos[q]) << q;
        const SinCos m = sinCosTurns(-0.25f * float(q));
        EXPECT_EQ(m.sin, -expectSin[q]) << q;
        EXPECT_EQ(m.cos, expectCos[q]) << q;
    }
}

TEST(SinCosTurns, UnitLength) {
    for (int i = 0; i < 1 << 20; ++i) {
        const SinCos r = sinCosTurns(float(i) / float(1 << 20));
        EXPECT_NEAR(double(r.sin) * r.sin + double(r.cos) * r.cos, 1.0, 3e-7) << i;
    }
}
