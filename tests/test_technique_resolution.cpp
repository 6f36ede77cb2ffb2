// Technique images at thumbnail resolution (sums over factor x factor blocks
// of film pixels) next to full resolution for chosen slots. Identities: the
// weighted thumbnails of all techniques sum to the block means of the final
// image; a slot kept at full resolution has the same bits as when every slot
// is; thumbnails are the block means of the full-resolution images; a slot
// that gains full resolution during a render averages exactly the
// iterations since (the difference of two all-full renders); a slot that
// stays full when the others go to thumbnails keeps its sums; thumbnails are
// the same bits for any thread count (no two threads share a thumbnail row).
#include <gtest/gtest.h>
#include <cstring>
#include "renderer/progressive_renderer.h"
#include "scenes/scene_library.h"
#include "session/render_session.h"

using namespace pl;

namespace {

RenderSettings settings() {
    RenderSettings st;
    st.maxLength = 6;
    return st;
}

TechniqueResolution thumbnailsAnd(int factor, int slots, std::vector<int> full) {
    TechniqueResolution r{factor, std::vector<bool>(size_t(slots), false)};
    for (int s : full) r.full[size_t(s)] = true;
    return r;
}

bool sameBits(const Image& a, const Image& b) {
    return a.width == b.width && a.height == b.height &&
           std::memcmp(a.rgb.data(), b.rgb.data(), a.rgb.size() * sizeof(float)) == 0;
}

double maxRelative(const Image& a, const Image& b) {
    EXPECT_EQ(a.rgb.size(), b.rgb.size());
    double m = 0;
    for (size_t i = 0; i < a.rgb.size() && i < b.rgb.size(); ++i)
        m = std::max(m, std::abs(double(a.rgb[i]) - b.rgb[i]) / (std::abs(double(b.rgb[i])) + 1e-3));
    return m;
}

constexpr auto kWeighted = Film::TechniqueImage::Weighted;
constexpr auto kUnweighted = Film::TechniqueImage::Unweighted;
constexpr auto kWeight = Film::TechniqueImage::Weight;

}  // namespace

TEST(TechniqueResolution, WeightedThumbnailsSumToTheBlockMeansOfTheImage) {
    // 26 = 6 * 4 + 2: partial blocks at the right and bottom.
    for (const char* name : {"cornell-smallvcm", "cornell-smallvcm-0", "cornell-smallvcm-3", "veach-mis", "caustic"}) {
        Scene scene = scenes::loadScene(name, 26, 26);
        ProgressiveRenderer r(scene, settings(), true, 2);
        const int slots = r.integrator().plan().slotCount();
        r.setTechniqueResolution(thumbnailsAnd(4, slots, {}));
        for (int i = 0; i < 4; ++i) r.renderIteration();
        const Film& film = r.film();
        EXPECT_EQ(film.techniqueBytes(), size_t(slots) * 7 * 7 * 8 * sizeof(float)) << name;
        Image blocks = RenderSession::downsample(film.image(), 4), sum(7, 7);
        double energy = 0;
        for (int slot = 0; slot < slots; ++slot) {
            EXPECT_EQ(film.techniqueIterations(slot, 4), 4u);
            EXPECT_EQ(film.techniqueIterations(slot, 1), 0u);  // nothing at full resolution
            Image w = film.techniqueImage(slot, kWeighted, 4);
            ASSERT_EQ(w.width, 7);
            for (size_t i = 0; i < sum.rgb.size(); ++i) sum.rgb[i] += w.rgb[i];
            for (float v : film.techniqueImage(slot, kWeight, 4).rgb) {
                EXPECT_GE(v, 0.f);
                EXPECT_LE(v, 1.f + 1e-6f);
            }
            for (float v : film.techniqueImage(slot, kWeighted).rgb) EXPECT_EQ(v, 0.f);
        }
        for (float v : blocks.rgb) energy += v;
        EXPECT_GT(energy, 0.0) << name;
        EXPECT_LT(maxRelative(sum, blocks), 1e-4) << name;  // float sums in a different order
        // A coarser factor, a multiple of the thumbnails': sums of their blocks.
        Image coarse = RenderSession::downsample(film.image(), 8), sum8(coarse.width, coarse.height);
        for (int slot = 0; slot < slots; ++slot) {
            Image w = film.techniqueImage(slot, kWeighted, 8);
            for (size_t i = 0; i < sum8.rgb.size(); ++i) sum8.rgb[i] += w.rgb[i];
        }
        EXPECT_LT(maxRelative(sum8, coarse), 1e-4) << name;
    }
}

