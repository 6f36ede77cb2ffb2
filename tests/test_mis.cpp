// MIS identities on random paths of the Cornell scenes (the weights over the
// possible enabled techniques sum to 1; recursive and explicit weights agree,
// for every heuristic and random technique masks), and an independent
// recomputation of every vertex density the weights are built from.
#include <gtest/gtest.h>
#include <random>
#include "renderer/bsdf_dielectric.h"
#include "renderer/sampling.h"
#include "test_support.h"

using namespace pl;

namespace {

struct Case {
    std::string scene;
    Algorithm algorithm;
    MisHeuristic heuristic;
    std::string mask;
    bool rr;
};

std::string randomMask(std::mt19937& g, int K) {
    std::string m = "none";
    std::uniform_int_distribution<int> coin(0, 2);
    for (int k = 1; k <= K; ++k)
        for (int s = 0; s <= k + 1; ++s)
            if (coin(g) != 0) m += ",s" + std::to_string(s) + "t" + std::to_string(k + 1 - s);
    return m;
}

// The full path x0..xk of a technique record, as (position, geometric normal, shading normal, material, kind).
struct X {
    Vec3 p, n, ns;
    int material, light;
    bool camera, infinite;
};

std::vector<X> fullPath(const PathRecord& rec, const TechniqueRecord& tr) {
    const int s = tr.st.s, t = tr.st.t, k = tr.st.k();
    std::vector<X> x(size_t(k) + 1);
    auto fromV = [](const VertexRecord& v) {
        return X{v.p, v.n, v.ns, v.material, v.light, v.kind == "camera", v.infinite};
    };
    for (int i = 0; i < s; ++i) x[i] = fromV(s == 1 && tr.hasSampledLight ? tr.sampledLight : rec.light[i]);
    if (s == 1 && tr.hasSampledLight) {
        x[0].infinite = tr.sampledLight.infinite;
    }
    for (int i = s; i <= k; ++i) x[i] = fromV(rec.eye[k - i]);
    if (t <= 1) x[k] = X{tr.to, Vec3(0), Vec3(0), -1, -1, true, false};  // the lens point of this connection
    if (s == 0) x[0].light = rec.eye[t - 1].light;
    return x;
}

// Density of sampling c from b, given the direction at b comes from a
// (`mode`: which side samples), converted to the area measure at c.
double bsdfDensity(const Scene& sc, bool rr, const X& a, const X& b, const X& c, TransportMode mode) {
    const Material& m = sc.materials[b.material];
    Vec3 wFix = glm::normalize(a.p - b.p);
    if (a.infinite) wFix = -a.n;  // x0 at infinity: its direction of travel is its normal
    Bsdf bsdf(m, m.diffuse, b.n, b.ns, wFix, mode);
    if (!bsdf.valid()) return 0.0;
    Vec3 d = c.p - b.p;
    double dist2 = glm::dot(d, d);
    Vec3 w = c.infinite ? -c.n : glm::normalize(d);
    double pdfW;
    if (m.type == MaterialType::Mirror) {
        pdfW = 1.0;
    } else if (m.type == MaterialType::Glass) {
        Vec3 n = b.ns;
        float cosFix = glm::dot(wFix, n);
        bool entering = cosFix > 0.f;
        float F = dielectric::fresnel(std::abs(cosFix), entering ? 1.f : m.ior, entering ? m.ior : 1.f);
        bool reflected = (glm::dot(w, n) > 0.f) == (cosFix > 0.f);
        pdfW = reflected ? F : 1.f - F;
    } else {
        pdfW = bsdf.evaluate(w).pdfFwd;
    }
    if (rr) pdfW *= bsdf.continuationProb();
    if (c.camera) return pdfW * std::abs(glm::dot(sc.camera.forward(), w)) / dist2;
    if (c.infinite) return pdfW;
    return pdfW * std::abs(glm::dot(c.n, w)) / dist2;
}

// Recomputes pL, pE and pDirect0 of a full path from positions and materials only.
void recompute(const Scene& sc, bool rr, const std::vector<X>& x, std::vector<double>& pL, std::vector<double>& pE,
               double& pDirect0) {
    const int k = int(x.size()) - 1;
    const Light& L = sc.lights[x[0].light];
    const Camera& cam = sc.camera;
    const float pick = sc.lightPickProb(x[0].light);
    pL.assign(k + 1, 0.0);
    pE.assign(k + 1, 0.0);
    // x0 from the light: emission position density; from x1 by direct sampling.
    float posPdf = L.type == LightType::Triangle      ? 1.f / L.area
                   : L.type == LightType::Sphere      ? 1.f / (4.f * kPi * L.radius * L.radius)
                   : L.type == LightType::Environment ? 1.f / (4.f * kPi)
                                                      : 1.f;
    pL[0] = pick * posPdf;
    pDirect0 = pick * directPdfA(L, x[0].p, x[1].p);
    // x1 from x0: emission direction density.
    {
        Vec3 d = x[1].p - x[0].p;
        Vec3 w = x[0].infinite ? x[0].n : glm::normalize(d);
        double pw = 0;
        if (L.type == LightType::Triangle)
            pw = std::max(0.f, glm::dot(L.normal, w)) * kInvPi;
        else if (L.type == LightType::Sphere)
            pw = std::max(0.f, glm::dot(x[0].n, w)) * kInvPi;
        else if (L.type == LightType::Point)
            pw = 1.0 / (4.0 * kPi);
        Vec3 n1 = x[1].camera ? cam.forward() : x[1].n;
        double cosv = std::abs(glm::dot(n1, w));
        if (x[1].camera && cam.isPinhole())
            pL[1] = 0;
        else if (!L.isFinite())  // a sun or the environment: emitted from a disk of the bounding radius R
            pL[1] = cosv / (kPi * double(sc.bounds().radius) * sc.bounds().radius);
        else
            pL[1] = pw * cosv / glm::dot(d, d);
    }
    for (int i = 2; i <= k; ++i) {
        if (x[i].camera && cam.isPinhole()) {
            pL[i] = 0;
            continue;
        }
        pL[i] = bsdfDensity(sc, rr, x[i - 2], x[i - 1], x[i], TransportMode::Importance);
    }
    // From the eye: x_k on the lens, x_{k-1} by the camera's direction density.
    pE[k] = cam.lensPdfA();
    {
        Vec3 d = x[k - 1].p - x[k].p;
        Vec3 w = x[k - 1].infinite ? -x[k - 1].n : glm::normalize(d);
        float cosCam = glm::dot(w, cam.forward());
        double pw = cam.pdfDirW(cosCam);
        pE[k - 1] = x[k - 1].infinite ? pw : pw * std::abs(glm::dot(x[k - 1].n, w)) / glm::dot(d, d);
        if (k - 1 == 0 && L.isDelta()) pE[0] = 0;
    }
    for (int i = k - 2; i >= 0; --i) {
        if (i == 0 && L.isDelta()) {
            pE[0] = 0;
            continue;
        }
        pE[i] = bsdfDensity(sc, rr, x[i + 2], x[i + 1], x[i], TransportMode::Radiance);
    }
}

bool close(double a, double b, double rel) {
    return std::abs(a - b) <= rel * std::max(std::abs(a), std::abs(b)) + 1e-30;
}

int checkCase(const Case& c, int paths) {
    Scene scene = scenes::loadScene(c.scene, 24, 24);
    RenderSettings st;
    st.algorithm = c.algorithm;
    st.heuristic = c.heuristic;
    st.techniques = c.mask;
    st.russianRoulette = c.rr;
    st.maxLength = 8;
    st.seed = 7;
    BidirectionalIntegrator integ(scene, st);
    const TechniquePlan& plan = integ.plan();
    MisConfig cfg;
    cfg.heuristic = c.heuristic;
    BidirectionalIntegrator::Scratch sc;
    test::CollectSink sink;
    std::mt19937 g(11);
    int checked = 0, densityChecked = 0;
    for (int n = 0; n < paths; ++n) {
        int px = int(g() % 24), py = int(g() % 24);
        PathRecord rec;
        integ.sample(px, py, uint64_t(n), sink, sc, &rec);
        for (const TechniqueRecord& tr : rec.techniques) {
            if (!tr.evaluated || isBlack(tr.unweighted)) continue;
            const PathDensities& d = tr.densities;
            EXPECT_EQ(d.k(), tr.st.k());
            if (d.k() != tr.st.k()) return checked;
            // 1. The weights of every active technique that can produce this path sum to 1.
            double sum = 0;
            for (int j = 0; j <= d.k() + 1; ++j)
                if (plan.active(j, d.k() + 1 - j)) sum += explicitWeight(d, j, cfg, plan);
            EXPECT_NEAR(sum, 1.0, 1e-6) << c.scene << " " << techniqueName(tr.st);
            // 2. The ratio walk equals the definition from log densities.
            EXPECT_NEAR(tr.weightExplicit, definitionWeight(d, tr.st.s, cfg, plan), 1e-9);
            // 3. The recursive weights agree with the explicit ones (full masks); (1,1)'s is the
            // explicit one written out (explicitWeightLengthOne): the same bits, under any mask.
            if (tr.st.s == 1 && tr.st.t == 1 && tr.weightRecursive >= 0) {
                EXPECT_EQ(tr.weightRecursive, tr.weightExplicit) << c.scene << " " << heuristicName(c.heuristic);
            }
            if (!tr.visible)
                EXPECT_EQ(tr.weight, 0.0);
            else if (integ.usesRecursiveMis() && tr.weightRecursive >= 0) {
                EXPECT_NEAR(tr.weightRecursive, tr.weightExplicit, 1e-6)
                    << c.scene << " " << heuristicName(c.heuristic) << " " << techniqueName(tr.st);
                EXPECT_EQ(tr.weight, tr.weightRecursive);
            } else {
                EXPECT_EQ(tr.weight, tr.weightExplicit);
            }
            // 4. Every density the weights use, recomputed from positions and materials alone.
            std::vector<X> x = fullPath(rec, tr);
            std::vector<double> pL, pE;
            double pDirect0;
            recompute(scene, c.rr, x, pL, pE, pDirect0);
            for (int i = 0; i <= d.k(); ++i) {
                if (i >= 1 && (d.delta[i] || d.delta[i - 1]) && tr.st.s != i) { /* still recomputed below */
                }
                EXPECT_TRUE(close(d.pL[i], pL[i], 2e-3))
                    << c.scene << " " << techniqueName(tr.st) << " pL[" << i << "] " << d.pL[i] << " vs " << pL[i];
                EXPECT_TRUE(close(d.pE[i], pE[i], 2e-3))
                    << c.scene << " " << techniqueName(tr.st) << " pE[" << i << "] " << d.pE[i] << " vs " << pE[i];
            }
            if (d.k() >= 2) {
                EXPECT_TRUE(close(d.pDirect0, pDirect0, 2e-3)) << techniqueName(tr.st);
            }
            ++densityChecked;
            ++checked;
            if (::testing::Test::HasFailure()) return checked;
        }
    }
    if (integ.usesRecursiveMis()) {
        EXPECT_GT(checked, paths / 4);
    }
    return densityChecked;
}

}  // namespace

