// cos^n for the Phong lobe (bsdf_phong.h, sampling.h): a whole n up to 4096
// (SmallVCM's 90) by repeated squaring in double, a dozen products, as exact
// as std::pow (the float nearest cos^n, but for the last bit) and no library
// call; any other n (NaN, negative, fractional, larger) by std::pow.
#pragma once
#include <cmath>

namespace pl {

inline float powCosine(float cosA, float n) {
    if (!(n >= 0.f && n <= 4096.f) || float(int(n)) != n) return std::pow(cosA, n);
    double r = 1.0, x = cosA;  // in double: the squarings' rounding stays far below float's
    for (unsigned e = unsigned(n); e; e >>= 1) {
        if (e & 1u) r *= x;
        if (e > 1u) x *= x;  // no square after the last bit
    }
    return float(r);
}

}  // namespace pl