TEST(TechniqueResolution, FullSlotsKeepTheirBitsAndThumbnailsAreTheirBlockMeans) {
    Scene scene = scenes::loadScene("cornell-smallvcm", 30, 30);
    ProgressiveRenderer all(scene, settings(), true, 2), some(scene, settings(), true, 2);
    const TechniquePlan& plan = all.integrator().plan();
    const int s12 = plan.slot(1, 2), s03 = plan.slot(0, 3), s21 = plan.slot(2, 1);
    some.setTechniqueResolution(thumbnailsAnd(3, plan.slotCount(), {s12, s03}));
    for (int i = 0; i < 3; ++i) {
        all.renderIteration();
        some.renderIteration();
    }
    EXPECT_TRUE(sameBits(all.film().image(), some.film().image()));
    for (auto kind : {kWeighted, kUnweighted, kWeight})
        for (int slot : {s12, s03}) {
            EXPECT_TRUE(sameBits(all.film().techniqueImage(slot, kind), some.film().techniqueImage(slot, kind)));
            EXPECT_EQ(some.film().techniqueIterations(slot, 1), 3u);
        }
    const size_t full = 30 * 30 * 8 * sizeof(float), thumbs = size_t(plan.slotCount()) * 10 * 10 * 8 * sizeof(float);
    EXPECT_EQ(some.film().techniqueBytes(), 2 * full + thumbs);
    EXPECT_EQ(all.film().techniqueBytes(), size_t(plan.slotCount()) * full);
    // Thumbnails (from the block sums) against the block means of the full images.
    for (int slot : {s12, s03, s21})
        for (auto kind : {kWeighted, kUnweighted}) {
            Image expect = RenderSession::downsample(all.film().techniqueImage(slot, kind), 3);
            EXPECT_LT(maxRelative(some.film().techniqueImage(slot, kind, 3), expect), 1e-4) << slot;
        }
}

TEST(TechniqueResolution, GainedFullResolutionAveragesTheIterationsSince) {
    Scene scene = scenes::loadScene("cornell-smallvcm-diffuse", 24, 24);
    ProgressiveRenderer all(scene, settings(), true, 2), late(scene, settings(), true, 2);
    const TechniquePlan& plan = all.integrator().plan();
    const int s12 = plan.slot(1, 2);
    late.setTechniqueResolution(thumbnailsAnd(4, plan.slotCount(), {}));
    for (int i = 0; i < 3; ++i) {
        all.renderIteration();
        late.renderIteration();
    }
    const Image at3 = all.film().techniqueImage(s12, kUnweighted);
    late.setTechniqueResolution(thumbnailsAnd(4, plan.slotCount(), {s12}));
    EXPECT_EQ(late.film().techniqueIterations(s12, 1), 0u);
    for (int i = 0; i < 2; ++i) {
        all.renderIteration();
        late.renderIteration();
    }
    EXPECT_EQ(late.film().techniqueIterations(s12, 1), 2u);
    EXPECT_EQ(late.film().techniqueIterations(s12, 4), 5u);  // the thumbnails went on
    // Iterations 3 and 4 alone: (5 * mean over 5 - 3 * mean over 3) / 2.
    const Image at5 = all.film().techniqueImage(s12, kUnweighted), got = late.film().techniqueImage(s12, kUnweighted);
    Image expect(24, 24);
    double energy = 0;
    for (size_t i = 0; i < expect.rgb.size(); ++i) {
        expect.rgb[i] = (5.f * at5.rgb[i] - 3.f * at3.rgb[i]) / 2.f;
        EXPECT_NEAR(got.rgb[i], expect.rgb[i], 1e-4f * (1.f + std::abs(at5.rgb[i]) * 5.f)) << i;
        energy += got.rgb[i];
    }
    EXPECT_GT(energy, 0.0);
    // Dropping it frees its buffer.
    late.setTechniqueResolution(thumbnailsAnd(4, plan.slotCount(), {}));
    EXPECT_EQ(late.film().techniqueBytes(), size_t(plan.slotCount()) * 6 * 6 * 8 * sizeof(float));
    EXPECT_EQ(late.film().techniqueIterations(s12, 1), 0u);
}

