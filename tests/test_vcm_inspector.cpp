// Vertex merging in the path inspector, the technique masks and the path
// filter: identities against the film (the recorded weighted merges of a
// pixel are what its merge images received), the factors multiply to f/p,
// masked merges leave the MIS sums and the film, and --paths keeps a
// merge only when its merged path's class matches.
#include <gtest/gtest.h>
#include <cmath>
#include "renderer/progressive_renderer.h"
#include "renderer/sample_replay.h"
#include "test_support.h"

using namespace pl;

namespace {
RenderSettings settings(Algorithm a, const std::string& techniques = "all", const std::string& paths = "") {
    RenderSettings st;
    st.algorithm = a;
    st.maxLength = 5;
    st.seed = 8;
    st.mergeRadius = 0.3;  // many merges on small images
    st.techniques = techniques;
    st.paths = paths;
    return st;
}

// Per pixel and merge slot, the recorded weighted merges summed in the
// render's order (float, as the film), against the film's merge image after
// one iteration. `skipFirst` drops each pixel's first merge (a wrong variant).
// Returns the pixels that differ; `merges` counts the recorded merges.
int mergeImageMismatches(const Scene& scene, const RenderSettings& st, bool skipFirst, int& merges) {
    ProgressiveRenderer r(scene, st, true, 2);
    r.renderIteration();
    SampleReplay replay(scene, st, 2);
    const TechniquePlan& plan = r.integrator().plan();
    int bad = 0;
    merges = 0;
    for (int y = 0; y < scene.camera.height(); ++y)
        for (int x = 0; x < scene.camera.width(); ++x) {
            PathRecord rec;
            replay.record(x, y, 0, rec);
            merges += int(rec.merges.size());
            for (int k = 2; k <= st.maxLength; ++k) {
                const int slot = plan.mergeSlot(k);
                if (slot < 0) continue;
                Rgb sum(0.f);
                for (size_t i = skipFirst ? 1 : 0; i < rec.merges.size(); ++i)
                    if (rec.merges[i].k == k && rec.merges[i].inClass) sum += rec.merges[i].weighted;
                const Image img = r.film().techniqueImage(slot, Film::TechniqueImage::Weighted);
                if (!(img.at(x, y) == sum)) ++bad;
            }
        }
    return bad;
}

double energy(const Image& img) {
    double e = 0;
    for (float v : img.rgb) e += v;
    return e;
}
}  // namespace

TEST(VcmInspector, RecordedMergesAreWhatTheFilmsMergeImagesReceived) {
    Scene scene = scenes::loadScene("cornell-smallvcm-diffuse", 12, 10);
    for (Algorithm a : {Algorithm::VCM, Algorithm::BPM, Algorithm::PPM}) {
        int merges = 0;
        EXPECT_EQ(mergeImageMismatches(scene, settings(a), false, merges), 0) << algorithmName(a);  // to the bit
        EXPECT_GT(merges, 100) << algorithmName(a);
        EXPECT_GT(mergeImageMismatches(scene, settings(a), true, merges), 0) << "the wrong variant is caught";
    }
}

TEST(VcmInspector, MergeFactorsMultiplyToTheUnweightedValue) {
    Scene scene = scenes::loadScene("cornell-smallvcm-diffuse", 12, 10);
    const RenderSettings st = settings(Algorithm::VCM);
    SampleReplay replay(scene, st, 2);
    const double kernel = 1.0 / (M_PI * 0.3 * 0.3 * 12 * 10);  // 1 / (pi r^2 N_L), r_1 = r_0
    int merges = 0, wrongVariantCaught = 0;
    for (int y = 0; y < 10; y += 3)
        for (int x = 0; x < 12; x += 3) {
            PathRecord rec;
            replay.record(x, y, 0, rec);
            for (const MergeRecord& m : rec.merges) {
                ++merges;
                ASSERT_EQ(m.factors.size(), 4u);
                Rgb product = m.factors[0].value;
                for (size_t i = 1; i < m.factors.size(); ++i) product = product * m.factors[i].value;
                EXPECT_EQ(product, m.unweighted);  // the render's own product, in its order
                if (!(m.factors[0].value * m.factors[1].value * m.factors[2].value == m.unweighted))
                    ++wrongVariantCaught;  // without the kernel
                EXPECT_NEAR(m.kernel, kernel, 1e-6 * kernel);
                EXPECT_EQ(m.radius, 0.3);
                EXPECT_LT(m.distance, m.radius);
                EXPECT_EQ(m.k, m.s + m.t - 2);
                ASSERT_EQ(int(m.light.size()), m.s);
                EXPECT_EQ(m.light.back().p, m.position);
                EXPECT_EQ(m.eyeVertex, "z" + std::to_string(m.t - 1));
                EXPECT_EQ(int(m.pathClass.size()), m.k + 1);  // x0 .. xk, the merge vertex once
                EXPECT_NEAR(m.weight, m.weightExplicit, 1e-5);
                EXPECT_EQ(m.weighted, m.unweighted * float(m.weight));
                EXPECT_EQ(int(m.mergePdfs.size()), m.k + 1);
                EXPECT_GT(m.mergePdfs[size_t(m.s - 1)], 0.0);
            }
        }
    EXPECT_GT(merges, 20);
    EXPECT_EQ(wrongVariantCaught, merges);
}

