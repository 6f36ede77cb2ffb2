// Warping functions from [0,1)^2 and their densities (solid angle or area).
#pragma once
#include "pow_cosine.h"
#include "sin_cos.h"
#include "vecmath.h"

namespace pl {

// Cosine-weighted hemisphere about +z: pdf = cos(theta) / pi.
inline Vec3 sampleCosineHemisphere(float u1, float u2) {
    const SinCos phi = sinCosTurns(u1);  // phi = 2 pi u1
    float r = std::sqrt(u2);
    return {r * phi.cos, r * phi.sin, std::sqrt(std::max(0.f, 1.f - u2))};
}
inline float pdfCosineHemisphere(float cosTheta) { return std::max(cosTheta, 0.f) * kInvPi; }

// Uniform sphere: pdf = 1 / (4 pi).
inline Vec3 sampleUniformSphere(float u1, float u2) {
    float z = 1.f - 2.f * u1;
    float r = std::sqrt(std::max(0.f, 1.f - z * z));
    const SinCos phi = sinCosTurns(u2);  // phi = 2 pi u2
    return {r * phi.cos, r * phi.sin, z};
}

// Uniform spherical cap about +z with 1 - cos(theta) <= oneMinusCosMax:
// pdf = 1 / (2 pi oneMinusCosMax). Parametrised by w = 1 - cos(theta), not by
// cos(theta): near 1 a float cosine has too few digits for a narrow cone (a
// small, distant sphere light). Pass oneMinusCosMax = sin^2 / (1 + cos).
inline Vec3 sampleUniformCap(float u1, float u2, float oneMinusCosMax) {
    float w = u1 * oneMinusCosMax;
    float sinT = std::sqrt(std::max(0.f, w * (2.f - w)));
    const SinCos phi = sinCosTurns(u2);  // phi = 2 pi u2
    return {sinT * phi.cos, sinT * phi.sin, 1.f - w};
}
inline float pdfUniformCap(float oneMinusCosMax) { return 1.f / (2.f * kPi * oneMinusCosMax); }

// Phong lobe cos^n(alpha) about +z: pdf = (n+1)/(2 pi) cos^n(alpha).
inline Vec3 samplePowerCosine(float u1, float u2, float n) {
    const SinCos phi = sinCosTurns(u1);  // phi = 2 pi u1
    float cosA = std::pow(u2, 1.f / (n + 1.f));
    float sinA = std::sqrt(std::max(0.f, 1.f - cosA * cosA));
    return {sinA * phi.cos, sinA * phi.sin, cosA};
}
inline float pdfPowerCosine(float cosA, float n) {
    return cosA <= 0.f ? 0.f : (n + 1.f) * (0.5f * kInvPi) * powCosine(cosA, n);
}

// Uniform point on a triangle (barycentrics b1, b2); pdf = 1 / area.
inline Vec2 sampleUniformTriangle(float u1, float u2) {
    float su = std::sqrt(u1);
    return {1.f - su, u2 * su};
}

// Concentric map to the unit disk; pdf = 1 / pi.
inline Vec2 sampleConcentricDisk(float u1, float u2) {
    float a = 2.f * u1 - 1.f, b = 2.f * u2 - 1.f;
    if (a == 0.f && b == 0.f) return {0.f, 0.f};
    float r, turns;  // phi = 2 pi turns
    if (a * a > b * b) {
        r = a;
        turns = 0.125f * (b / a);
    } else {
        r = b;
        turns = 0.25f - 0.125f * (a / b);
    }
    const SinCos phi = sinCosTurns(turns);
    return {r * phi.cos, r * phi.sin};
}

// Solid angle density at x -> area density at y: p_A = p_w |cos theta_y| / d^2.
inline float pdfWtoA(float pdfW, float dist, float cosThere) { return pdfW * std::abs(cosThere) / (dist * dist); }
inline float pdfAtoW(float pdfA, float dist, float cosThere) { return pdfA * (dist * dist) / std::abs(cosThere); }

}  // namespace pl