class MisIdentities : public ::testing::TestWithParam<std::tuple<std::string, MisHeuristic>> {};

TEST_P(MisIdentities, FullMask) {
    auto [scene, h] = GetParam();
    checkCase({scene, Algorithm::BPT, h, "all", false}, 400);
}

TEST_P(MisIdentities, PathTracingAndLightTracing) {
    auto [scene, h] = GetParam();
    checkCase({scene, Algorithm::PT, h, "all", false}, 300);
    checkCase({scene, Algorithm::LT, h, "all", false}, 300);
}

TEST_P(MisIdentities, FullMaskRussianRoulette) {
    auto [scene, h] = GetParam();
    checkCase({scene, Algorithm::BPT, h, "all", true}, 300);
}

TEST_P(MisIdentities, RandomMasks) {
    auto [scene, h] = GetParam();
    std::mt19937 g(3);
    int checked = 0;
    for (int m = 0; m < 4; ++m) checked += checkCase({scene, Algorithm::BPT, h, randomMask(g, 8), false}, 150);
    EXPECT_GT(checked, 20);
}

INSTANTIATE_TEST_SUITE_P(Cornell, MisIdentities,
                         ::testing::Combine(::testing::Values("cornell-smallvcm", "cornell-smallvcm-diffuse",
                                                              "point-over-plane", "furnace", "furnace:lens=0.1"),
                                            ::testing::Values(MisHeuristic::Balance, MisHeuristic::Power,
                                                              MisHeuristic::Uniform)));