// Every technique's weight for a recorded path (connections j = 0..k+1, merges
// j = 1..k-1) sums to 1 over the techniques the mask leaves on.
TEST(VcmInspector, WeightsOfTheActiveTechniquesSumToOne) {
    Scene scene = scenes::loadScene("cornell-smallvcm-diffuse", 10, 8);
    struct Case {
        Algorithm a;
        const char* mask;
    };
    const Case cases[] = {{Algorithm::VCM, "all"},           {Algorithm::VCM, "all,-m3"}, {Algorithm::VCM, "all,-m"},
                          {Algorithm::VCM, "all,-s2t2,-m4"}, {Algorithm::VCM, "all,-k3"}, {Algorithm::BPM, "all,-m3"},
                          {Algorithm::BPM, "all"},           {Algorithm::PPM, "all,-m2"}};
    for (const Case& cs : cases) {
        const char* mask = cs.mask;
        const RenderSettings st = settings(cs.a, mask);
        SampleReplay replay(scene, st, 2);
        const VcmWeights& w = replay.merging()->weights();
        int paths = 0, caught = 0;
        auto check = [&](const PathDensities& d) {
            double sum = 0.0, withoutFirst = 0.0;
            for (int j = 0; j <= d.k() + 1; ++j) sum += w.connection(d, j);
            for (int j = 1; j <= d.k() - 1; ++j) sum += w.merge(d, j);
            withoutFirst = sum - w.connection(d, 0) - w.connection(d, 1);
            EXPECT_NEAR(sum, 1.0, 1e-9) << mask << " k " << d.k();
            if (std::abs(withoutFirst - 1.0) > 1e-6) ++caught;
            ++paths;
        };
        for (int y = 0; y < 8; y += 2)
            for (int x = 0; x < 10; x += 2) {
                PathRecord rec;
                replay.record(x, y, 0, rec);
                for (const TechniqueRecord& t : rec.techniques)
                    if (t.densities.k() >= 1 && t.weight > 0) check(t.densities);
                for (const MergeRecord& m : rec.merges) check(m.densities);
                const TechniquePlan& plan = replay.integrator().plan();
                for (const MergeRecord& m : rec.merges) EXPECT_GE(plan.mergeSlot(m.k), 0) << mask;
            }
        EXPECT_GT(paths, cs.a == Algorithm::VCM ? 50 : 10) << mask;
        EXPECT_GT(caught, 0) << mask << ": leaving out s = 0 and 1 is caught";
    }
}

// With every merge masked off, VCM's weights are BPT's explicit ones, to the bit.
TEST(VcmInspector, VcmWithoutMergesIsBptWithExplicitWeights) {
    Scene scene = scenes::loadScene("cornell-smallvcm", 16, 12);
    RenderSettings bptSettings = settings(Algorithm::BPT);
    bptSettings.explicitMis = true;
    ProgressiveRenderer vcm(scene, settings(Algorithm::VCM, "all,-m"), false, 2), bpt(scene, bptSettings, false, 2),
        merging(scene, settings(Algorithm::VCM), false, 2);
    for (int i = 0; i < 2; ++i) {
        vcm.renderIteration();
        bpt.renderIteration();
        merging.renderIteration();
    }
    EXPECT_EQ(vcm.integrator().plan().mergeSlot(3), -1);
    const Image a = vcm.film().image(), b = bpt.film().image(), c = merging.film().image();
    double maxRel = 0.0, maxRelMerging = 0.0;
    for (size_t i = 0; i < a.rgb.size(); ++i) {
        maxRel = std::max(maxRel, std::abs(double(a.rgb[i]) - b.rgb[i]) / (1e-3 + b.rgb[i]));
        maxRelMerging = std::max(maxRelMerging, std::abs(double(c.rgb[i]) - b.rgb[i]) / (1e-3 + b.rgb[i]));
    }
    EXPECT_EQ(a.rgb, b.rgb);  // to the bit: the same ratio walk over the same active techniques
    EXPECT_EQ(maxRel, 0.0);
    EXPECT_GT(maxRelMerging, 1e-2);  // the merges on: a different estimator (the test can tell)
}

