// Smooth dielectric: exact unpolarised Fresnel reflectance, Snell refraction.
#pragma once
#include "vecmath.h"

namespace pl::dielectric {

// Fresnel reflectance for light arriving with cosine cosI (> 0) on the side
// of index etaI, passing into index etaT.
inline float fresnel(float cosI, float etaI, float etaT) {
    cosI = std::clamp(cosI, 0.f, 1.f);
    float sinT = etaI / etaT * std::sqrt(std::max(0.f, 1.f - cosI * cosI));
    if (sinT >= 1.f) return 1.f;  // total internal reflection
    float cosT = std::sqrt(std::max(0.f, 1.f - sinT * sinT));
    float rs = (etaI * cosI - etaT * cosT) / (etaI * cosI + etaT * cosT);
    float rp = (etaT * cosI - etaI * cosT) / (etaT * cosI + etaI * cosT);
    return 0.5f * (rs * rs + rp * rp);
}

// Refracted direction of wLocal (pointing away from the surface, z = normal)
// for relative index eta = etaI / etaT; false on total internal reflection.
inline bool refract(const Vec3& w, float eta, Vec3& out) {
    float cosI = w.z;
    float sin2T = eta * eta * std::max(0.f, 1.f - cosI * cosI);
    if (sin2T >= 1.f) return false;
    float cosT = std::sqrt(1.f - sin2T);
    out = Vec3(-eta * w.x, -eta * w.y, cosI > 0.f ? -cosT : cosT);
    return true;
}

}  // namespace pl::dielectric