// The classroom scenes with the other light types and specular surfaces: a sun
// and glass (cornell-smallvcm-0), a constant environment (-3), outward sphere
// lights and sharp Phong lobes (veach-mis), a glass caustic (caustic).
INSTANTIATE_TEST_SUITE_P(
    Classroom, MisIdentities,
    ::testing::Combine(::testing::Values("cornell-smallvcm-0", "cornell-smallvcm-3", "veach-mis", "caustic"),
                       ::testing::Values(MisHeuristic::Balance, MisHeuristic::Power, MisHeuristic::Uniform)));

// (1,1) written out: bit for bit explicitWeight's walk over the same densities,
// for random densities over many decades, every heuristic, with and without
// (0,2) and (2,0) enabled, through a lens (pL1 > 0) and a pinhole (pL1 = 0).
TEST(ExplicitWeightLengthOne, SameBitsAsTheWalk) {
    const Scene scene = scenes::loadScene("furnace:lens=0.1", 16, 16);
    std::mt19937 g(5);
    std::uniform_real_distribution<double> decade(-6.0, 6.0);
    auto density = [&] { return std::pow(10.0, decade(g)); };
    int compared = 0, withLens = 0;
    for (const char* mask : {"all", "all,-s0t2", "all,-s2t0", "s1t1"}) {
        const TechniquePlan plan(scene, 3, TechniqueMask::parse(mask, 3));
        for (MisHeuristic h : {MisHeuristic::Balance, MisHeuristic::Power, MisHeuristic::Uniform}) {
            const MisConfig cfg{h};
            for (int n = 0; n < 500; ++n) {
                PathDensities d;
                d.pL = {density(), n % 3 == 0 ? 0.0 : density()};
                d.pE = {n % 5 == 0 ? 0.0 : density(), density()};
                d.delta = {0, 0};
                d.lightPaths = 256.0 * 256.0;
                const double w = explicitWeight(d, 1, cfg, plan);
                EXPECT_EQ(explicitWeightLengthOne(d.pE[0], d.pL[0], d.pE[1], d.pL[1], d.lightPaths, cfg, plan), w)
                    << mask << " " << heuristicName(h) << " pL " << d.pL[0] << " " << d.pL[1] << " pE " << d.pE[0]
                    << " " << d.pE[1];
                ++compared;
                withLens += d.pL[1] > 0.0 && w < 1.0;
            }
        }
    }
    EXPECT_EQ(compared, 4 * 3 * 500);
    EXPECT_GT(withLens, 1000);
}
