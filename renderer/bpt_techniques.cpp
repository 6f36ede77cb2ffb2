// The sampling techniques (s,t) of bidirectional path tracing, one function
// each: what the technique estimates (f/p), its recursive MIS weight, and the
// densities of the whole path under every technique (docs/notation.md,
// "Subpaths and techniques", "Recursive MIS weights"). y = y_{s-1} is the
// last light vertex used, z = z_{t-1} the last eye vertex, k = s + t - 1.
#include <limits>
#include "bpt.h"
#include "bpt_context.h"

namespace pl {

namespace {
constexpr float kInf = std::numeric_limits<float>::infinity();
}

// Before a shadow ray: connection roulette (connection_roulette.h; off: the ray
// is traced, at no cost) with the weight the film will use, if known now (else
// 1, an upper bound), and the ray counters. (inline: only this file calls it.)
inline bool BidirectionalIntegrator::traceShadowRay(TechniqueSample& c, Context& ctx) const {
    if (ctx.roulette) {
        const double w = recursive_ && c.wRecursive >= 0.0 ? c.wRecursive : 1.0;
        if (!roulette_.trace(c, w, *ctx.roulette)) return false;
        if (ctx.observer && c.rouletteQ < 1.f) c.factor(FactorKind::InvRoulette, Rgb(1.f / c.rouletteQ));
    }
    ++ctx.sc.rays;
    ++ctx.sc.shadowRays;
    return true;
}

int BidirectionalIntegrator::shadowRay(TechniqueSample& c, const Vec3& a, const Vec3& na, const Vec3& b, const Vec3& nb,
                                       Context& ctx) const {
    if (ctx.pending) return ctx.pending->shadows().add(scene_, a, na, b, nb);
    c.visible = scene_.visible(a, na, b, nb);
    return -1;
}

// s = 0: the eye subpath z0 .. z_{t-1} hit an emitting surface at z = x0 by itself.
void BidirectionalIntegrator::eyeHitsLight(int t, const Vec3& dir, const PathVertex& prev, Context& ctx) const {
    const int k = t - 1;
    const PathVertex& z = ctx.sc.eye[size_t(t - 1)];
    const Light& L = scene_.lights[size_t(z.light)];
    RadianceQuery q = radiance(L, scene_.bounds(), z.p, dir, prev.p);
    if (isBlack(q.radiance)) return;
    TechniqueSample c;
    c.st = {0, t};
    c.px = ctx.px;
    c.py = ctx.py;
    c.unweighted = z.beta * q.radiance;  // f/p = beta(z_{t-1}) Le
    // x1's density from the light side: the emission direction towards it, in area measure.
    const float pL1 = toArea(q.emissionPdfW / q.emissionPosPdf, z.p, ctx.sc.eye[size_t(k - 1)]);
    weighEyeHit(c, z, q, scene_.lightPickProb(z.light), pL1, prev.p, ctx);
}

// The rest of s = 0, on a surface or at infinity: the recursive weight, the
// densities of the whole path, the combination.
void BidirectionalIntegrator::weighEyeHit(TechniqueSample& c, const PathVertex& z, const RadianceQuery& q, float pick,
                                          double pL1, const Vec3& from, Context& ctx) const {
    const int k = c.st.t - 1;
    LentDensities lent(c.densities, ctx.sc.spareDensities, ctx.needDensities || k < 2);
    const double pDirect = double(pick) * q.directPdfA, pEmit = double(pick) * q.emissionPdfW;
    if (ctx.observer) {  // f/p = Le beta(z_{t-1})
        c.factor(FactorKind::Le, q.radiance);
        c.factor(FactorKind::EyeThroughput, z.beta);
    }
    if (k >= 2) c.wRecursive = ctx.mis.eyeHitsLight(pDirect, pEmit, z);
    if (ctx.needDensities || k < 2) {
        fillEyeHitDensities(c.densities, k, double(pick) * q.emissionPosPdf, pL1, pDirect, ctx);
        c.haveDensities = true;
    }
    c.from = from;
    c.to = z.p;
    c.hasSegment = false;
    combine(c, ctx);
}

// s = 0 at infinity: the eye ray from z_{t-2} left the scene into the
// environment, the vertex z_{t-1} = x0 at infinity.
void BidirectionalIntegrator::eyeHitsEnvironment(int t, const WalkRay& ray, Context& ctx) const {
    const int k = t - 1, env = scene_.environmentLight();
    const PathVertex& prev = ctx.sc.eye[size_t(t - 2)];
    PathVertex& z = ctx.sc.eye.emplace_back();
    z.kind = VertexKind::Light;
    z.infinite = true;
    z.light = env;
    z.n = z.ns = -ray.dir;
    z.p = ray.origin + ray.dir * (2.f * scene_.bounds().radius + glm::length(ray.origin - scene_.bounds().center));
    z.pdfFwd = ray.pdfW;
    ctx.mis.extend(z, prev, ray.cosOut, ray.revW, t == 2 ? lightPaths() : 1.0);
    z.beta = ray.beta;
    const Light& L = scene_.lights[size_t(env)];
    RadianceQuery q = radiance(L, scene_.bounds(), z.p, ray.dir, ray.origin);
    TechniqueSample c;
    c.st = {0, t};
    c.px = ctx.px;
    c.py = ctx.py;
    c.unweighted = z.beta * q.radiance;
    const PathVertex& x1 = ctx.sc.eye[size_t(k - 1)];  // x0 is at infinity: no distance
    const double pL1 = double(q.emissionPdfW / q.emissionPosPdf) * std::abs(glm::dot(x1.n, ray.dir));
    weighEyeHit(c, z, q, scene_.lightPickProb(env), pL1, ray.origin, ctx);
}

// t = 0: the light subpath y0 .. y_{s-2} enters the thin lens at z = x_k.
void BidirectionalIntegrator::lightHitsLens(int s, const WalkRay& ray, float tMax, const Light& light,
                                            Context& ctx) const {
    const float tl = camera_.intersectLens(ray.origin, ray.dir, tMax);
    if (!(tl > 0.f)) return;
    const int k = s - 1;
    const PathVertex& prev = ctx.sc.light[size_t(s - 2)];
    PathVertex z;
    z.kind = VertexKind::Camera;
    z.p = ray.origin + ray.dir * tl;
    z.n = z.ns = camera_.forward();
    const float dl2 = glm::dot(z.p - prev.p, z.p - prev.p);
    z.pdfFwd =
        prev.infinite ? ray.pdfW * std::abs(glm::dot(z.n, ray.dir)) : ray.pdfW * std::abs(glm::dot(z.n, ray.dir)) / dl2;
    const float cosLens = glm::dot(-ray.dir, camera_.forward());
    Vec2 raster;
    if (!(cosLens > 0.f) || !camera_.rasterPosition(z.p, z.p - ray.dir, raster)) return;
    TechniqueSample c;
    LentDensities lent(c.densities, ctx.sc.spareDensities, ctx.needDensities || k < 2);
    c.st = {s, 0};
    c.px = int(raster.x);
    c.py = int(raster.y);
    c.unweighted = ray.beta * (camera_.importance(cosLens) / float(lightPaths()));  // f/p = beta We / N_L
    if (ctx.observer) {
        c.factor(FactorKind::LightThroughput, ray.beta);
        c.factor(FactorKind::We, Rgb(camera_.importance(cosLens)));
        c.factor(FactorKind::InvLightPaths, Rgb(1.f / float(lightPaths())));
    }
    const float g = prev.infinite ? 1.f : toArea(1.f, z.p, prev);
    if (k >= 2) {  // the lens vertex continues the light subpath's recursion
        ctx.mis.extend(z, prev, g, ray.revW, 1.0);
        c.wRecursive = ctx.mis.lightHitsLens(camera_.lensPdfA(), camera_.pdfDirW(cosLens), z);
    }
    if (ctx.needDensities || k < 2) {
        PathDensities& d = c.densities;
        d.pL.resize(size_t(k) + 1);
        d.pE.resize(size_t(k) + 1);
        d.delta.resize(size_t(k) + 1);
        for (int j = 0; j < k; ++j) {
            d.pL[j] = ctx.sc.light[size_t(j)].pdfFwd;
            d.pE[j] = ctx.sc.light[size_t(j)].pdfRev;
            d.delta[j] = ctx.sc.light[size_t(j)].delta;
        }
        d.pL[k] = z.pdfFwd;
        d.pE[k] = camera_.lensPdfA();
        d.delta[k] = 0;
        d.pE[k - 1] = toArea(camera_.pdfDirW(cosLens), z.p, prev);
        if (prev.kind == VertexKind::Light && light.isDelta()) d.pE[k - 1] = 0.0;
        d.pDirect0 = ctx.sc.lightPDirect0;
        d.lightPaths = lightPaths();
        d.lightDirectional = light.isDeltaDirection();
        c.haveDensities = true;
    }
    c.from = prev.p;
    c.to = z.p;
    combine(c, ctx);
}

// s = 1: next-event estimation. A point y0 sampled on a light for z.
void BidirectionalIntegrator::nextEventEstimation(Sampler& rng, int t, Context& ctx) const {
    const PathVertex& z = ctx.sc.eye[size_t(t - 1)];
    const float cz = continuation(z);
    float pick;
    const int li = scene_.pickLight(rng.next(), pick);
    const Light& L = scene_.lights[size_t(li)];
    const Vec2 u = rng.next2D();
    IlluminationSample is = illuminate(L, scene_.bounds(), z.p, u.x, u.y);
    BsdfEval ez = z.bsdf.evaluate(is.dirToLight);
    if (!(is.directPdfW > 0.f) || isBlack(is.radiance) || isBlack(ez.f)) return;
    TechniqueSample c;
    LentDensities lent(c.densities, ctx.sc.spareDensities, ctx.needDensities);
    c.st = {1, t};
    c.px = ctx.px;
    c.py = ctx.py;
    // f/p = beta(z) fs(z) Le cos_z / (pick p_direct,w)
    c.unweighted = z.beta * ez.f * is.radiance * (ez.cosGen / (pick * is.directPdfW));
    const bool finiteL = L.isFinite();
    const float dist2 = finiteL ? is.distance * is.distance : 1.f;
    // Densities of y0 and of z (x1) under each side.
    const double pDirect0 = double(pick) * (finiteL ? is.directPdfW * is.cosAtLight / dist2 : is.directPdfW);
    const double pE0 = L.isDelta() ? 0.0 : double(ez.pdfFwd) * cz * (finiteL ? is.cosAtLight / dist2 : 1.f);
    const double pEmit0 = double(pick) * is.emissionPosPdf;
    const double pL1 = double(is.emissionPdfW / is.emissionPosPdf) * std::abs(glm::dot(z.n, is.dirToLight)) / dist2;
    const double revZ = double(ez.pdfRev) * cz;
    c.wRecursive = ctx.mis.lightSample(pE0, pDirect0, pEmit0, pL1, revZ, z);
    int ray = -1;
    if (traceShadowRay(c, ctx)) {
        if (finiteL)
            ray = shadowRay(c, z.p, z.n, is.position, L.isDelta() ? Vec3(0.f) : is.normal, ctx);
        else
            c.visible = scene_.unoccluded(z.p, z.n, is.dirToLight);
    }
    if (ctx.needDensities) {
        PathDensities& d = c.densities;
        fillDensities(d, 1, t, ctx);
        d.pL[0] = pEmit0;
        d.pE[0] = pE0;
        d.pL[1] = pL1;
        d.pDirect0 = pDirect0;
        d.lightDirectional = L.isDeltaDirection();
        const PathVertex& zp = ctx.sc.eye[size_t(t - 2)];  // z_{t-2} sampled from z's side
        d.pL[2] = (zp.kind == VertexKind::Camera && camera_.isPinhole()) ? 0.0 : toArea(float(revZ), z.p, zp);
        c.haveDensities = true;
    }
    if (ctx.observer) {  // f/p = Le G fs(z) beta(z) / (P_pick p_A(y0)), p_A = p_direct,w cos_y / d^2
        c.from = z.p;
        c.to = is.position;
        c.sampledLight = SampledLight{is.position, is.normal, li, !finiteL, float(pDirect0), float(pE0), is.radiance};
        c.fsEye = ez.f;
        c.G = finiteL ? ez.cosGen * is.cosAtLight / dist2 : ez.cosGen;
        c.factor(FactorKind::Le, is.radiance);
        c.factor(FactorKind::G, Rgb(c.G));
        c.factor(FactorKind::FsEye, ez.f);
        c.factor(FactorKind::EyeThroughput, z.beta);
        c.factor(FactorKind::InvPick, Rgb(1.f / pick));
        c.factor(FactorKind::InvPdfLight, Rgb(1.f / (finiteL ? is.directPdfW * is.cosAtLight / dist2 : is.directPdfW)));
    }
    combine(c, ctx, ray);
}

// s, t >= 2: connect y = y_{s-1} and z = z_{t-1} by a segment.
void BidirectionalIntegrator::connectVertices(int s, int t, Context& ctx) const {
    const PathVertex& y = ctx.sc.light[size_t(s - 1)];
    const PathVertex& z = ctx.sc.eye[size_t(t - 1)];
    if (y.delta || !y.bsdf.valid()) return;
    Vec3 d = y.p - z.p;
    float dist2 = glm::dot(d, d);
    float dist = std::sqrt(dist2);
    Vec3 dir = d / dist;  // z -> y
    BsdfEval ez = z.bsdf.evaluate(dir);
    if (isBlack(ez.f)) return;
    BsdfEval ey = y.bsdf.evaluate(-dir);
    if (isBlack(ey.f)) return;
    const float cy = continuation(y), cz = continuation(z);
    TechniqueSample c;
    LentDensities lent(c.densities, ctx.sc.spareDensities, ctx.needDensities);
    c.st = {s, t};
    c.px = ctx.px;
    c.py = ctx.py;
    const float G = ez.cosGen * ey.cosGen / dist2;
    c.unweighted = y.beta * ey.f * ez.f * z.beta * G;  // f/p = beta(y) fs(y) G fs(z) beta(z)
    const double pEy = double(ez.pdfFwd) * cz * std::abs(glm::dot(y.n, dir)) / dist2;  // y from the eye side
    const double pLz = double(ey.pdfFwd) * cy * std::abs(glm::dot(z.n, dir)) / dist2;  // z from the light side
    const double revY = double(ey.pdfRev) * cy, revZ = double(ez.pdfRev) * cz;
    c.wRecursive = ctx.mis.connection(pEy, revY, y, pLz, revZ, z);
    const int ray = traceShadowRay(c, ctx) ? shadowRay(c, z.p, z.n, y.p, y.n, ctx) : -1;
    if (ctx.needDensities) {
        PathDensities& pd = c.densities;
        fillDensities(pd, s, t, ctx);
        pd.pE[s - 1] = pEy;
        pd.pL[s] = pLz;
        const PathVertex& yp = ctx.sc.light[size_t(s - 2)];
        pd.pE[s - 2] = (yp.kind == VertexKind::Light && scene_.lights[size_t(yp.light)].isDelta())
                           ? 0.0
                           : toArea(float(revY), y.p, yp);
        const PathVertex& zp = ctx.sc.eye[size_t(t - 2)];
        pd.pL[s + 1] = (zp.kind == VertexKind::Camera && camera_.isPinhole()) ? 0.0 : toArea(float(revZ), z.p, zp);
        c.haveDensities = true;
    }
    if (ctx.observer) {  // what the inspector shows of the connection
        c.from = y.p;
        c.to = z.p;
        c.G = G;
        c.fsLight = ey.f;
        c.fsEye = ez.f;
        c.factor(FactorKind::LightThroughput, y.beta);
        c.factor(FactorKind::FsLight, ey.f);
        c.factor(FactorKind::G, Rgb(G));
        c.factor(FactorKind::FsEye, ez.f);
        c.factor(FactorKind::EyeThroughput, z.beta);
    }
    combine(c, ctx, ray);
}

// t = 1: connect y = y_{s-1} to a point z0 sampled on the lens; the sample
// lands on the pixel z0 sees y through (a splat).
void BidirectionalIntegrator::splatToCamera(int s, float u1, float u2, Context& ctx) const {
    const PathVertex& y = ctx.sc.light[size_t(s - 1)];
    if (s >= 2 && (y.delta || !y.bsdf.valid())) return;
    const Light* L0 = s == 1 ? &scene_.lights[size_t(y.light)] : nullptr;
    if (L0 && L0->isDeltaDirection()) return;  // a single direction never meets the lens point
    const Vec3 z0 = camera_.sampleLens(u1, u2);
    Vec3 dirToCam;
    float dist2 = 1.f;
    Vec2 raster;
    if (y.infinite) {
        dirToCam = y.n;  // environment: y0.n is the travel direction
        if (!camera_.rasterPosition(z0, z0 - dirToCam, raster)) return;
    } else {
        if (!camera_.rasterPosition(z0, y.p, raster)) return;
        Vec3 d = z0 - y.p;
        dist2 = glm::dot(d, d);
        dirToCam = d / std::sqrt(dist2);
    }
    const float cosCam = glm::dot(-dirToCam, camera_.forward());
    if (cosCam <= 0.f) return;
    const float pdfDirW = camera_.pdfDirW(cosCam);
    TechniqueSample c;
    // VCM weighs (1,1) from the densities (its merges); BPT by explicitWeightLengthOne.
    const bool densities = ctx.needDensities || (s == 1 && merging_);
    LentDensities lent(c.densities, ctx.sc.spareDensities, densities);
    c.st = {s, 1};
    c.px = std::min(int(raster.x), camera_.width() - 1);
    c.py = std::min(int(raster.y), camera_.height() - 1);
    const float invNL = float(1.0 / lightPaths());
    const bool lens = !camera_.isPinhole();
    double pEy, pLz = 0.0, revY = 0.0;
    if (s == 1) {
        // (1,1): the emitted y0 seen by the camera, f/p = beta(y0) Le cos_y We G / N_L.
        float cosY = 1.f;
        if (L0->isArea()) {
            cosY = glm::dot(y.n, dirToCam);
            if (cosY <= 0.f) return;
        }
        c.unweighted = y.beta * L0->emission * (cosY * pdfDirW / dist2 * invNL);
        pEy = L0->isDelta() ? 0.0 : double(pdfDirW) * cosY / dist2;
        if (lens) pLz = double(emissionPdfTowards(*L0, scene_.bounds(), cosY)) * cosCam / (y.infinite ? 1.f : dist2);
        if (!merging_)  // k = 1 has no recursion to carry: the explicit weight, written out
            c.wRecursive = explicitWeightLengthOne(pEy, y.pdfFwd, camera_.lensPdfA(), pLz, lightPaths(), mis_, plan_);
        c.G = cosY * cosCam / dist2;
    } else {
        BsdfEval ey = y.bsdf.evaluate(dirToCam);
        if (isBlack(ey.f)) return;
        const float cy = continuation(y);
        const float cosY = std::abs(glm::dot(y.n, dirToCam));
        c.unweighted = y.beta * ey.f * (ey.cosGen * pdfDirW / dist2 * invNL);  // beta(y) fs(y) We G / N_L
        pEy = double(pdfDirW) * cosY / dist2;
        pLz = lens ? double(ey.pdfFwd) * cy * cosCam / dist2 : 0.0;
        revY = double(ey.pdfRev) * cy;
        c.wRecursive = ctx.mis.cameraSplat(pEy, revY, y, pLz, camera_.lensPdfA(), lens);
        c.fsLight = ey.f;
        c.G = ey.cosGen * cosCam / dist2;
    }
    if (ctx.observer) {  // what the inspector shows of the splat
        c.from = y.p;
        c.to = z0;
        splatFactors(c, y, L0, pdfDirW / cosCam);
    }
    int ray = -1;
    if (traceShadowRay(c, ctx)) {
        if (y.infinite)
            c.visible = !scene_.occluded(z0, -dirToCam, 0.f, kInf);
        else
            ray = shadowRay(c, y.p, (s == 1 && L0->isDelta()) ? Vec3(0.f) : y.n, z0, Vec3(0.f), ctx);
    }
    // k = 1 always by the definition; the densities of x0 .. x_s.
    PathDensities& d = c.densities;
    if (densities) {
        fillDensities(d, s, 1, ctx);
        d.pE[s - 1] = pEy;
        d.pL[s] = pLz;
        d.pE[s] = camera_.lensPdfA();
        d.delta[s] = 0;
        if (s >= 2) {
            const PathVertex& yp = ctx.sc.light[size_t(s - 2)];
            d.pE[s - 2] = (yp.kind == VertexKind::Light && scene_.lights[size_t(yp.light)].isDelta())
                              ? 0.0
                              : toArea(float(revY), y.p, yp);
        }
        c.haveDensities = true;
    }
    combine(c, ctx, ray);
}

// The factors of a t = 1 splat: f/p = beta(y) [Le or fs(y)] G We / (p_A(z0) N_L),
// where We / p_A(z0) = p_w / cos_z0 (camera.h).
void BidirectionalIntegrator::splatFactors(TechniqueSample& c, const PathVertex& y, const Light* L0,
                                           float weOverLens) const {
    c.factor(FactorKind::LightThroughput, y.beta);
    if (L0)
        c.factor(FactorKind::Le, L0->emission);
    else
        c.factor(FactorKind::FsLight, c.fsLight);
    c.factor(FactorKind::G, Rgb(c.G));
    c.factor(FactorKind::WeOverLens, Rgb(weOverLens));
    c.factor(FactorKind::InvLightPaths, Rgb(float(1.0 / lightPaths())));
}

}  // namespace pl
