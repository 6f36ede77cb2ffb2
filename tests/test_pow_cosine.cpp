// The Phong lobe's cos^n (renderer/sampling.h): by repeated squaring for a
// whole n up to 4096, within a float's rounding (1.2e-7) of the exact power
// wherever that is a normal float, as std::pow is; any other n exactly std::pow.
#include <gtest/gtest.h>
#include <cfloat>
#include <cmath>
#include "renderer/sampling.h"

using namespace pl;

namespace {
constexpr double kUlp = 1.2e-7;  // float's relative rounding, 2^-23
}

TEST(PowCosine, WholeExponentsWithinAFloatsRounding) {
    double worst = 0.0;
    for (int n = 0; n <= 4096; n += (n < 256 ? 1 : 17)) {
        for (int i = 1; i <= 4000; ++i) {
            const float c = float(i) / 4000.f;
            const double exact = std::pow(double(c), double(n));
            if (exact < double(FLT_MIN)) continue;  // subnormal or zero: fewer digits
            worst = std::max(worst, std::abs(double(powCosine(c, float(n))) - exact) / exact);
        }
    }
    EXPECT_LE(worst, kUlp);
    EXPECT_EQ(powCosine(0.5f, 0.f), 1.f);
    EXPECT_EQ(powCosine(0.f, 90.f), 0.f);
    EXPECT_EQ(powCosine(1.f, 4096.f), 1.f);
}

TEST(PowCosine, OtherExponentsAreStdPow) {
    for (float n : {0.01f, 0.5f, 89.5f, 4097.f, 1e5f, 3e9f})
        for (float c : {1e-3f, 0.2f, 0.7f, 0.999f, 1.f}) EXPECT_EQ(powCosine(c, n), std::pow(c, n)) << n << " " << c;
}
