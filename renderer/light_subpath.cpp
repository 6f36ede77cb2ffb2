#include "light_subpath.h"
#include "light_start.h"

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
    WalkRay ray;
    LightStart start;
    if (!startLightSubpath(scene_, rng, out.y, ray, start)) return 0;
    const Light& light = scene_.lights[size_t(start.light)];
    const float pick = start.pick;
    out.deltaLight = light.isDelta();
    out.directional = light.isDeltaDirection();
    out.wi.push_back(Vec3(0.f));
    const WalkSettings ws{TransportMode::Importance, maxVertices_, light.isDelta(), settings_.russianRoulette};
    Recorder events(light, pick, out);
    return randomWalk(scene_, mis_, ws, rng, ray, out.y, events);
}

}  // namespace pl