// A masked merge length gets no slot, no merge of that length reaches the
// film, and the technique images still sum to the image.
TEST(VcmInspector, MaskedMergeLengthLeavesTheFilm) {
    Scene scene = scenes::loadScene("cornell-smallvcm-diffuse", 12, 10);
    const RenderSettings st = settings(Algorithm::VCM, "all,-m3");
    ProgressiveRenderer r(scene, st, true, 2);
    for (int i = 0; i < 2; ++i) r.renderIteration();
    const TechniquePlan& plan = r.integrator().plan();
    EXPECT_EQ(plan.mergeSlot(3), -1);
    EXPECT_GE(plan.mergeSlot(2), 0);
    EXPECT_GE(plan.mergeSlot(4), 0);
    struct Capture : ContributionSink {
        int merges3 = 0, merges = 0;
        void add(const Contribution& c) override {
            merges += c.merge;
            merges3 += c.merge && c.st.s + c.st.t - 2 == 3;
        }
    } sink;
    SampleReplay replay(scene, st, 2);
    for (int y = 0; y < 10; ++y)
        for (int x = 0; x < 12; ++x) {
            PathRecord rec;
            replay.record(x, y, 1, rec, &sink);
        }
    EXPECT_EQ(sink.merges3, 0);
    EXPECT_GT(sink.merges, 50);
    const Image img = r.film().image();
    std::vector<double> sum(img.rgb.size(), 0.0);
    for (int slot = 0; slot < plan.slotCount(); ++slot) {
        const Image w = r.film().techniqueImage(slot, Film::TechniqueImage::Weighted);
        for (size_t i = 0; i < sum.size(); ++i) sum[i] += w.rgb[i];
    }
    for (size_t i = 0; i < sum.size(); ++i) ASSERT_NEAR(sum[i], img.rgb[i], 1e-4 * (1.0 + img.rgb[i])) << i / 3;
}

// sds: a point light, mirrors and a diffuse floor; the caustic L S S D S E is
// only sampled by merging. --paths of that class keeps it and drops the
// direct light L D S E; a partition of the classes sums to the unfiltered image.
TEST(VcmInspector, PathFilterAppliesToMerges) {
    Scene scene = scenes::loadScene("sds", 24, 18);
    auto render = [&](const std::string& paths) {
        auto r = std::make_unique<ProgressiveRenderer>(scene, settings(Algorithm::VCM, "all", paths), true, 2);
        for (int i = 0; i < 2; ++i) r->renderIteration();
        return r;
    };
    const auto all = render(""), caustic = render("L S S D S E"), rest = render("!(L S S D S E)"),
               overlap = render(".*");
    const TechniquePlan& plan = all->integrator().plan();
    const int k5 = plan.mergeSlot(5);
    EXPECT_GT(energy(caustic->film().techniqueImage(k5, Film::TechniqueImage::Weighted)), 0.0);
    for (int slot = 0; slot < plan.slotCount(); ++slot)
        if (plan.slotTechnique(slot).k() != 5 || !plan.slotTechnique(slot).merge) {
            EXPECT_EQ(energy(caustic->film().techniqueImage(slot, Film::TechniqueImage::Weighted)), 0.0)
                << techniqueName(plan.slotTechnique(slot));
        }
    EXPECT_GT(energy(all->film().techniqueImage(plan.mergeSlot(3), Film::TechniqueImage::Weighted)), 0.0);
    const Image a = all->film().image(), c = caustic->film().image(), r = rest->film().image(),
                o = overlap->film().image();
    double worst = 0.0, worstOverlap = 0.0;
    for (size_t i = 0; i < a.rgb.size(); ++i) {
        worst = std::max(worst, std::abs(double(c.rgb[i]) + r.rgb[i] - a.rgb[i]) / (1e-3 + a.rgb[i]));
        worstOverlap = std::max(worstOverlap, std::abs(double(c.rgb[i]) + o.rgb[i] - a.rgb[i]) / (1e-3 + a.rgb[i]));
    }
    EXPECT_LT(worst, 1e-5);  // float rounding of the per-iteration sums
    EXPECT_GT(worstOverlap, 1e-2) << "an overlapping 'partition' is caught";
    // The inspector's classes agree with the filter.
    SampleReplay replay(scene, settings(Algorithm::VCM, "all", "L S S D S E"), 2);
    int kept = 0;
    for (int y = 0; y < 18; ++y)
        for (int x = 0; x < 24; ++x) {
            PathRecord rec;
            replay.record(x, y, 0, rec);
            for (const MergeRecord& m : rec.merges) {
                EXPECT_EQ(m.inClass, m.pathClass == "LSSDSE") << m.pathClass;
                kept += m.inClass;
            }
        }
    EXPECT_GT(kept, 0);
}
