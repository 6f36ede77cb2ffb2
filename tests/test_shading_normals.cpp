// Shading normals and textures.
//   1. The adjoint BSDF with a tilted shading normal, in closed form (Veach
//      1997, sec. 5.3): on a light subpath (wFix towards the light, wGen
//      towards the eye) the renderer uses
//        f*(wFix -> wGen) = fs(wGen -> wFix) |wFix.ns| |wGen.ng| / (|wFix.ng| |wGen.ns|),
//      so that a light subpath's factor f* |wGen.ns| / |wGen.ng| equals the eye
//      subpath's fs |wFix.ns| / |wFix.ng| for the same two directions: both
//      estimate the same integrand.
//   2. A Cornell box whose floor and back wall carry interpolated shading
//      normals (up to ~20 degrees off the geometric normal) and the floor a
//      base-colour texture: PT, LT and BPT (independent seeds) agree per region
//      and path length (agreement_stats.h: chi-square bands at 1e-4 on both
//      sides, |z_sum| <= 4; each comparison's detectable bias is asserted).
//      Without the correction light tracing would differ by the mean of the
//      factor above, several percent here.
#include <gtest/gtest.h>
#include "agreement_stats.h"
#include "scenes/scene_builder.h"

using namespace pl;

namespace {

Vec3 tilted(const Vec3& n, float thetaDeg, float phiDeg) {
    const Frame f(n);
    const float t = glm::radians(thetaDeg), p = glm::radians(phiDeg);
    return glm::normalize(f.toWorld(Vec3(std::sin(t) * std::cos(p), std::sin(t) * std::sin(p), std::cos(t))));
}

double absDot(const Vec3& a, const Vec3& b) { return std::abs(double(glm::dot(a, b))); }

}  // namespace

TEST(ShadingNormals, AdjointBsdfClosedForm) {
    const Vec3 ng = glm::normalize(Vec3(0.2f, -0.4f, 0.9f));
    Material lambert;
    lambert.diffuse = Rgb(0.6f, 0.4f, 0.2f);
    Material glossy = lambert;
    glossy.phong = Rgb(0.3f);
    glossy.phongExponent = 8.f;
    int checked = 0;
    for (float tilt : {10.f, 25.f})
        for (float tn = 5.f; tn < 80.f; tn += 12.f)
            for (float tg = 3.f; tg < 85.f; tg += 11.f)
                for (float phi : {0.f, 100.f, 230.f}) {
                    const Vec3 ns = tilted(ng, tilt, 40.f);
                    const Vec3 wFix = tilted(ng, tn, phi), wGen = tilted(ng, tg, phi + 150.f);
                    if (glm::dot(wFix, ns) <= 0.05f || glm::dot(wGen, ns) <= 0.05f) continue;
                    // Lambert: f* = rho/pi |wFix.ns| |wGen.ng| / (|wFix.ng| |wGen.ns|).
                    Bsdf imp(lambert, lambert.diffuse, ng, ns, wFix, TransportMode::Importance);
                    BsdfEval e = imp.evaluate(wGen);
                    const double want =
                        0.6 / kPi * absDot(wFix, ns) * absDot(wGen, ng) / (absDot(wFix, ng) * absDot(wGen, ns));
                    EXPECT_NEAR(e.f.x, want, 2e-5 * want) << "tilt " << tilt << " theta " << tn << ", " << tg;
                    EXPECT_NEAR(e.cosGen, absDot(wGen, ns), 1e-5);
                    // Radiance mode: fs itself, the cosine with the shading normal.
                    Bsdf rad(lambert, lambert.diffuse, ng, ns, wFix, TransportMode::Radiance);
                    EXPECT_NEAR(rad.evaluate(wGen).f.x, 0.6 / kPi, 1e-6);
                    // Both sides estimate the same integrand (Lambert + Phong).
                    Bsdf light(glossy, glossy.diffuse, ng, ns, wFix, TransportMode::Importance);
                    Bsdf eye(glossy, glossy.diffuse, ng, ns, wGen, TransportMode::Radiance);
                    const BsdfEval a = light.evaluate(wGen), b = eye.evaluate(wFix);
                    const double lightSide = a.f.y * a.cosGen / absDot(wGen, ng);
                    const double eyeSide = b.f.y * b.cosGen / absDot(wFix, ng);
                    EXPECT_NEAR(lightSide, eyeSide, 2e-5 * eyeSide);
                    ++checked;
                }
    EXPECT_GT(checked, 200);
}

