#include "bsdf.h"
#include "bsdf_dielectric.h"
#include "bsdf_lambert.h"
#include "bsdf_mirror.h"
#include "bsdf_phong.h"

namespace pl {

namespace {
constexpr float kEpsCos = 1e-6f;
}

Bsdf::Bsdf(const Material& m, const Rgb& diffuseAlbedo, const Vec3& ng, const Vec3& ns, const Vec3& wFix,
           TransportMode mode) {
    init(m, diffuseAlbedo, ng, ns, wFix, mode);
}

void Bsdf::init(const Material& m, const Rgb& diffuseAlbedo, const Vec3& ng, const Vec3& ns, const Vec3& wFix,
                TransportMode mode) {
    ng_ = ng;
    wFix_ = wFix;
    type_ = m.type;
    mode_ = mode;
    Vec3 n = ns;
    if (m.type != MaterialType::Glass && glm::dot(wFix, ng) < 0.f) {
        if (!m.twoSided) return;  // one-sided surface seen from the back: absorbs
        ng_ = -ng;
        n = -ns;
    }
    frame_ = Frame(n);
    wFixLocal_ = frame_.toLocal(wFix);
    if (m.type != MaterialType::Glass && wFixLocal_.z < kEpsCos) return;
    if (m.type == MaterialType::Glass && std::abs(wFixLocal_.z) < kEpsCos) return;

    switch (m.type) {
    case MaterialType::Diffuse: {
        kd_ = diffuseAlbedo;
        ks_ = m.phong;
        exponent_ = m.phongExponent;
        float ad = maxComponent(kd_), as = maxComponent(ks_);
        float total = ad + as;
        if (total <= 0.f) return;  // black: nothing scatters
        pDiffuse_ = ad / total;
        pPhong_ = as / total;
        contProb_ = std::min(1.f, total);
        break;
    }
    case MaterialType::Mirror:
        spec_ = m.specular;
        delta_ = true;
        contProb_ = std::min(1.f, maxComponent(spec_));
        if (contProb_ <= 0.f) return;
        break;
    case MaterialType::Glass:
        spec_ = m.specular;
        ior_ = m.ior;
        delta_ = true;
        contProb_ = std::min(1.f, std::max(maxComponent(spec_), 1e-3f));
        break;
    }
    valid_ = true;
}

// Adjoint shading-normal factor |wFix.ns| |wGen.ng| / (|wFix.ng| |wGen.ns|) on light subpaths.
float Bsdf::shadingCorrection(const Vec3& wGen, float cosGenShading) const {
    if (mode_ == TransportMode::Radiance) return 1.f;
    float num = std::abs(wFixLocal_.z) * std::abs(glm::dot(wGen, ng_));
    float den = std::abs(glm::dot(wFix_, ng_)) * cosGenShading;
    return den > 0.f ? num / den : 0.f;
}

BsdfEval Bsdf::evaluate(const Vec3& wGen) const {
    BsdfEval e;
    if (!valid_ || delta_) return e;
    Vec3 wl = frame_.toLocal(wGen);
    if (wl.z < kEpsCos || glm::dot(wGen, ng_) <= 0.f) return e;  // opaque: reflection only
    e.cosGen = wl.z;
    if (pDiffuse_ > 0.f) {
        e.f += lambert::eval(kd_);
        e.pdfFwd += pDiffuse_ * lambert::pdf(wl);
        e.pdfRev += pDiffuse_ * lambert::pdf(wFixLocal_);
    }
    if (pPhong_ > 0.f) {
        Rgb f;
        float pdf;
        phong::evalAndPdf(ks_, exponent_, phong::cosAlpha(wFixLocal_, wl), f, pdf);
        e.f += f;
        float p = pPhong_ * pdf;
        e.pdfFwd += p;
        e.pdfRev += p;
    }
    e.f *= shadingCorrection(wGen, e.cosGen);
    return e;
}

bool Bsdf::sample(float uLobe, float u1, float u2, BsdfSample& s) const {
    if (!valid_) return false;
    switch (type_) {
    case MaterialType::Diffuse: {
        Vec3 wl = uLobe < pDiffuse_ ? lambert::sample(u1, u2) : phong::sample(wFixLocal_, exponent_, u1, u2);
        s.dir = frame_.toWorld(wl);
        BsdfEval e = evaluate(s.dir);
        if (e.pdfFwd <= 0.f || isBlack(e.f)) return false;
        s.f = e.f;
        s.cosGen = e.cosGen;
        s.pdfFwd = e.pdfFwd;
        s.pdfRev = e.pdfRev;
        s.delta = false;
        return true;
    }
    case MaterialType::Mirror: {
        Vec3 wl = mirror::sample(wFixLocal_);
        s.dir = frame_.toWorld(wl);
        if (glm::dot(s.dir, ng_) <= 0.f) return false;
        s.cosGen = std::abs(wl.z);
        s.f = spec_ / s.cosGen * shadingCorrection(s.dir, s.cosGen);
        s.pdfFwd = s.pdfRev = 1.f;
        s.delta = true;
        return true;
    }
    case MaterialType::Glass: {
        bool entering = wFixLocal_.z > 0.f;
        float etaI = entering ? 1.f : ior_, etaT = entering ? ior_ : 1.f;
        float F = dielectric::fresnel(std::abs(wFixLocal_.z), etaI, etaT);
        Vec3 wl;
        float weight;
        if (uLobe < F) {
            wl = mirror::sample(wFixLocal_);
            s.pdfFwd = s.pdfRev = F;
            weight = F;
        } else {
            if (!dielectric::refract(wFixLocal_, etaI / etaT, wl)) return false;
            s.pdfFwd = s.pdfRev = 1.f - F;
            weight = 1.f - F;
            // Radiance is compressed by (eta_fix/eta_gen)^2 on refraction; importance is not.
            if (mode_ == TransportMode::Radiance) weight *= sqr(etaI / etaT);
        }
        s.dir = frame_.toWorld(wl);
        s.cosGen = std::abs(wl.z);
        if (s.cosGen < kEpsCos) return false;
        s.f = spec_ * (weight / s.cosGen) * shadingCorrection(s.dir, s.cosGen);
        s.delta = true;
        return true;
    }
    }
    return false;
}

}  // namespace pl
