// The recursive VCM weights (dVCM, dVC, dVM on the subpath vertices,
// mis_recursive.h) against the explicit ones (mis_vcm.h) on real paths:
//  - every connection of VCM (the path record carries both numbers) and
//    every merge of VCM and BPM (the merge's densities filled as the
//    explicit weight does) agree to 1e-6 relative, on diffuse, glossy and
//    specular scenes, area, point, directional and environment lights, a
//    pinhole and a thin lens, with and without Russian roulette, balance
//    and power; the explicit weights sum to 1 over all techniques
//    (test_vcm_mis), so the recursive ones do too;
//  - the recursion with dVM not divided by eta (a deliberately wrong
//    variant) disagrees on most of VCM's merges: the comparison can fail.
#include <gtest/gtest.h>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include "renderer/path_record.h"
#include "renderer/vertex_merging.h"
#include "test_support.h"

using namespace pl;

namespace {
constexpr int kW = 24, kH = 24;
using test::EyeCapture;

struct Case {
    const char* scene;
    Algorithm algorithm;
    MisHeuristic heuristic;
    bool rr;
    bool wrongDvm = false;
};

struct Tally {
    int connections = 0, merges = 0, mismatches = 0;
    double maxRel = 0.0;
    void compare(double recursive, double expl, double tol) {
        const double rel = std::abs(recursive - expl) / std::max(std::abs(expl), 1e-300);
        if (expl == 0.0 && recursive == 0.0) return;
        maxRel = std::max(maxRel, rel);
        if (rel > tol) ++mismatches;
    }
};

// The merges of one eye subpath: the recursive weight as the renderer
// computes it, the explicit one from the merge's densities.
void checkMerges(const VertexMerging& m, const std::vector<PathVertex>& eye, int maxLength, Tally& tally) {
    std::vector<uint32_t> found;
    for (int t = 2; t <= int(eye.size()); ++t) {
        const PathVertex& z = eye[size_t(t - 1)];
        if (z.delta || !z.bsdf.valid() || z.kind != VertexKind::Surface) continue;
        m.store().query(z.p, float(m.radius()), found);
        for (uint32_t i : found) {
            const StoredLightVertex& y = m.store().vertex(i);
            if (y.depth + t - 1 > maxLength) continue;
            const BsdfEval ez = z.bsdf.evaluate(y.wi);
            if (isBlack(ez.f)) continue;
            PathDensities d;
            m.fillMergeDensities(d, i, eye, t, ez);
            tally.compare(m.mergeWeightRecursive(z, ez, i), m.weights().merge(d, y.depth), 1e-6);
            ++tally.merges;
        }
    }
}

Tally run(const Case& c, int samples) {
    Scene scene = scenes::loadScene(c.scene, kW, kH);
    RenderSettings st;
    st.algorithm = c.algorithm;
    st.heuristic = c.heuristic;
    st.russianRoulette = c.rr;
    st.maxLength = 6;
    st.seed = 5;
    st.mergeRadius = 0.05 * scene.bounds().radius;  // many merges on a small image
    BidirectionalIntegrator integ(scene, st);
    VertexMerging merging(scene, st, integ.plan(), double(kW) * kH);
    merging.setWrongDvmWithoutEta(c.wrongDvm);
    integ.setMerging(&merging);
    EXPECT_TRUE(merging.usesRecursiveMis());
    EXPECT_EQ(integ.usesRecursiveMis(), c.algorithm == Algorithm::VCM);
    tbb::task_arena arena(1);
    BidirectionalIntegrator::Scratch sc;
    test::CollectSink sink;
    Tally tally;
    for (uint64_t it = 0; it < 2; ++it) {
        merging.prepare(it, arena);
        for (int n = 0; n < samples; ++n) {
            const int px = (n * 7 + 3) % kW, py = (n * 5 + int(it)) % kH;
            PathRecord rec;
            integ.sample(px, py, it, sink, sc, &rec);
            for (const TechniqueRecord& tr : rec.techniques) {
                if (!tr.evaluated || isBlack(tr.unweighted) || tr.weightRecursive < 0 || tr.weightExplicit < 0)
                    continue;
                if (c.algorithm != Algorithm::VCM) continue;
                tally.compare(tr.weightRecursive, tr.weightExplicit, 1e-6);
                ++tally.connections;
            }
            EyeCapture cap;
            integ.sample(px, py, it, sink, sc, &cap);
            checkMerges(merging, cap.eye, st.maxLength, tally);
        }
    }
    return tally;
}
}  // namespace

class VcmRecursive : public ::testing::TestWithParam<std::tuple<const char*, Algorithm, MisHeuristic, bool>> {};

TEST_P(VcmRecursive, RecursiveWeightsEqualExplicit) {
    auto [scene, a, h, rr] = GetParam();
    const Tally t = run({scene, a, h, rr}, 60);
    EXPECT_EQ(t.mismatches, 0) << scene << " max relative difference " << t.maxRel;
    EXPECT_GT(t.merges, 20) << scene;
    if (a == Algorithm::VCM) {
        EXPECT_GT(t.connections, 50) << scene;
    }
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.3g", t.maxRel);
    RecordProperty("max_relative_difference", buf);
}

INSTANTIATE_TEST_SUITE_P(Scenes, VcmRecursive,
                         ::testing::Combine(::testing::Values("cornell-smallvcm-diffuse", "cornell-smallvcm",
                                                              "cornell-smallvcm-0", "cornell-smallvcm-2",
                                                              "cornell-smallvcm-3", "furnace:lens=0.1"),
                                            ::testing::Values(Algorithm::VCM, Algorithm::BPM),
                                            ::testing::Values(MisHeuristic::Balance, MisHeuristic::Power),
                                            ::testing::Values(false, true)));

// VCM only: among BPM's merges alone eta cancels (every merge has it).
TEST(VcmRecursiveWrong, DvmWithoutEtaIsCaught) {
    for (MisHeuristic h : {MisHeuristic::Balance, MisHeuristic::Power}) {
        const Tally t = run({"cornell-smallvcm-diffuse", Algorithm::VCM, h, false, true}, 60);
        EXPECT_GT(t.merges, 20);
        EXPECT_GT(t.mismatches, t.merges / 2) << "max relative difference " << t.maxRel;
    }
}
