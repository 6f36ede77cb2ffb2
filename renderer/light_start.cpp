#include "light_start.h"

namespace pl {

bool startLightSubpath(const Scene& scene, Sampler& rng, std::vector<PathVertex>& y, WalkRay& ray, LightStart& start) {
    const int li = scene.pickLight(rng.next(), start.pick);
    start.light = li;
    const Light& light = scene.lights[size_t(li)];
    const Vec2 uPos = rng.next2D(), uDir = rng.next2D();
    const EmissionSample e = emit(light, scene.bounds(), uPos.x, uPos.y, uDir.x, uDir.y);
    if (!(e.emissionPdfW > 0.f)) return false;
    PathVertex& y0 = y.emplace_back();
    y0.kind = VertexKind::Light;
    y0.p = e.position;
    y0.n = y0.ns = e.normal;
    y0.light = li;
    y0.infinite = !light.isFinite();
    y0.pdfFwd = start.pick * e.emissionPosPdf;
    y0.beta = Rgb(1.f / y0.pdfFwd);  // Le is applied by the technique that uses y0

    ray.beta = e.energy / (start.pick * e.emissionPdfW);
    ray.dir = e.direction;
    ray.origin = e.position;
    ray.originN = light.isArea() ? e.normal : Vec3(0.f);  // the surface the ray leaves (0: none)
    ray.tMin = light.isArea() ? scene.rayEpsilon(ray.origin) : 0.f;
    ray.pdfW = e.emissionPdfW / e.emissionPosPdf;  // direction (or disk) density
    return true;
}

}  // namespace pl
