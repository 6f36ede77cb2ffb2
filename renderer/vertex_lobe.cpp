#include "vertex_lobe.h"
#include <algorithm>
#include <cmath>

namespace pl {

float Lobe::maxValue() const { return value.empty() ? 0.f : *std::max_element(value.begin(), value.end()); }
float Lobe::maxPdf() const { return pdfW.empty() ? 0.f : *std::max_element(pdfW.begin(), pdfW.end()); }

namespace {
// Calls f(dir) for the grid's directions and stores what it returns.
template <class F>
Lobe grid(const Vec3& axis, int rings, int segments, F&& f) {
    Lobe lobe;
    lobe.rings = rings;
    lobe.segments = segments;
    lobe.axis = axis;
    const Frame frame(axis);
    for (int i = 0; i < rings; ++i) {
        const float theta = kPi * (float(i) + 0.5f) / float(rings);
        for (int j = 0; j < segments; ++j) {
            const float phi = 2.f * kPi * float(j) / float(segments);
            const Vec3 dir =
                frame.toWorld(Vec3(std::sin(theta) * std::cos(phi), std::sin(theta) * std::sin(phi), std::cos(theta)));
            const auto [value, pdf] = f(dir);
            lobe.dirs.push_back(dir);
            lobe.value.push_back(value);
            lobe.pdfW.push_back(pdf);
        }
    }
    return lobe;
}
}  // namespace

Lobe bsdfLobe(const Bsdf& bsdf, const Vec3& normal, int rings, int segments) {
    Lobe lobe = grid(normal, rings, segments, [&](const Vec3& dir) {
        const BsdfEval e = bsdf.valid() ? bsdf.evaluate(dir) : BsdfEval{};
        return std::pair{luminance(e.f) * e.cosGen, e.pdfFwd};
    });
    // Delta lobes: glass picks reflection for uLobe below the Fresnel
    // probability, so both ends of [0, 1) find both lobes.
    if (bsdf.valid() && bsdf.isDelta())
        for (float u : {0.001f, 0.999f}) {
            BsdfSample s;
            if (!bsdf.sample(u, 0.5f, 0.5f, s) || !s.delta || !(s.pdfFwd > 0.f)) continue;
            const bool seen = std::any_of(lobe.deltas.begin(), lobe.deltas.end(),
                                          [&](const Lobe::Delta& d) { return glm::dot(d.dir, s.dir) > 0.9999f; });
            if (!seen) lobe.deltas.push_back({s.dir, luminance(s.f) * s.cosGen / s.pdfFwd, s.pdfFwd});
        }
    return lobe;
}

Lobe emissionLobe(const Light& light, const BoundingSphere& scene, const Vec3& p, const Vec3& n, int rings,
                  int segments) {
    return grid(n, rings, segments, [&](const Vec3& dir) {
        const float cosL = glm::dot(n, dir);
        if (light.isArea()) {
            if (!(cosL > 0.f)) return std::pair{0.f, 0.f};
            const RadianceQuery q = radiance(light, scene, p, -dir, p + dir);
            return std::pair{luminance(q.radiance) * cosL, emissionPdfTowards(light, scene, cosL)};
        }
        return std::pair{luminance(light.emission), emissionPdfTowards(light, scene, cosL)};  // point: isotropic
    });
}

Lobe importanceLobe(const Camera& camera, const Vec3& z0, int rings, int segments) {
    return grid(camera.forward(), rings, segments, [&](const Vec3& dir) {
        const float cosC = glm::dot(dir, camera.forward());
        Vec2 raster;
        if (!(cosC > 0.f) || !camera.rasterPosition(z0, z0 + dir, raster)) return std::pair{0.f, 0.f};
        const float pdf = camera.pdfDirW(cosC);
        return std::pair{pdf / cosC, pdf};
    });
}

Lobe recordedVertexLobe(const Scene& scene, const PathRecord& rec, bool lightSide, int index, float phongExponent) {
    const std::vector<VertexRecord>& path = lightSide ? rec.light : rec.eye;
    if (index < 0 || size_t(index) >= path.size()) return {};
    const VertexRecord& v = path[size_t(index)];
    if (v.infinite) return {};
    if (index == 0 && lightSide) {
        if (v.light < 0 || size_t(v.light) >= scene.lights.size()) return {};
        return emissionLobe(scene.lights[size_t(v.light)], scene.bounds(), v.p, v.n);
    }
    if (index == 0) return importanceLobe(scene.camera, v.p);
    const std::optional<Bsdf> bsdf = recordedBsdf(scene, rec, lightSide, index, phongExponent);
    return bsdf ? bsdfLobe(*bsdf, v.ns) : Lobe{};
}

std::optional<Bsdf> recordedBsdf(const Scene& scene, const PathRecord& rec, bool lightSide, int index,
                                 float phongExponent) {
    const std::vector<VertexRecord>& path = lightSide ? rec.light : rec.eye;
    if (index < 1 || size_t(index) >= path.size()) return std::nullopt;
    const VertexRecord& v = path[size_t(index)];
    if (v.kind != "surface" || v.material < 0 || size_t(v.material) >= scene.materials.size()) return std::nullopt;
    Material m = scene.materials[size_t(v.material)];
    if (phongExponent >= 0.f) m.phongExponent = phongExponent;
    const Vec3 wFix = glm::normalize(path[size_t(index - 1)].p - v.p);
    return Bsdf(m, scene.diffuseAlbedo(m, v.uv), v.n, v.ns, wFix,
                lightSide ? TransportMode::Importance : TransportMode::Radiance);
}

}  // namespace pl