// Going from every slot at full resolution to thumbnails keeps a slot that
// stays full with everything it accumulated: the same bits as a render that
// never changed.
TEST(TechniqueResolution, SlotsThatStayFullKeepTheirSums) {
    Scene scene = scenes::loadScene("cornell-smallvcm", 20, 18);
    ProgressiveRenderer all(scene, settings(), true, 2), later(scene, settings(), true, 2);
    const TechniquePlan& plan = all.integrator().plan();
    const int s12 = plan.slot(1, 2), s21 = plan.slot(2, 1);
    for (int i = 0; i < 2; ++i) {
        all.renderIteration();
        later.renderIteration();
    }
    later.setTechniqueResolution(thumbnailsAnd(2, plan.slotCount(), {s12, s21}));
    EXPECT_EQ(later.film().techniqueBytes(),
              2 * 20 * 18 * 8 * sizeof(float) + size_t(plan.slotCount()) * 10 * 9 * 8 * sizeof(float));
    for (int i = 0; i < 2; ++i) {
        all.renderIteration();
        later.renderIteration();
    }
    double energy = 0;
    for (int slot : {s12, s21}) {
        EXPECT_EQ(later.film().techniqueIterations(slot, 1), 4u);
        for (auto kind : {kWeighted, kUnweighted, kWeight})
            EXPECT_TRUE(sameBits(all.film().techniqueImage(slot, kind), later.film().techniqueImage(slot, kind)))
                << slot;
        for (float v : later.film().techniqueImage(slot, kUnweighted).rgb) energy += v;
    }
    EXPECT_GT(energy, 0.0);
    EXPECT_EQ(later.film().techniqueIterations(plan.slot(0, 3), 1), 0u);  // dropped
}

TEST(TechniqueResolution, ThumbnailsAreTheSameBitsForAnyThreadCount) {
    Scene scene = scenes::loadScene("cornell-smallvcm", 40, 37);
    for (int factor : {3, 8}) {
        std::vector<std::vector<Image>> runs;
        for (int threads : {1, 2, 4}) {
            ProgressiveRenderer r(scene, settings(), true, threads);
            const int slots = r.integrator().plan().slotCount();
            r.setTechniqueResolution(thumbnailsAnd(factor, slots, {0}));
            for (int i = 0; i < 3; ++i) r.renderIteration();
            std::vector<Image> images{r.film().image(), r.film().techniqueImage(0, kWeighted)};
            for (int slot = 0; slot < slots; ++slot)
                for (auto kind : {kWeighted, kUnweighted, kWeight})
                    images.push_back(r.film().techniqueImage(slot, kind, factor));
            runs.push_back(std::move(images));
        }
        for (size_t run = 1; run < runs.size(); ++run)
            for (size_t i = 0; i < runs[0].size(); ++i)
                EXPECT_TRUE(sameBits(runs[0][i], runs[run][i]))
                    << "factor " << factor << " run " << run << " image " << i;
    }
}
