// Phong glossy lobe (docs/notation.md, "Materials"; as in SmallVCM):
//   fs = rho_s (n+2)/(2 pi) cos^n(alpha),
// alpha between the mirrored fixed direction and the generated one;
// sampled by a cos^n lobe about the mirror direction, pdf (n+1)/(2 pi) cos^n(alpha).
// The lobe is symmetric in its two directions, so pdfRev uses the same alpha.
#pragma once
#include "sampling.h"

namespace pl::phong {

inline Vec3 mirrorLocal(const Vec3& w) { return {-w.x, -w.y, w.z}; }

inline float cosAlpha(const Vec3& wFixLocal, const Vec3& wGenLocal) {
    return glm::dot(mirrorLocal(wFixLocal), wGenLocal);
}
inline Rgb eval(const Rgb& rho, float n, float cosA) {
    return cosA <= 0.f ? Rgb(0.f) : rho * ((n + 2.f) * 0.5f * kInvPi * powCosine(cosA, n));
}
inline float pdf(float n, float cosA) { return pdfPowerCosine(cosA, n); }
// eval() and pdf() together, the same numbers from one cos^n.
inline void evalAndPdf(const Rgb& rho, float n, float cosA, Rgb& f, float& p) {
    if (cosA <= 0.f) {
        f = Rgb(0.f);
        p = 0.f;
        return;
    }
    const float cosN = powCosine(cosA, n);
    f = rho * ((n + 2.f) * 0.5f * kInvPi * cosN);
    p = (n + 1.f) * (0.5f * kInvPi) * cosN;
}
inline Vec3 sample(const Vec3& wFixLocal, float n, float u1, float u2) {
    return Frame(mirrorLocal(wFixLocal)).toWorld(samplePowerCosine(u1, u2, n));
}

}  // namespace pl::phong
