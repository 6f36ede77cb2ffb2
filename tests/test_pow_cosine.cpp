// The Phong lobe's cos^n (renderer/pow_cosine.h): by repeated squaring for a
// whole n up to 4096, within 1.2e-7 (twice a float's rounding, 2^-24) of the
// exact power wherever that is a normal float, as std::pow is; any other n
// (fractional, larger, negative, infinite, NaN) exactly std::pow.
#include <gtest/gtest.h>
#include <cfloat>
#include <cmath>
#include <vector>
#include "renderer/pow_cosine.h"

using namespace pl;

namespace {
constexpr double kTolerance = 1.2e-7;  // 2^-23: the squarings' rounding in double adds far less than float's 2^-24
}

TEST(PowCosine, WholeExponentsWithinAFloatsRounding) {
    double worst = 0.0;
    std::vector<int> exponents;
    for (int n = 0; n < 4096; n += (n < 256 ? 1 : 17)) exponents.push_back(n);
    exponents.push_back(4096);
    for (int n : exponents) {
        for (int i = 1; i <= 4000; ++i) {
            const float c = float(i) / 4000.f;
            const double exact = std::pow(double(c), double(n));
            if (exact < double(FLT_MIN)) continue;  // subnormal or zero: fewer digits
            worst = std::max(worst, std::abs(double(powCosine(c, float(n))) - exact) / exact);
        }
    }
    EXPECT_LE(worst, kTolerance);
    EXPECT_EQ(powCosine(0.5f, 0.f), 1.f);
    EXPECT_EQ(powCosine(0.f, 90.f), 0.f);
    EXPECT_EQ(powCosine(1.f, 4096.f), 1.f);
}

TEST(PowCosine, OtherExponentsAreStdPow) {
    const float inf = INFINITY;
    for (float n : {0.01f, 0.5f, 89.5f, 4096.5f, 4097.f, 1e5f, 3e9f, -1.f, -90.f, -0.f, inf, -inf})
        for (float c : {1e-3f, 0.2f, 0.7f, 0.999f, 1.f}) EXPECT_EQ(powCosine(c, n), std::pow(c, n)) << n << " " << c;
    EXPECT_TRUE(std::isnan(powCosine(0.5f, NAN)));
}
