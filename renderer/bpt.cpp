#include "bpt.h"
#include "rng.h"
#include "sampling.h"

namespace pl {

const char* algorithmName(Algorithm a) {
    switch (a) {
    case Algorithm::PT: return "pt";
    case Algorithm::LT: return "lt";
    case Algorithm::BPT: return "bpt";
    }
    return "?";
}

TechniqueMask techniqueMask(const RenderSettings& st) {
    TechniqueMask m = TechniqueMask::parse(st.techniques, st.maxLength);
    for (int k = 1; k <= st.maxLength; ++k)
        for (int s = 0; s <= k + 1; ++s) {
            int t = k + 1 - s;
            bool inAlgo = st.algorithm == Algorithm::BPT || (st.algorithm == Algorithm::PT && s <= 1 && t >= 2) ||
                          (st.algorithm == Algorithm::LT && t <= 1);
            if (!inAlgo) m.set(s, t, false);
        }
    return m;
}

BidirectionalIntegrator::BidirectionalIntegrator(const Scene& scene, const RenderSettings& settings)
    : scene_(scene), camera_(scene.camera), settings_(settings),
      plan_(scene, settings.maxLength, techniqueMask(settings)) {
    mis_.heuristic = settings.heuristic;
    // The recursive weights know three technique sets: all of BPT, PT's and LT's.
    const bool userAll = TechniqueMask::parse(settings.techniques, settings.maxLength).isAll();
    recursive_ = userAll && !settings.explicitMis;
    misTechniques_ = settings.algorithm;
    lightPaths_ = double(camera_.width()) * camera_.height();
}

namespace {

constexpr float kInf = std::numeric_limits<float>::infinity();

// Solid-angle density at `from` towards `to` -> density of `to` (area; solid angle if at infinity).
float toArea(float pdfW, const Vec3& from, const PathVertex& to) {
    if (to.infinite) return pdfW;
    Vec3 d = to.p - from;
    float dist2 = glm::dot(d, d);
    return pdfW * std::abs(glm::dot(to.n, d)) / (dist2 * std::sqrt(dist2));
}

VertexRecord makeRecord(const PathVertex& v, char side, int index) {
    VertexRecord r;
    r.name = std::string(1, side) + std::to_string(index);
    r.p = v.p;
    r.n = v.n;
    r.ns = v.ns;
    r.material = v.material;
    r.light = v.light;
    r.delta = v.delta;
    r.infinite = v.infinite;
    r.kind = v.kind == VertexKind::Light ? "light" : v.kind == VertexKind::Camera ? "camera" : "surface";
    r.pdfFwd = v.pdfFwd;
    r.pdfRev = v.pdfRev;
    r.throughput = v.beta;
    return r;
}

// Recursive update of dVCM / dVC at a new vertex (Georgiev 2012, in area measure).
// g converts a solid-angle density at this vertex into area density at the
// previous one; it is computed exactly as the explicit weights' pdfRev is.
//   dVCM_i = Mis(m_i / p_i)                                 (0 after a specular vertex)
//   dVC_i  = Mis(g_i / p_i) (dVCM_{i-1} + dVC_{i-1} Mis(prev_rev))   (no dVCM_{i-1} after specular)
// p_i: this vertex's forward area density, g_i: |cos| at the previous vertex / d^2
// (1 at infinity), prev_rev: the previous vertex's reverse solid-angle density.
void misUpdate(const MisConfig& mis, PathVertex& v, const PathVertex& prev, float g, float prevRevW, double m) {
    if (prev.delta) {
        v.dVCM = 0.0;
        v.dVC = mis.mis(double(g) / v.pdfFwd) * prev.dVC * mis.mis(prevRevW);
    } else {
        v.dVCM = mis.mis(m / v.pdfFwd);
        v.dVC = mis.mis(double(g) / v.pdfFwd) * (prev.dVCM + prev.dVC * mis.mis(prevRevW));
    }
}

// s = 0: the eye subpath z0 .. zk found a light at x0 = zk by itself. The full
// path's densities come from the eye vertices, except x0's and x1's light-side
// ones: pL0 (emission position) and pL1 (emission direction towards x1, as a
// density of x1). A pinhole cannot be hit from the light side.
void fillEyeHitDensities(PathDensities& d, const std::vector<PathVertex>& eye, int k, double pL0, double pL1,
                         double pDirect0, bool pinhole, double lightPaths) {
    d.pL.resize(k + 1);
    d.pE.resize(k + 1);
    d.delta.resize(k + 1);
    for (int j = 0; j <= k; ++j) {
        const PathVertex& z = eye[k - j];
        d.pE[j] = z.pdfFwd;
        d.pL[j] = z.pdfRev;
        d.delta[j] = z.delta;
    }
    d.delta[0] = 0;
    d.pL[0] = pL0;
    d.pL[1] = (eye[k - 1].kind == VertexKind::Camera && pinhole) ? 0.0 : pL1;
    d.pDirect0 = pDirect0;
    d.lightPaths = lightPaths;
}

bool finiteRgb(const Rgb& c) { return std::isfinite(c.x) && std::isfinite(c.y) && std::isfinite(c.z); }

}  // namespace

// Everything one technique sample needs to be weighted, recorded and added.
struct BidirectionalIntegrator::Connection {
    Technique st;
    int px = -1, py = -1;
    Rgb unweighted{0.f};
    double wRecursive = -1.0;  // < 0: not available
    PathDensities dens;
    bool haveDens = false;
    bool visible = true;
    TechniqueRecord* rec = nullptr;
};

void BidirectionalIntegrator::finish(Connection& c, ContributionSink& sink, PathRecord* rec) const {
    double w;
    double wExplicit = -1.0;
    if (c.haveDens) wExplicit = explicitWeight(c.dens, c.st.s, mis_, plan_);
    if (c.wRecursive >= 0.0 && recursive_) w = c.wRecursive;
    else w = wExplicit;
    if (!c.visible) w = 0.0;
    Contribution out;
    out.st = c.st;
    out.slot = plan_.slot(c.st.s, c.st.t);
    out.x = c.px;
    out.y = c.py;
    out.unweighted = c.visible ? c.unweighted : Rgb(0.f);
    out.weight = float(w);
    out.weighted = out.unweighted * float(w);
    out.splat = c.st.t <= 1;
    if (c.visible && !isBlack(out.unweighted)) sink.add(out);
    if (c.rec) {
        TechniqueRecord& r = *c.rec;
        r.evaluated = true;
        r.visible = c.visible;
        r.unweighted = c.unweighted;
        r.weight = w;
        r.weightRecursive = c.wRecursive;
        r.weightExplicit = wExplicit;
        r.weighted = out.weighted;
        r.pixelX = c.px;
        r.pixelY = c.py;
        if (c.haveDens) {
            r.pdfs = techniqueDensities(c.dens);
            r.pL = c.dens.pL;
            r.pE = c.dens.pE;
            r.densities = c.dens;
        }
        if (rec && c.st.t >= 2 && c.visible) rec->pixelSum += out.weighted;
    }
}

void BidirectionalIntegrator::sample(int px, int py, uint64_t sampleIndex, ContributionSink& sink, Scratch& sc,
                                     PathRecord* rec) const {
    const uint64_t pixel = uint64_t(py) * camera_.width() + px;
    CounterRng lightRng(settings_.seed, pixel, sampleIndex, Stream::Light);
    CounterRng eyeRng(settings_.seed, pixel, sampleIndex, Stream::Eye);
    CounterRng connRng(settings_.seed, pixel, sampleIndex, Stream::Connect);
    if (rec) {
        *rec = PathRecord{};
        rec->pixelX = px;
        rec->pixelY = py;
        rec->sampleIndex = sampleIndex;
        rec->techniques.reserve(size_t(plan_.maxLength() + 2) * (plan_.maxLength() + 3));
    }
    traceLight(lightRng, sc, sink, rec);
    traceEye(eyeRng, px, py, sc, sink, rec);
    connect(connRng, px, py, sc, sink, rec);
    if (rec) {
        for (size_t i = 0; i < sc.light.size(); ++i) rec->light.push_back(makeRecord(sc.light[i], 'y', int(i)));
        for (size_t i = 0; i < sc.eye.size(); ++i) rec->eye.push_back(makeRecord(sc.eye[i], 'z', int(i)));
    }
}

// ---------------------------------------------------------------------------
// Light subpath y0 y1 ... (and technique t = 0 when a thin lens is hit)
void BidirectionalIntegrator::traceLight(CounterRng& rng, Scratch& sc, ContributionSink& sink, PathRecord* rec) const {
    sc.light.clear();
    const int nL = plan_.maxLightVertices();
    sc.light.reserve(size_t(nL) + 1);  // references to earlier vertices stay valid
    if (nL == 0) return;
    float pick;
    int li = scene_.pickLight(rng.next(), pick);
    const Light& light = scene_.lights[li];
    float u1 = rng.next(), u2 = rng.next(), u3 = rng.next(), u4 = rng.next();
    EmissionSample e = emit(light, scene_.bounds(), u1, u2, u3, u4);
    if (!(e.emissionPdfW > 0.f)) return;

    PathVertex y0;
    y0.kind = VertexKind::Light;
    y0.p = e.position;
    y0.n = y0.ns = e.normal;
    y0.light = li;
    y0.infinite = !light.isFinite();
    y0.pdfFwd = pick * e.emissionPosPdf;
    y0.beta = Rgb(1.f / y0.pdfFwd);  // Le is applied by the technique that uses y0
    sc.light.push_back(y0);

    Rgb beta = e.energy / (pick * e.emissionPdfW);
    Vec3 dir = e.direction;
    Vec3 origin = e.position;
    Vec3 originN = light.isArea() ? e.normal : Vec3(0.f);  // the surface the ray leaves (0: none)
    float tMin = light.isArea() ? scene_.rayEpsilon(origin) : 0.f;
    float prevPdfW = e.emissionPdfW / e.emissionPosPdf;  // direction (or disk) density
    float prevRevW = 0.f;
    const bool lens = !camera_.isPinhole();

    for (int i = 1; i < nL; ++i) {  // y_i (or the lens, for t = 0) would be the (i+1)-th light vertex
        Hit hit;
        ++sc.rays;
        bool found = scene_.intersect(origin, originN, dir, tMin, kInf, hit);
        const PathVertex& prev = sc.light[i - 1];
        // t = 0: the light subpath enters the lens (technique s = i + 1, k = i).
        if (lens && i <= plan_.maxLength() && plan_.active(i + 1, 0)) {
            float tl = camera_.intersectLens(origin, dir, found ? hit.t : kInf);
            if (tl > 0.f) {
                PathVertex z;
                z.kind = VertexKind::Camera;
                z.p = origin + dir * tl;
                z.n = z.ns = camera_.forward();
                const float dl2 = glm::dot(z.p - prev.p, z.p - prev.p);
                z.pdfFwd = prev.infinite ? prevPdfW * std::abs(glm::dot(z.n, dir))
                                         : prevPdfW * std::abs(glm::dot(z.n, dir)) / dl2;
                float cosLens = glm::dot(-dir, camera_.forward());
                Vec2 raster;
                if (cosLens > 0.f && camera_.rasterPosition(z.p, z.p - dir, raster)) {
                    Connection c;
                    c.st = {i + 1, 0};
                    c.px = int(raster.x);
                    c.py = int(raster.y);
                    c.unweighted = beta * (camera_.importance(cosLens) / float(lightPaths_));
                    const float g = prev.infinite ? 1.f : toArea(1.f, z.p, prev);
                    if (i >= 2) {  // recursive weight (the lens vertex as y_{s-1})
                        misUpdate(mis_, z, prev, g, prevRevW, 1.0);
                        double revLens = camera_.pdfDirW(cosLens);
                        const double far = misTechniques_ == Algorithm::BPT ? 1.0 : 0.0;  // LT: only (s-1, 1)
                        double wl = mis_.mis(camera_.lensPdfA()) *
                                    (z.dVCM + far * z.dVC * mis_.mis(revLens) / mis_.mis(lightPaths_));
                        c.wRecursive = 1.0 / (1.0 + wl);
                    }
                    if (!recursive_ || rec || i < 2) {
                        PathDensities& d = c.dens;
                        const int k = i;
                        d.pL.resize(k + 1);
                        d.pE.resize(k + 1);
                        d.delta.resize(k + 1);
                        for (int j = 0; j < k; ++j) {
                            d.pL[j] = sc.light[j].pdfFwd;
                            d.pE[j] = sc.light[j].pdfRev;
                            d.delta[j] = sc.light[j].delta;
                        }
                        d.pL[k] = z.pdfFwd;
                        d.pE[k] = camera_.lensPdfA();
                        d.delta[k] = 0;
                        d.pE[k - 1] = toArea(camera_.pdfDirW(cosLens), z.p, prev);
                        if (prev.kind == VertexKind::Light && light.isDelta()) d.pE[k - 1] = 0.0;
                        d.pDirect0 = sc.lightPDirect0;
                        d.lightPaths = lightPaths_;
                        d.lightDirectional = light.type == LightType::Directional;
                        c.haveDens = true;
                    }
                    if (rec) {
                        rec->techniques.push_back({});
                        c.rec = &rec->techniques.back();
                        c.rec->st = c.st;
                        c.rec->from = prev.p;
                        c.rec->to = z.p;
                        c.rec->hasSegment = true;
                    }
                    finish(c, sink, rec);
                }
            }
        }
        if (!found) break;

        PathVertex v;
        v.p = hit.p;
        v.n = hit.ng;
        v.ns = hit.ns;
        v.material = hit.material;
        v.light = hit.light;
        v.uv = hit.uv;
        v.beta = beta;
        const float cosHere = std::abs(glm::dot(hit.ng, dir));
        // Distance between the vertices themselves, not from the offset ray origin.
        const float dist2 = prev.infinite ? 1.f : glm::dot(hit.p - prev.p, hit.p - prev.p);
        v.pdfFwd = prev.infinite ? prevPdfW * cosHere : prevPdfW * cosHere / dist2;
        if (!(v.pdfFwd > 0.f)) break;
        if (i == 1) {
            // y0's density under direct sampling from y1 (s = 1 would have sampled it so).
            sc.lightPDirect0 = double(pick) * directPdfA(light, y0.p, v.p);
            v.dVCM = mis_.mis(sc.lightPDirect0 / (double(y0.pdfFwd) * v.pdfFwd));
            const float g = light.isFinite() ? toArea(1.f, v.p, y0) : 1.f;
            v.dVC = light.isDelta() ? 0.0 : mis_.mis(double(g) / (double(v.pdfFwd) * y0.pdfFwd));
        } else {
            misUpdate(mis_, v, prev, toArea(1.f, v.p, prev), prevRevW, 1.0);
        }
        const Material& mat = scene_.materials[hit.material];
        v.bsdf = Bsdf(mat, scene_.diffuseAlbedo(mat, hit.uv), hit.ng, hit.ns, -dir, TransportMode::Importance);
        v.delta = v.bsdf.isDelta();
        sc.light.push_back(v);
        if (!v.bsdf.valid() || i + 2 > nL) break;  // y_{i+1} would be the (i+2)-th light vertex
        BsdfSample bs;
        float uL = rng.next(), ua = rng.next(), ub = rng.next();
        if (!v.bsdf.sample(uL, ua, ub, bs)) break;
        float cont = settings_.russianRoulette ? v.bsdf.continuationProb() : 1.f;
        if (settings_.russianRoulette && rng.next() >= cont) break;
        bs.pdfFwd *= cont;
        bs.pdfRev *= cont;
        beta *= bs.f * (bs.cosGen / bs.pdfFwd);
        if (!finiteRgb(beta) || isBlack(beta)) break;
        // The previous vertex's reverse density: sampled from y_i towards y_{i-1}.
        PathVertex& p = sc.light[i - 1];
        p.pdfRev = (p.kind == VertexKind::Light && light.isDelta()) ? 0.f : toArea(bs.pdfRev, v.p, p);
        prevPdfW = bs.pdfFwd;
        prevRevW = bs.pdfRev;
        origin = v.p;
        originN = v.n;
        tMin = scene_.rayEpsilon(v.p);
        dir = bs.dir;
    }
}

// ---------------------------------------------------------------------------
// Eye subpath z0 z1 ... (and technique s = 0 when it hits a light)
void BidirectionalIntegrator::traceEye(CounterRng& rng, int px, int py, Scratch& sc, ContributionSink& sink,
                                       PathRecord* rec) const {
    sc.eye.clear();
    const int nE = plan_.maxEyeVertices();
    sc.eye.reserve(size_t(nE) + 1);  // references to earlier vertices stay valid
    if (nE == 0) return;
    float rx = px + rng.next(), ry = py + rng.next();
    float ul1 = rng.next(), ul2 = rng.next();
    CameraRay cr = camera_.generateRay(rx, ry, ul1, ul2);
    PathVertex z0;
    z0.kind = VertexKind::Camera;
    z0.p = cr.lensPoint;
    z0.n = z0.ns = camera_.forward();
    z0.pdfFwd = camera_.lensPdfA();
    z0.beta = Rgb(1.f);
    // dVCM of z0 stands for technique t = 0 (possible with a thin lens; N_L light paths).
    z0.dVCM = camera_.isPinhole() ? 0.0 : mis_.mis(lightPaths_ / camera_.lensPdfA());
    z0.dVC = 0.0;
    sc.eye.push_back(z0);
    if (nE < 2) return;

    Rgb beta(1.f);
    Vec3 origin = cr.lensPoint, dir = cr.dir;
    Vec3 originN(0.f);  // the surface the ray leaves (0: the camera)
    float tMin = 0.f;
    float prevPdfW = cr.pdfDirW, prevRevW = 0.f, prevCos = cr.cosAtCamera;

    for (int i = 1;; ++i) {
        Hit hit;
        ++sc.rays;
        bool found = scene_.intersect(origin, originN, dir, tMin, kInf, hit);
        const PathVertex& prev = sc.eye[i - 1];
        const int k = i;  // s = 0 technique (0, i + 1) has length i
        if (!found) {
            int env = scene_.environmentLight();
            if (env >= 0 && k <= plan_.maxLength() && plan_.active(0, i + 1)) {
                PathVertex v;  // the environment "vertex" at infinity
                v.kind = VertexKind::Light;
                v.infinite = true;
                v.light = env;
                v.n = v.ns = -dir;
                v.p = origin + dir * (2.f * scene_.bounds().radius + glm::length(origin - scene_.bounds().center));
                v.pdfFwd = prevPdfW;
                misUpdate(mis_, v, prev, prevCos, prevRevW, i == 1 ? lightPaths_ : 1.0);
                v.beta = beta;
                sc.eye.push_back(v);
                const Light& L = scene_.lights[env];
                RadianceQuery q = radiance(L, scene_.bounds(), v.p, dir, origin);
                Connection c;
                c.st = {0, i + 1};
                c.px = px;
                c.py = py;
                c.unweighted = beta * q.radiance;
                float pick = scene_.lightPickProb(env);
                double pDirect = double(pick) * q.directPdfA, pEmit = double(pick) * q.emissionPdfW;
                if (k >= 2) {  // PT: only (1, t-1) competes
                    const double far = misTechniques_ == Algorithm::BPT ? 1.0 : 0.0;
                    c.wRecursive = 1.0 / (1.0 + mis_.mis(pDirect) * v.dVCM + far * mis_.mis(pEmit) * v.dVC);
                }
                if (!recursive_ || rec || k < 2) {
                    const PathVertex& x1 = sc.eye[k - 1];  // x0 is at infinity: no distance
                    fillEyeHitDensities(c.dens, sc.eye, k, double(pick) * q.emissionPosPdf,
                                        double(q.emissionPdfW / q.emissionPosPdf) * std::abs(glm::dot(x1.n, dir)),
                                        pDirect, camera_.isPinhole(), lightPaths_);
                    c.haveDens = true;
                }
                if (rec) {
                    rec->techniques.push_back({});
                    c.rec = &rec->techniques.back();
                    c.rec->st = c.st;
                    c.rec->from = origin;
                    c.rec->to = v.p;
                    c.rec->hasSegment = false;
                }
                finish(c, sink, rec);
            }
            break;
        }

        PathVertex v;
        v.p = hit.p;
        v.n = hit.ng;
        v.ns = hit.ns;
        v.material = hit.material;
        v.light = hit.light;
        v.uv = hit.uv;
        v.beta = beta;
        const float dist2 = glm::dot(hit.p - prev.p, hit.p - prev.p);
        v.pdfFwd = prevPdfW * std::abs(glm::dot(hit.ng, dir)) / dist2;
        if (!(v.pdfFwd > 0.f)) break;
        misUpdate(mis_, v, prev, toArea(1.f, v.p, prev), prevRevW, i == 1 ? lightPaths_ : 1.0);
        const Material& mat = scene_.materials[hit.material];
        v.bsdf = Bsdf(mat, scene_.diffuseAlbedo(mat, hit.uv), hit.ng, hit.ns, -dir, TransportMode::Radiance);
        v.delta = v.bsdf.isDelta();
        sc.eye.push_back(v);

        // s = 0: the eye subpath found a light by itself.
        if (hit.light >= 0 && k <= plan_.maxLength() && plan_.active(0, i + 1)) {
            const Light& L = scene_.lights[hit.light];
            RadianceQuery q = radiance(L, scene_.bounds(), hit.p, dir, prev.p);
            if (!isBlack(q.radiance)) {
                Connection c;
                c.st = {0, i + 1};
                c.px = px;
                c.py = py;
                c.unweighted = beta * q.radiance;
                float pick = scene_.lightPickProb(hit.light);
                double pDirect = double(pick) * q.directPdfA, pEmit = double(pick) * q.emissionPdfW;
                if (k >= 2) {  // PT: only (1, t-1) competes
                    const double far = misTechniques_ == Algorithm::BPT ? 1.0 : 0.0;
                    c.wRecursive = 1.0 / (1.0 + mis_.mis(pDirect) * v.dVCM + far * mis_.mis(pEmit) * v.dVC);
                }
                if (!recursive_ || rec || k < 2) {
                    fillEyeHitDensities(c.dens, sc.eye, k, double(pick) * q.emissionPosPdf,
                                        double(toArea(q.emissionPdfW / q.emissionPosPdf, hit.p, sc.eye[k - 1])),
                                        pDirect, camera_.isPinhole(), lightPaths_);
                    c.haveDens = true;
                }
                if (rec) {
                    rec->techniques.push_back({});
                    c.rec = &rec->techniques.back();
                    c.rec->st = c.st;
                    c.rec->from = prev.p;
                    c.rec->to = hit.p;
                    c.rec->hasSegment = false;
                }
                finish(c, sink, rec);
            }
        }
        if (!v.bsdf.valid() || i + 1 >= nE) break;
        BsdfSample bs;
        float uL = rng.next(), ua = rng.next(), ub = rng.next();
        if (!v.bsdf.sample(uL, ua, ub, bs)) break;
        float cont = settings_.russianRoulette ? v.bsdf.continuationProb() : 1.f;
        if (settings_.russianRoulette && rng.next() >= cont) break;
        bs.pdfFwd *= cont;
        bs.pdfRev *= cont;
        beta *= bs.f * (bs.cosGen / bs.pdfFwd);
        if (!finiteRgb(beta) || isBlack(beta)) break;
        PathVertex& p = sc.eye[i - 1];
        p.pdfRev = (p.kind == VertexKind::Camera && camera_.isPinhole()) ? 0.f : toArea(bs.pdfRev, v.p, p);
        prevPdfW = bs.pdfFwd;
        prevRevW = bs.pdfRev;
        prevCos = std::abs(glm::dot(hit.ng, bs.dir));
        origin = v.p;
        originN = v.n;
        tMin = scene_.rayEpsilon(v.p);
        dir = bs.dir;
    }
}

// ---------------------------------------------------------------------------
// Connections: s = 1 (next-event estimation), s >= 2 with t >= 2, and t = 1
// (light vertices splatted to the camera).
void BidirectionalIntegrator::connect(CounterRng& rng, int px, int py, Scratch& sc, ContributionSink& sink,
                                      PathRecord* rec) const {
    const int K = plan_.maxLength();
    const bool needDens = !recursive_ || rec != nullptr;
    const int nL = int(sc.light.size()), nE = int(sc.eye.size());
    const bool lens = !camera_.isPinhole();

    auto beginRecord = [&](Connection& c, const Vec3& a, const Vec3& b) {
        if (!rec) return;
        rec->techniques.push_back({});
        c.rec = &rec->techniques.back();
        c.rec->st = c.st;
        c.rec->from = a;
        c.rec->to = b;
        c.rec->hasSegment = true;
    };
    // Fills pL/pE of x0..xk from the two subpaths (x_i = y_i, i < s; x_i = z_{k-i}, i >= s).
    auto fillDensities = [&](PathDensities& d, int s, int t) {
        const int k = s + t - 1;
        d.pL.resize(k + 1);
        d.pE.resize(k + 1);
        d.delta.resize(k + 1);
        for (int i = 0; i < s && i < nL; ++i) {  // (s = 1 fills y0 from its own light sample)
            d.pL[i] = sc.light[i].pdfFwd;
            d.pE[i] = sc.light[i].pdfRev;
            d.delta[i] = sc.light[i].delta;
        }
        for (int i = s; i <= k; ++i) {
            const PathVertex& z = sc.eye[k - i];
            d.pE[i] = z.pdfFwd;
            d.pL[i] = z.pdfRev;
            d.delta[i] = z.delta;
        }
        d.delta[0] = 0;
        d.pDirect0 = sc.lightPDirect0;
        d.lightPaths = lightPaths_;
        if (nL > 0) d.lightDirectional = scene_.lights[sc.light[0].light].type == LightType::Directional;
    };
    auto cont = [&](const PathVertex& v) { return settings_.russianRoulette ? v.bsdf.continuationProb() : 1.f; };

    // Eye vertices z_{t-1}, t >= 2.
    for (int t = 2; t <= nE; ++t) {
        const PathVertex& z = sc.eye[t - 1];
        if (z.kind != VertexKind::Surface || z.delta || !z.bsdf.valid()) continue;
        const float cz = cont(z);

        // s = 1: sample a point on a light for z (next-event estimation).
        if (t <= K && plan_.active(1, t)) {
            float pick;
            int li = scene_.pickLight(rng.next(), pick);
            const Light& L = scene_.lights[li];
            float u1 = rng.next(), u2 = rng.next();
            IlluminationSample is = illuminate(L, scene_.bounds(), z.p, u1, u2);
            BsdfEval ez = z.bsdf.evaluate(is.dirToLight);
            if (is.directPdfW > 0.f && !isBlack(is.radiance) && !isBlack(ez.f)) {
                Connection c;
                c.st = {1, t};
                c.px = px;
                c.py = py;
                c.unweighted = z.beta * ez.f * is.radiance * (ez.cosGen / (pick * is.directPdfW));
                const bool finiteL = L.isFinite();
                const float dist2 = finiteL ? is.distance * is.distance : 1.f;
                // Densities of y0 and of z (x1) under each side.
                const double pDirect0 = double(pick) * (finiteL ? is.directPdfW * is.cosAtLight / dist2 : is.directPdfW);
                const double pE0 = L.isDelta() ? 0.0 : double(ez.pdfFwd) * cz * (finiteL ? is.cosAtLight / dist2 : 1.f);
                const double pEmit0 = double(pick) * is.emissionPosPdf;
                const double pL1 = double(is.emissionPdfW / is.emissionPosPdf) * std::abs(glm::dot(z.n, is.dirToLight)) /
                                   dist2;
                const double revZ = double(ez.pdfRev) * cz;
                double wLight = mis_.mis(pE0 / pDirect0);
                double wCamera = misTechniques_ != Algorithm::BPT  // PT: no technique with s >= 2
                                     ? 0.0 : mis_.mis(pEmit0 * pL1 / pDirect0) * (z.dVCM + z.dVC * mis_.mis(revZ));
                c.wRecursive = 1.0 / (wLight + 1.0 + wCamera);
                // The light's emission normal at y0 (point lights: towards z).
                Vec3 nl = L.type == LightType::Triangle ? L.normal
                          : L.type == LightType::Sphere ? (is.position - L.center) * ((L.inward ? -1.f : 1.f) / L.radius)
                                                        : -is.dirToLight;
                if (finiteL) {
                    c.visible = scene_.visible(z.p, z.n, is.position, L.isDelta() ? Vec3(0.f) : nl);
                } else {
                    c.visible = scene_.unoccluded(z.p, z.n, is.dirToLight);
                }
                ++sc.rays;
                if (needDens) {
                    PathDensities& d = c.dens;
                    fillDensities(d, 1, t);
                    d.pL[0] = pEmit0;
                    d.pE[0] = pE0;
                    d.pL[1] = pL1;
                    d.pDirect0 = pDirect0;
                    d.lightDirectional = L.type == LightType::Directional;
                    const PathVertex& zp = sc.eye[t - 2];  // z_{t-2} sampled from z's side
                    d.pL[2] = (zp.kind == VertexKind::Camera && camera_.isPinhole()) ? 0.0 : toArea(float(revZ), z.p, zp);
                    c.haveDens = true;
                }
                beginRecord(c, z.p, is.position);
                if (c.rec) {
                    PathVertex yl;
                    yl.kind = VertexKind::Light;
                    yl.p = is.position;
                    yl.n = yl.ns = finiteL ? nl : -is.dirToLight;
                    yl.light = li;
                    yl.infinite = !finiteL;
                    yl.pdfFwd = float(pDirect0);
                    yl.pdfRev = float(pE0);
                    yl.beta = is.radiance;
                    c.rec->sampledLight = makeRecord(yl, 'y', 0);
                    c.rec->hasSampledLight = true;
                    c.rec->fsEye = ez.f;
                    c.rec->G = finiteL ? ez.cosGen * is.cosAtLight / dist2 : ez.cosGen;
                }
                finish(c, sink, rec);
            }
        }

        // s >= 2: connect y_{s-1} and z_{t-1}.
        for (int s = 2; s <= nL && s + t - 1 <= K; ++s) {
            const PathVertex& y = sc.light[s - 1];
            if (y.delta || !y.bsdf.valid() || !plan_.active(s, t)) continue;
            Vec3 d = y.p - z.p;
            float dist2 = glm::dot(d, d);
            float dist = std::sqrt(dist2);
            Vec3 dir = d / dist;  // z -> y
            BsdfEval ez = z.bsdf.evaluate(dir);
            if (isBlack(ez.f)) continue;
            BsdfEval ey = y.bsdf.evaluate(-dir);
            if (isBlack(ey.f)) continue;
            const float cy = cont(y);
            Connection c;
            c.st = {s, t};
            c.px = px;
            c.py = py;
            const float G = ez.cosGen * ey.cosGen / dist2;
            c.unweighted = y.beta * ey.f * ez.f * z.beta * G;
            const double pEy = double(ez.pdfFwd) * cz * std::abs(glm::dot(y.n, dir)) / dist2;  // y from the eye side
            const double pLz = double(ey.pdfFwd) * cy * std::abs(glm::dot(z.n, dir)) / dist2;  // z from the light side
            const double revY = double(ey.pdfRev) * cy, revZ = double(ez.pdfRev) * cz;
            double wLight = mis_.mis(pEy) * (y.dVCM + y.dVC * mis_.mis(revY));
            double wCamera = mis_.mis(pLz) * (z.dVCM + z.dVC * mis_.mis(revZ));
            c.wRecursive = 1.0 / (wLight + 1.0 + wCamera);
            c.visible = scene_.visible(z.p, z.n, y.p, y.n);
            ++sc.rays;
            if (needDens) {
                PathDensities& pd = c.dens;
                fillDensities(pd, s, t);
                pd.pE[s - 1] = pEy;
                pd.pL[s] = pLz;
                const PathVertex& yp = sc.light[s - 2];
                pd.pE[s - 2] = (yp.kind == VertexKind::Light && scene_.lights[yp.light].isDelta())
                                   ? 0.0 : toArea(float(revY), y.p, yp);
                const PathVertex& zp = sc.eye[t - 2];
                pd.pL[s + 1] = (zp.kind == VertexKind::Camera && camera_.isPinhole()) ? 0.0 : toArea(float(revZ), z.p, zp);
                c.haveDens = true;
            }
            beginRecord(c, y.p, z.p);
            if (c.rec) {
                c.rec->G = G;
                c.rec->fsLight = ey.f;
                c.rec->fsEye = ez.f;
            }
            finish(c, sink, rec);
        }
    }

    // t = 1: connect light vertices y_{s-1} to a point on the lens (a splat).
    for (int s = 1; s <= nL && s <= K; ++s) {
        if (!plan_.active(s, 1)) continue;
        const PathVertex& y = sc.light[s - 1];
        const float ul1 = rng.next(), ul2 = rng.next();
        if (s >= 2 && (y.delta || !y.bsdf.valid())) continue;
        const Light* L0 = s == 1 ? &scene_.lights[y.light] : nullptr;
        if (L0 && L0->type == LightType::Directional) continue;
        Vec3 z0 = camera_.sampleLens(ul1, ul2);
        Vec3 dirToCam;
        float dist2 = 1.f;
        Vec2 raster;
        if (y.infinite) {
            dirToCam = y.n;  // environment: y0.n is the travel direction
            if (!camera_.rasterPosition(z0, z0 - dirToCam, raster)) continue;
        } else {
            if (!camera_.rasterPosition(z0, y.p, raster)) continue;
            Vec3 d = z0 - y.p;
            dist2 = glm::dot(d, d);
            dirToCam = d / std::sqrt(dist2);
        }
        const float cosCam = glm::dot(-dirToCam, camera_.forward());
        if (cosCam <= 0.f) continue;
        const float pdfDirW = camera_.pdfDirW(cosCam);
        Connection c;
        c.st = {s, 1};
        c.px = std::min(int(raster.x), camera_.width() - 1);
        c.py = std::min(int(raster.y), camera_.height() - 1);
        const float invNL = float(1.0 / lightPaths_);
        double pEy, pLz = 0.0, revY = 0.0;
        float cosY = 1.f;
        if (s == 1) {
            // (1,1): the emitted y0 seen by the camera.
            Rgb Le = L0->emission;
            if (L0->type == LightType::Triangle || L0->type == LightType::Sphere) {
                cosY = glm::dot(y.n, dirToCam);
                if (cosY <= 0.f) continue;
            }
            c.unweighted = y.beta * Le * (cosY * pdfDirW / dist2 * invNL);
            pEy = L0->isDelta() ? 0.0 : double(pdfDirW) * cosY / dist2;
            if (lens) {  // the emission density towards the lens point
                float pdirW = L0->type == LightType::Point ? 1.f / (4.f * kPi) : cosY * kInvPi;
                if (y.infinite) pdirW = 1.f / (kPi * scene_.bounds().radius * scene_.bounds().radius);
                pLz = double(pdirW) * cosCam / (y.infinite ? 1.f : dist2);
            }
            c.haveDens = true;  // k = 1: always by the definition
        } else {
            BsdfEval ey = y.bsdf.evaluate(dirToCam);
            if (isBlack(ey.f)) continue;
            const float cy = cont(y);
            cosY = std::abs(glm::dot(y.n, dirToCam));
            c.unweighted = y.beta * ey.f * (ey.cosGen * pdfDirW / dist2 * invNL);
            pEy = double(pdfDirW) * cosY / dist2;
            pLz = lens ? double(ey.pdfFwd) * cy * cosCam / dist2 : 0.0;
            revY = double(ey.pdfRev) * cy;
            double wLight = misTechniques_ != Algorithm::BPT  // LT: no technique with t >= 2
                                ? 0.0 : mis_.mis(pEy / lightPaths_) * (y.dVCM + y.dVC * mis_.mis(revY));
            double wCamera = lens ? mis_.mis(pLz / camera_.lensPdfA()) : 0.0;
            c.wRecursive = 1.0 / (wLight + 1.0 + wCamera);
            if (rec) {
                beginRecord(c, y.p, z0);
                c.rec->fsLight = ey.f;
                c.rec->G = ey.cosGen * cosCam / dist2;
            }
        }
        if (y.infinite) {
            c.visible = !scene_.occluded(z0, -dirToCam, 0.f, kInf);
        } else {
            c.visible = scene_.visible(y.p, (s == 1 && L0->isDelta()) ? Vec3(0.f) : y.n, z0, Vec3(0.f));
        }
        ++sc.rays;
        if (needDens || c.haveDens) {
            PathDensities& d = c.dens;
            const int k = s;
            fillDensities(d, s, 1);
            d.pE[s - 1] = pEy;
            d.pL[k] = pLz;
            d.pE[k] = camera_.lensPdfA();
            d.delta[k] = 0;
            if (s >= 2) {
                const PathVertex& yp = sc.light[s - 2];
                d.pE[s - 2] = (yp.kind == VertexKind::Light && scene_.lights[yp.light].isDelta())
                                  ? 0.0 : toArea(float(revY), y.p, yp);
            }
            c.haveDens = true;
        }
        if (rec && !c.rec) beginRecord(c, y.p, z0);
        finish(c, sink, rec);
    }
}

}  // namespace pl
