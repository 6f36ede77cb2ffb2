#include "light_subpath.h"

namespace pl {

namespace {
// Records what merging needs beyond the vertices: y0's direct-sampling
// density and each vertex's incoming direction.
class Recorder final : public WalkEvents {
public:
    Recorder(const Light& light, float pick, LightSubpath& out) : light_(light), pick_(pick), out_(out) {}
    void startRecursion(PathVertex&, const PathVertex& y0, const WalkRay&) override {}
    void vertex(int i, const PathVertex& v, const PathVertex& prev, const WalkRay& ray) override {
        if (i == 1) out_.pDirect0 = double(pick_) * directPdfA(light_, prev.p, v.p);
        out_.wi.push_back(-ray.dir);
    }

private:
    const Light& light_;
    float pick_;
    LightSubpath& out_;
};
}  // namespace

LightSubpathTracer::LightSubpathTracer(const Scene& scene, const RenderSettings& settings, int maxVertices,
                                       double lightPaths)
    : scene_(scene),
      settings_(settings),
      maxVertices_(maxVertices),
      mis_(MisConfig{settings.heuristic}, TechniqueSet{}, lightPaths) {}

uint64_t LightSubpathTracer::trace(uint64_t pixel, uint64_t sampleIndex, LightSubpath& out) const {
    out.y.clear();
    out.wi.clear();
    out.pDirect0 = 0.0;
    out.y.reserve(size_t(maxVertices_) + 1);  // references to earlier vertices stay valid
    if (maxVertices_ < 1) return 0;
    Sampler rng(settings_.sampler, settings_.seed, pixel, sampleIndex, Stream::Light);
    // y0: a light picked by power, a point and a direction on it (as BPT's light walk).
    float pick;
    const int li = scene_.pickLight(rng.next(), pick);
    const Light& light = scene_.lights[size_t(li)];
    const Vec2 uPos = rng.next2D(), uDir = rng.next2D();
    const EmissionSample e = emit(light, scene_.bounds(), uPos.x, uPos.y, uDir.x, uDir.y);
    if (!(e.emissionPdfW > 0.f)) return 0;
    out.deltaLight = light.isDelta();
    out.directional = light.isDeltaDirection();
    PathVertex& y0 = out.y.emplace_back();
    y0.kind = VertexKind::Light;
    y0.p = e.position;
    y0.n = y0.ns = e.normal;
    y0.light = li;
    y0.infinite = !light.isFinite();
    y0.pdfFwd = pick * e.emissionPosPdf;
    y0.beta = Rgb(1.f / y0.pdfFwd);
    out.wi.push_back(Vec3(0.f));

    WalkRay ray;
    ray.beta = e.energy / (pick * e.emissionPdfW);
    ray.dir = e.direction;
    ray.origin = e.position;
    ray.originN = light.isArea() ? e.normal : Vec3(0.f);
    ray.tMin = light.isArea() ? scene_.rayEpsilon(ray.origin) : 0.f;
    ray.pdfW = e.emissionPdfW / e.emissionPosPdf;
    const WalkSettings ws{TransportMode::Importance, maxVertices_, light.isDelta(), settings_.russianRoulette};
    Recorder events(light, pick, out);
    return randomWalk(scene_, mis_, ws, rng, ray, out.y, events);
}

}  // namespace pl
