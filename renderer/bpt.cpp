#include "bpt.h"
#include "bpt_context.h"
#include <limits>
#include <optional>
#include "path_recorder.h"
#include "light_start.h"
#include "random_walk.h"
#include "vertex_merging.h"

namespace pl {

BidirectionalIntegrator::BidirectionalIntegrator(const Scene& scene, const RenderSettings& settings)
    : scene_(scene),
      camera_(scene.camera),
      settings_(settings),
      plan_(scene, settings.maxLength, techniqueMask(settings)),
      mis_{settings.heuristic},
      recursiveMis_(MisConfig{settings.heuristic}, TechniqueSet::of(settings.algorithm),
                    double(scene.camera.width()) * scene.camera.height()) {
    // The recursive weights know three technique sets: all of BPT, PT's and LT's.
    const bool userAll = TechniqueMask::parse(settings.techniques, settings.maxLength).isAll();
    // Vertex merging: VCM's connections too (their weights include the merges);
    // BPM's and PPM's connections are indicators (mis_vcm.h), explicit.
    const bool mergingIndicators = usesMerging(settings.algorithm) && settings.algorithm != Algorithm::VCM;
    recursive_ = userAll && !settings.explicitMis && !mergingIndicators;
    if (usesMerging(settings.algorithm)) plan_.addMergeCells();
    for (int s = 2; s <= settings.maxLength + 1; ++s)
        lensHitsPossible_ = lensHitsPossible_ || (!camera_.isPinhole() && plan_.active(s, 0));
    classifier_ = PathClassifier(scene.materials);
    hasPathFilter_ = !settings.paths.empty();
    if (hasPathFilter_) pathFilter_ = PathExpression::parse(settings.paths);  // throws std::invalid_argument
    if (settings.connectionRoulette > 0.0)
        roulette_ = ConnectionRoulette(float(settings.connectionRoulette * estimateMeanPixel()));
}

// 32 x 32 pixels spread over the image, 4 samples each, every finite,
// non-negative contribution summed (splats included: divided by N_L, they are a pixel's share): the
// mean pixel luminance. Single-threaded and from fixed sample indices, so
// the threshold it sets is the same in every run, thread count and replay.
double BidirectionalIntegrator::estimateMeanPixel() const {
    struct Sum final : ContributionSink {
        double total = 0.0;
        void add(const Contribution& c) override {
            if (health(c) == SampleHealth::Good) total += luminance(c.weighted);  // what the film keeps
        }
    } sum;
    constexpr int kGrid = 32, kSamples = 4;
    constexpr uint64_t kFirstIndex = 1u << 31;  // apart from the render's own sample indices
    Scratch sc;
    for (int j = 0; j < kGrid; ++j)
        for (int i = 0; i < kGrid; ++i)
            for (int n = 0; n < kSamples; ++n)
                sample(int((i + 0.5) * camera_.width() / kGrid), int((j + 0.5) * camera_.height() / kGrid),
                       kFirstIndex + uint64_t(n), sum, sc, static_cast<SampleObserver*>(nullptr));
    return sum.total / double(kGrid * kGrid * kSamples);
}

void BidirectionalIntegrator::sample(int px, int py, uint64_t sampleIndex, ContributionSink& sink, Scratch& sc,
                                     PathRecord* record) const {
    if (!record) return sample(px, py, sampleIndex, sink, sc, static_cast<SampleObserver*>(nullptr));
    PathRecorder recorder(*record, px, py, sampleIndex, &scene_, &classifier_);
    sample(px, py, sampleIndex, sink, sc, &recorder);
}

void BidirectionalIntegrator::sample(int px, int py, uint64_t sampleIndex, ContributionSink& sink, Scratch& sc,
                                     SampleObserver* observer) const {
    const uint64_t pixel = uint64_t(py) * camera_.width() + px;
    Sampler lightRng(settings_.sampler, settings_.seed, pixel, sampleIndex, Stream::Light);
    Sampler eyeRng(settings_.sampler, settings_.seed, pixel, sampleIndex, Stream::Eye);
    Sampler connRng(settings_.sampler, settings_.seed, pixel, sampleIndex, Stream::Connect);
    if (observer && !sc.pending.empty()) sc.pending.flush(scene_);  // earlier samples' first
    std::optional<Sampler> rouletteRng;  // its own stream, only when connection roulette is on
    if (roulette_.enabled())
        rouletteRng.emplace(SamplerKind::Independent, settings_.seed, pixel, sampleIndex, Stream::Roulette);
    Context ctx{px,
                py,
                sc,
                sink,
                observer,
                !recursive_ || observer != nullptr,
                merging_ ? merging_->recursiveMis() : recursiveMis_,
                rouletteRng ? &*rouletteRng : nullptr,
                observer || merging_ ? nullptr : &sc.pending};  // merges add at once: no batch before them

    // With merging the pixel's light subpath is the stored one (the same random
    // numbers), unless t = 0 needs its segments: then it is walked again.
    if (merging_ && !lensHitsPossible_)
        merging_->lightSubpath(pixel, plan_.maxLightVertices(), sc.light, sc.lightPDirect0);
    else
        walkFromLight(lightRng, ctx);  // y0 .. y_{nL-1}, and t = 0 where it enters the lens
    walkFromEye(eyeRng, ctx);          // z0 .. z_{nE-1}, and s = 0 where it finds a light
    const int K = plan_.maxLength(), nL = int(sc.light.size()), nE = int(sc.eye.size());
    for (int t = 2; t <= nE; ++t) {
        const PathVertex& z = sc.eye[size_t(t - 1)];
        if (z.kind != VertexKind::Surface || z.delta || !z.bsdf.valid()) continue;
        if (t <= K && plan_.active(1, t)) nextEventEstimation(connRng, t, ctx);
        for (int s = 2; s <= nL && s + t - 1 <= K; ++s)
            if (plan_.active(s, t)) connectVertices(s, t, ctx);
    }
    for (int s = 1; s <= nL && s <= K; ++s) {
        if (!plan_.active(s, 1)) continue;
        const Vec2 u = connRng.next2D();  // drawn even when y_{s-1} cannot connect
        splatToCamera(s, u.x, u.y, ctx);
    }
    if (ctx.pending && (!sc.callerFlushes || sc.pending.full())) sc.pending.flush(scene_);
    if (merging_) merging_->merge(px, py, sc.eye, sink, sc.mergeFound, sc.spareDensities, observer);
    if (observer) observer->subpaths(sc.light, sc.eye);
}

// ---------------------------------------------------------------------------
// The walk from the light, and t = 0 on its way.
class BidirectionalIntegrator::LightWalk final : public WalkEvents {
public:
    LightWalk(const BidirectionalIntegrator& bpt, Context& ctx, const Light& light, float pick)
        : bpt_(bpt), ctx_(ctx), light_(light), pick_(pick) {}
    void startRecursion(PathVertex& y1, const PathVertex& y0, const WalkRay&) override {
        // y0's density under light sampling from y1 (s = 1 would have sampled it so).
        ctx_.sc.lightPDirect0 = double(pick_) * directPdfA(light_, y0.p, y1.p);
        const float g = light_.isFinite() ? toArea(1.f, y1.p, y0) : 1.f;
        ctx_.mis.startAtLight(y1, y0, ctx_.sc.lightPDirect0, g, light_.isDelta());
    }
    void segment(int i, const WalkRay& ray, const Hit* hit, const PathVertex&) override {
        // The segment from y_{i-1} may enter the lens: technique (i + 1, 0), k = i.
        if (bpt_.camera_.isPinhole() || i > bpt_.plan_.maxLength() || !bpt_.plan_.active(i + 1, 0)) return;
        bpt_.lightHitsLens(i + 1, ray, hit ? hit->t : std::numeric_limits<float>::infinity(), light_, ctx_);
    }

private:
    const BidirectionalIntegrator& bpt_;
    Context& ctx_;
    const Light& light_;
    float pick_;
};

void BidirectionalIntegrator::walkFromLight(Sampler& rng, Context& ctx) const {
    std::vector<PathVertex>& y = ctx.sc.light;
    y.clear();
    const int nL = plan_.maxLightVertices();
    y.reserve(size_t(nL) + 1);  // references to earlier vertices stay valid
    if (nL == 0) return;
    WalkRay ray;
    LightStart start;
    if (!startLightSubpath(scene_, rng, y, ray, start)) return;
    const Light& light = scene_.lights[size_t(start.light)];
    const float pick = start.pick;
    // Light tracing reads no light vertex's reverse density (no t >= 2), unless shown or weighed explicitly.
    const bool reverse = ctx.needDensities || merging_ || ctx.mis.techniques().withT2;
    const WalkSettings ws{TransportMode::Importance, nL, light.isDelta(), settings_.russianRoulette, reverse};
    LightWalk events(*this, ctx, light, pick);
    ctx.sc.rays += randomWalk(scene_, ctx.mis, ws, rng, ray, y, events);
}

// ---------------------------------------------------------------------------
// The walk from the eye, and s = 0 on its way.
class BidirectionalIntegrator::EyeWalk final : public WalkEvents {
public:
    EyeWalk(const BidirectionalIntegrator& bpt, Context& ctx) : bpt_(bpt), ctx_(ctx) {}
    void startRecursion(PathVertex& z1, const PathVertex& z0, const WalkRay& ray) override {
        ctx_.mis.extend(z1, z0, toArea(1.f, z1.p, z0), ray.revW, bpt_.lightPaths());
    }
    void segment(int i, const WalkRay& ray, const Hit* hit, const PathVertex&) override {
        // The ray from z_{i-1} left the scene: the environment is technique (0, i + 1).
        if (!hit && bpt_.scene_.environmentLight() >= 0 && i <= bpt_.plan_.maxLength() && bpt_.plan_.active(0, i + 1))
            bpt_.eyeHitsEnvironment(i + 1, ray, ctx_);
    }
    void vertex(int i, const PathVertex& z, const PathVertex& prev, const WalkRay& ray) override {
        // z_i is on a light: technique (0, i + 1).
        if (z.light >= 0 && i <= bpt_.plan_.maxLength() && bpt_.plan_.active(0, i + 1))
            bpt_.eyeHitsLight(i + 1, ray.dir, prev, ctx_);
    }

private:
    const BidirectionalIntegrator& bpt_;
    Context& ctx_;
};

void BidirectionalIntegrator::walkFromEye(Sampler& rng, Context& ctx) const {
    std::vector<PathVertex>& z = ctx.sc.eye;
    z.clear();
    // Merges need eye subpaths of up to K vertices, whatever the connections need.
    const int nE = merging_ ? std::max(plan_.maxEyeVertices(), settings_.maxLength) : plan_.maxEyeVertices();
    z.reserve(size_t(nE) + 1);  // references to earlier vertices stay valid
    if (nE == 0) return;
    // z0: a point on the lens, and a direction through the pixel.
    const Vec2 uPixel = rng.next2D(), uLens = rng.next2D();
    CameraRay cr = camera_.generateRay(ctx.px + uPixel.x, ctx.py + uPixel.y, uLens.x, uLens.y);
    PathVertex& z0 = z.emplace_back();
    z0.kind = VertexKind::Camera;
    z0.p = cr.lensPoint;
    z0.n = z0.ns = camera_.forward();
    z0.pdfFwd = camera_.lensPdfA();
    z0.beta = Rgb(1.f);
    // dVCM of z0 stands for technique t = 0 (possible with a thin lens; N_L light paths).
    z0.dVCM = camera_.isPinhole() ? 0.0 : mis_.mis(lightPaths() / camera_.lensPdfA());
    z0.dVC = 0.0;
    if (nE < 2) return;

    WalkRay ray;
    ray.origin = cr.lensPoint;
    ray.dir = cr.dir;
    ray.pdfW = cr.pdfDirW;
    ray.cosOut = cr.cosAtCamera;
    // Path tracing reads no eye vertex's reverse density (no s >= 2), unless shown or weighed explicitly.
    const bool reverse = ctx.needDensities || merging_ || ctx.mis.techniques().withS2;
    const WalkSettings ws{TransportMode::Radiance, nE, camera_.isPinhole(), settings_.russianRoulette, reverse};
    EyeWalk events(*this, ctx);
    ctx.sc.rays += randomWalk(scene_, ctx.mis, ws, rng, ray, z, events);
}

// ---------------------------------------------------------------------------
// The combination: w (recursive, or explicit by the definition) times f/p to
// the film, and every number to the observer.
void BidirectionalIntegrator::combine(TechniqueSample& c, Context& ctx, int ray) const {
    double wExplicit = -1.0;
    if (c.haveDensities)
        wExplicit = merging_ ? merging_->weights().connection(c.densities, c.st.s)
                             : explicitWeight(c.densities, c.st.s, mis_, plan_);
    double w = c.wRecursive >= 0.0 && recursive_ ? c.wRecursive : wExplicit;
    if (!c.visible) w = 0.0;
    if (hasPathFilter_) c.inClass = classifier_.matches(pathFilter_, c.st, ctx.sc.light, ctx.sc.eye);
    Contribution out;
    out.st = c.st;
    out.slot = plan_.slot(c.st.s, c.st.t);
    out.x = c.px;
    out.y = c.py;
    out.unweighted = c.visible ? c.unweighted : Rgb(0.f);
    out.weight = float(w);
    out.weighted = out.unweighted * float(w);
    out.splat = c.st.t <= 1;
    const bool adds = c.visible && c.inClass && !isBlack(out.unweighted);
    if (ctx.pending) return ctx.pending->add(ctx.sink, out, ray, adds);  // no observer: nothing more
    if (adds) ctx.sink.add(out);
    if (ctx.observer) ctx.observer->technique(c, out, w, wExplicit);
}

}  // namespace pl
