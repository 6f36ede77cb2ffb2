#include "light_subpath.h"
#include "light_start.h"

namespace pl {

namespace {
// Records what merging needs beyond the vertices: y0's direct-sampling
// density and each vertex's incoming direction; starts the recursive MIS
// quantities at y1 as BPT's light walk does (bpt.cpp).
class Recorder final : public WalkEvents {
public:
    Recorder(const RecursiveMis& mis, const Light& light, float pick, LightSubpath& out)
        : mis_(mis), light_(light), pick_(pick), out_(out) {}
    void startRecursion(PathVertex& y1, const PathVertex& y0, const WalkRay&) override {
        out_.pDirect0 = double(pick_) * directPdfA(light_, y0.p, y1.p);
        const float g = light_.isFinite() ? toArea(1.f, y1.p, y0) : 1.f;
        mis_.startAtLight(y1, y0, out_.pDirect0, g, light_.isDelta());
    }
    void vertex(int, const PathVertex&, const PathVertex&, const WalkRay& ray) override { out_.wi.push_back(-ray.dir); }

private:
    const RecursiveMis& mis_;
    const Light& light_;
    float pick_;
    LightSubpath& out_;
};
}  // namespace

LightSubpathTracer::LightSubpathTracer(const Scene& scene, const RenderSettings& settings, int maxVertices)
    : scene_(scene), settings_(settings), maxVertices_(maxVertices) {}

uint64_t LightSubpathTracer::trace(uint64_t pixel, uint64_t sampleIndex, const RecursiveMis& mis,
                                   LightSubpath& out) const {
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
    Recorder events(mis, light, pick, out);
    return randomWalk(scene_, mis, ws, rng, ray, out.y, events);
}

}  // namespace pl
