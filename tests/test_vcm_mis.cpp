// The MIS weights of vertex connection and merging (mis_vcm.h) on real
// paths of the diffuse Cornell box:
//  - on every path a connection technique produced, and on every path a
//    merge produced, the weights of all connections and merges of the
//    algorithm (VCM, BPM, PPM) sum to 1;
//  - the ratio walk equals the definition from the log densities;
//  - a merge's density is the connection density times eta pL[j] (x0 from
//    emission), and a weight computed without the merges (plain BPT) does
//    not sum to 1 with them: the identity can fail.
#include <gtest/gtest.h>
#include "renderer/path_record.h"
#include "renderer/vertex_merging.h"
#include "test_support.h"

using namespace pl;

namespace {
constexpr int kW = 24, kH = 24;
using test::EyeCapture;

double sumOfWeights(const VcmWeights& w, const PathDensities& d) {
    double sum = 0.0;
    for (int s = 0; s <= d.k() + 1; ++s) sum += w.connection(d, s);
    for (int j = 1; j <= d.k() - 1; ++j) sum += w.merge(d, j);
    return sum;
}

void checkPath(const VcmWeights& w, const PathDensities& d, const char* what) {
    EXPECT_NEAR(sumOfWeights(w, d), 1.0, 1e-6) << what << " k " << d.k();
    for (int s = 0; s <= d.k() + 1; ++s)
        EXPECT_NEAR(w.connection(d, s), w.connectionByDefinition(d, s), 1e-9) << what << " s " << s;
    for (int j = 1; j <= d.k() - 1; ++j)
        EXPECT_NEAR(w.merge(d, j), w.mergeByDefinition(d, j), 1e-9) << what << " j " << j;
}

// Renders a few samples with merging and checks every connection and merge path.
int checkAlgorithm(Algorithm a, MisHeuristic h, bool rr, double radiusFactor, int* merges = nullptr) {
    Scene scene = scenes::loadScene("cornell-smallvcm-diffuse", kW, kH);
    RenderSettings st;
    st.algorithm = a;
    st.heuristic = h;
    st.russianRoulette = rr;
    st.maxLength = 6;
    st.seed = 3;
    st.mergeRadius = radiusFactor * scene.bounds().radius;
    BidirectionalIntegrator integ(scene, st);
    VertexMerging merging(scene, st, integ.plan(), double(kW) * kH);
    integ.setMerging(&merging);
    tbb::task_arena arena(1);
    BidirectionalIntegrator::Scratch sc;
    test::CollectSink sink;
    int paths = 0;
    for (uint64_t it = 0; it < 2; ++it) {
        merging.prepare(it, arena);
        for (int n = 0; n < 40; ++n) {
            const int px = (n * 7 + 3) % kW, py = (n * 5 + int(it)) % kH;
            PathRecord rec;
            integ.sample(px, py, it, sink, sc, &rec);
            for (const TechniqueRecord& tr : rec.techniques) {
                if (!tr.evaluated || isBlack(tr.unweighted) || tr.densities.k() < 1) continue;
                checkPath(merging.weights(), tr.densities, "connection");
                ++paths;
            }
            EyeCapture cap;
            integ.sample(px, py, it, sink, sc, &cap);
            std::vector<uint32_t> found;
            for (int t = 2; t <= int(cap.eye.size()); ++t) {
                const PathVertex& z = cap.eye[size_t(t - 1)];
                if (z.delta || !z.bsdf.valid() || z.kind != VertexKind::Surface) continue;
                merging.store().query(z.p, float(merging.radius()), found);
                for (uint32_t i : found) {
                    const StoredLightVertex& y = merging.store().vertex(i);
                    if (y.depth + t - 1 > st.maxLength) continue;
                    const BsdfEval ez = z.bsdf.evaluate(y.wi);
                    if (isBlack(ez.f)) continue;
                    PathDensities d;
                    merging.fillMergeDensities(d, i, cap.eye, t, ez);
                    checkPath(merging.weights(), d, "merge");
                    if (merges) ++*merges;
                    // p_merge(j) = eta pL[j] p_conn(j) for j >= 2.
                    bool okM, okC;
                    const int j = y.depth;
                    if (j >= 2) {
                        const double lm = merging.weights().mergeDensityLog(d, j, okM);
                        const double lc = techniqueDensityLog(d, j, okC);
                        if (okM && okC) {
                            EXPECT_NEAR(lm - lc, std::log(merging.weights().eta() * d.pL[j]), 1e-6);
                        }
                    }
                    ++paths;
                }
            }
            if (::testing::Test::HasFailure()) return paths;
        }
    }
    return paths;
}
}  // namespace

class VcmMis : public ::testing::TestWithParam<std::tuple<Algorithm, MisHeuristic>> {};

TEST_P(VcmMis, WeightsOfConnectionsAndMergesSumToOne) {
    auto [a, h] = GetParam();
    int merges = 0;
    EXPECT_GT(checkAlgorithm(a, h, false, 0.05, &merges), 100);
    EXPECT_GT(merges, 20);
}

TEST_P(VcmMis, WithRussianRoulette) {
    auto [a, h] = GetParam();
    EXPECT_GT(checkAlgorithm(a, h, true, 0.05), 50);
}

INSTANTIATE_TEST_SUITE_P(All, VcmMis,
                         ::testing::Combine(::testing::Values(Algorithm::VCM, Algorithm::BPM, Algorithm::PPM),
                                            ::testing::Values(MisHeuristic::Balance, MisHeuristic::Power,
                                                              MisHeuristic::Uniform)));

// The identity can fail: BPT's weights alone (no merges) plus the merges' weights exceed 1.
TEST(VcmMis, BptWeightsWithoutMergesDoNotSumToOne) {
    Scene scene = scenes::loadScene("cornell-smallvcm-diffuse", kW, kH);
    RenderSettings st;
    st.algorithm = Algorithm::VCM;
    st.maxLength = 6;
    BidirectionalIntegrator integ(scene, st);
    VcmWeights w(MisConfig{MisHeuristic::Power}, Algorithm::VCM, integ.plan());
    w.setEta(3.14159 * 1e-4 * kW * kH);
    test::CollectSink sink;
    BidirectionalIntegrator::Scratch sc;
    int wrong = 0, n = 0;
    for (int i = 0; i < 40; ++i) {
        PathRecord rec;
        integ.sample(i % kW, (i * 3) % kH, uint64_t(i), sink, sc, &rec);
        for (const TechniqueRecord& tr : rec.techniques) {
            const PathDensities& d = tr.densities;
            if (!tr.evaluated || isBlack(tr.unweighted) || d.k() < 3) continue;
            double sum = 0;
            for (int s = 0; s <= d.k() + 1; ++s) sum += explicitWeight(d, s, MisConfig{}, integ.plan());
            for (int j = 1; j <= d.k() - 1; ++j) sum += w.merge(d, j);
            ++n;
            if (std::abs(sum - 1.0) > 1e-3) ++wrong;
        }
    }
    EXPECT_GT(n, 20);
    EXPECT_GT(wrong, n / 2);
}
