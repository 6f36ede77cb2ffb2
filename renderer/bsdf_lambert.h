// Lambertian reflection: fs = rho_d / pi, sampled by cos(theta)/pi.
#pragma once
#include "sampling.h"

namespace pl::lambert {

inline Rgb eval(const Rgb& rho) { return rho * kInvPi; }
inline float pdf(const Vec3& wGenLocal) { return pdfCosineHemisphere(wGenLocal.z); }
inline Vec3 sample(float u1, float u2) { return sampleCosineHemisphere(u1, u2); }

}  // namespace pl::lambert