namespace {
constexpr int kW = 32, kH = 32, kMaxLength = 5;

// A quad o + u a + v b (u, v in [0, 1]) as a grid of cells x cells, front face
// towards n, shading normals n bent by up to ~20 degrees in a smooth pattern,
// texture coordinates (u, v).
Mesh bumpyQuad(const Vec3& o, const Vec3& a, const Vec3& b, const Vec3& n, int cells, int material) {
    Mesh m;
    m.material = material;
    const Vec3 ea = glm::normalize(a), eb = glm::normalize(b);
    for (int j = 0; j <= cells; ++j)
        for (int i = 0; i <= cells; ++i) {
            const float u = float(i) / cells, v = float(j) / cells;
            m.positions.push_back(o + u * a + v * b);
            m.normals.push_back(
                glm::normalize(n + 0.35f * std::sin(7.f * u + 1.f) * ea + 0.3f * std::cos(5.f * v) * eb));
            m.uvs.push_back(Vec2(u, v));
        }
    const bool flip = glm::dot(glm::cross(a, b), n) < 0.f;
    for (int j = 0; j < cells; ++j)
        for (int i = 0; i < cells; ++i) {
            const unsigned p = unsigned(j * (cells + 1) + i), q = p + 1, r = p + unsigned(cells) + 1, s = r + 1;
            if (flip) {
                m.triangles.push_back({p, r, q});
                m.triangles.push_back({q, r, s});
            } else {
                m.triangles.push_back({p, q, r});
                m.triangles.push_back({q, s, r});
            }
        }
    return m;
}

// The diffuse SmallVCM Cornell box, floor and back wall replaced by bumpy, the floor textured.
Scene shadingNormalCornell() {
    Scene sc = scenes::cornellSmallVcm(false, false);
    sc.textures.push_back(scenes::checker(64, 4, Rgb(0.85f, 0.8f, 0.7f), Rgb(0.25f, 0.3f, 0.35f)));
    Material tex;
    tex.name = "textured floor";
    tex.diffuse = Rgb(1.f);
    tex.diffuseTexture = int(sc.textures.size()) - 1;
    sc.materials.push_back(tex);
    const int texM = int(sc.materials.size()) - 1, wallM = sc.meshes[1].material;
    const Vec3 lo(-1.27029f, -1.25549f, -1.28002f), hi(1.28975f, 1.30455f, 1.28002f);
    const Vec3 dx(hi.x - lo.x, 0.f, 0.f);
    sc.meshes[0] = bumpyQuad(lo, dx, Vec3(0.f, hi.y - lo.y, 0.f), Vec3(0, 0, 1), 6, texM);  // floor
    sc.meshes[1] = bumpyQuad(Vec3(lo.x, hi.y, lo.z), dx, Vec3(0.f, 0.f, hi.z - lo.z), Vec3(0, -1, 0), 6,
                             wallM);  // back wall
    sc.camera = sc.camera.withSize(kW, kH);
    sc.commit();
    return sc;
}

test::Estimate render(const Scene& sc, Algorithm a, int iterations) {
    RenderSettings st;
    st.algorithm = a;
    st.seed = 5200 + uint64_t(a);
    return test::estimate1(sc, st, {kW, kH, 4, kMaxLength}, iterations);
}

void expectAgree(const test::Estimate& a, const test::Estimate& b, const char* what, double detects) {
    const test::Agreement g = test::compare(a, b);
    std::printf("%s", g.report(what).c_str());
    EXPECT_TRUE(g.pass()) << what << "\n" << g.report(what);
    EXPECT_LE(g.detectable(), detects) << what << ": the test is weaker than stated\n" << g.report(what);
}
}  // namespace

// Detects (k >= 2, 97.7% power): pt~bpt 1.3%, lt~bpt 2.3%, pt~lt 2.2%; per length 1.4-7%.
TEST(ShadingNormals, PathTracingLightTracingAndBptAgreeWithShadingNormalsAndTexture) {
    Scene scene = shadingNormalCornell();
    const test::Estimate pt = render(scene, Algorithm::PT, 96);
    const test::Estimate lt = render(scene, Algorithm::LT, 96);
    const test::Estimate bpt = render(scene, Algorithm::BPT, 64);
    expectAgree(pt, bpt, "pt~bpt", 0.02);
    expectAgree(lt, bpt, "lt~bpt", 0.025);
    expectAgree(pt, lt, "pt~lt", 0.025);
}
