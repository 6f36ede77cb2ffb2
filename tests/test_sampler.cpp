// The samplers (renderer/sampler.h).
//  - independent: exactly the counter-based streams of rng.h, so every image
//    and reference made before the Sobol sampler keeps its meaning;
//  - sobol: every 2D request of one pixel is a (0,2)-sequence after
//    scrambling (each aligned block of 2^m samples puts exactly one point in
//    every elementary interval of area 2^-m), every 1D request is stratified,
//    and values are a pure function of (seed, pixel, sample, stream, request);
//  - unbiased: independent scrambles (seeds) are independent replicates of
//    the same randomised QMC estimator, so their mean is tested against the
//    furnace's closed form in standard errors of the replicates;
//  - fast and the same: the scrambles the sampler runs (in the bit-reversed
//    domain, dimension 1 from byte tables) give the definitions' bits (the
//    Sampler's own bit-reversed index is covered by the net tests below);
//  - useful: on direct light, the replicates' variance falls well below the
//    independent sampler's at the same number of samples.
#include <gtest/gtest.h>
#include <cmath>
#include <cstdio>
#include <vector>
#include "renderer/progressive_renderer.h"
#include "renderer/sampler.h"
#include "scenes/scene_library.h"

using namespace pl;

namespace {

// Every elementary interval [a 2^-i, (a+1) 2^-i) x [b 2^-j, (b+1) 2^-j),
// i + j = m, holds exactly one of the 2^m points.
bool isNet(const std::vector<Vec2>& pts, int m) {
    for (int i = 0; i <= m; ++i) {
        const int j = m - i;
        std::vector<int> count(size_t(1) << m, 0);
        for (const Vec2& p : pts) {
            const int a = int(std::ldexp(p.x, i)), b = int(std::ldexp(p.y, j));
            if (++count[size_t((a << j) | b)] > 1) return false;
        }
    }
    return true;
}

std::vector<Vec2> requestPoints(uint64_t seed, uint64_t pixel, Stream stream, int request, uint32_t first, int n) {
    std::vector<Vec2> pts;
    for (uint32_t i = first; i < first + uint32_t(n); ++i) {
        Sampler s(SamplerKind::Sobol, seed, pixel, i, stream);
        for (int d = 0; d < request; ++d) (void)s.next2D();
        pts.push_back(s.next2D());
    }
    return pts;
}

}  // namespace

TEST(Sampler, IndependentIsTheCounterStream) {
    for (uint64_t i : {0ull, 1ull, 99ull}) {
        Sampler s(SamplerKind::Independent, 7, 1234, i, Stream::Light);
        CounterRng r(7, 1234, i, Stream::Light);
        for (int d = 0; d < 20; ++d) {
            if (d % 3 == 0) {
                const Vec2 u = s.next2D();
                const float a = r.next(), b = r.next();
                EXPECT_EQ(u.x, a);
                EXPECT_EQ(u.y, b);
            } else {
                EXPECT_EQ(s.next(), r.next());
            }
        }
    }
}

TEST(Sampler, SobolFastScramblesAreTheDefinitions) {
    CounterRng rng(7, 0, 0, Stream::Eye);
    int tableWrong = 0, pointWrong = 0, pairWrong = 0;
    for (uint32_t n = 0; n < (1u << 16); ++n) {
        // Small indices (the samples of a render) and arbitrary 32-bit ones.
        const uint32_t index = n < 4096 ? n : uint32_t(rng.nextU64()), seed = uint32_t(rng.nextU64());
        tableWrong += sobol::sobolDimension1Reversed(index) != sobol::reverseBits(sobol::sobolDimension1(index));
        const uint32_t reversed = sobol::reverseBits(index);
        pointWrong += sobol::scrambled1D(reversed, seed) != sobol::pointByDefinition(index, seed);
        const Vec2 fast = sobol::scrambled2D(reversed, seed), slow = sobol::pairByDefinition(index, seed);
        pairWrong += fast.x != slow.x || fast.y != slow.y;
    }
    // Every table entry: an index with one non-zero byte.
    for (uint32_t b = 0; b < 4; ++b)
        for (uint32_t v = 1; v < 256; ++v) {
            const uint32_t index = v << (8 * b);
            tableWrong += sobol::sobolDimension1Reversed(index) != sobol::reverseBits(sobol::sobolDimension1(index));
        }
    EXPECT_EQ(tableWrong, 0);
    EXPECT_EQ(pointWrong, 0);
    EXPECT_EQ(pairWrong, 0);
}

TEST(Sampler, SobolPairsAreZeroTwoSequences) {
    const int mMax = 10;
    for (uint64_t pixel : {0ull, 17ull, 40961ull})
        for (Stream stream : {Stream::Eye, Stream::Light, Stream::Connect})
            for (int request : {0, 1, 6}) {
                for (int m = 1; m <= mMax; ++m)
                    for (uint32_t block = 0; block < 3; ++block) {
                        const int n = 1 << m;
                        auto pts = requestPoints(3, pixel, stream, request, block * uint32_t(n), n);
                        EXPECT_TRUE(isNet(pts, m))
                            << "pixel " << pixel << " request " << request << " m " << m << " block " << block;
                    }
            }
}

TEST(Sampler, SobolSinglesAreStratified) {
    for (uint64_t pixel : {5ull, 777ull})
        for (int m = 1; m <= 12; ++m) {
            std::vector<int> count(size_t(1) << m, 0);
            for (uint32_t i = 0; i < (1u << m); ++i) {
                Sampler s(SamplerKind::Sobol, 11, pixel, i, Stream::Eye);
                (void)s.next2D();
                ++count[size_t(std::ldexp(s.next(), m))];
            }
            for (int c : count) ASSERT_EQ(c, 1) << "pixel " << pixel << " m " << m;
        }
}

TEST(Sampler, SobolIsAPureFunctionAndDecorrelated) {
    Sampler a(SamplerKind::Sobol, 1, 10, 3, Stream::Eye), b(SamplerKind::Sobol, 1, 10, 3, Stream::Eye);
    Sampler otherPixel(SamplerKind::Sobol, 1, 11, 3, Stream::Eye), otherSeed(SamplerKind::Sobol, 2, 10, 3, Stream::Eye);
    int samePixel = 0, sameSeed = 0;
    for (int d = 0; d < 32; ++d) {
        const float v = a.next();
        EXPECT_EQ(v, b.next());
        samePixel += v == otherPixel.next();
        sameSeed += v == otherSeed.next();
    }
    EXPECT_LT(samePixel, 2);
    EXPECT_LT(sameSeed, 2);
    // Requests of one sample do not repeat each other (no shared scramble).
    Sampler c(SamplerKind::Sobol, 1, 10, 0, Stream::Eye);
    const Vec2 first = c.next2D(), second = c.next2D();
    EXPECT_NE(first.x, second.x);
}

namespace {

// Mean over the image's pixels and colour channels.
double imageMean(const Image& img) {
    double sum = 0;
    for (float v : img.rgb) sum += v;
    return sum / double(img.rgb.size());
}

Image render(const Scene& scene, RenderSettings st, int spp) {
    ProgressiveRenderer r(scene, st, false, 2);
    for (int i = 0; i < spp; ++i) r.renderIteration();
    return r.film().image();
}

}  // namespace

// Closed form of the furnace (test_furnace.cpp): L = Le (1 - rho^K) / (1 - rho).
// 16 replicates of 8 spp (LT: 64) on 12x12 pixels; 4 replicate standard
// errors are the tolerance, and the test asserts that they are below 4% of
// the value, so any bias above 4% fails it.
TEST(Sampler, SobolIsUnbiasedOnTheFurnace) {
    const double rho = 0.6, Le = 1.5;
    const int K = 5;
    const double expected = Le * (1.0 - std::pow(rho, K)) / (1.0 - rho);
    Scene scene = scenes::loadScene("furnace:albedo=0.6,emission=1.5", 12, 12);
    for (Algorithm algo : {Algorithm::PT, Algorithm::LT, Algorithm::BPT}) {
        RenderSettings st;
        st.algorithm = algo;
        st.maxLength = K;
        st.sampler = SamplerKind::Sobol;
        const int R = 16;
        double sum = 0, sum2 = 0;
        for (int r = 0; r < R; ++r) {
            st.seed = 100 + uint64_t(r);
            const double m = imageMean(render(scene, st, algo == Algorithm::LT ? 64 : 8));
            sum += m;
            sum2 += m * m;
        }
        const double mean = sum / R, var = std::max(0.0, (sum2 / R - mean * mean) * R / (R - 1));
        const double se = std::sqrt(var / R);
        EXPECT_NEAR(mean, expected, 4 * se + 1e-6 * expected) << algorithmName(algo) << " se " << se;
        std::printf("%s: mean %.6f expected %.6f se %.2e\n", algorithmName(algo), mean, expected, se);
        EXPECT_LT(se, 0.01 * expected) << "the test would be too weak to detect a 4% bias";
    }
}

// Direct light from the Cornell box's area light (k <= 2): per pixel, the
// variance over 8 independent replicates (seeds) of a 16 spp render. QMC
// stratifies the pixel and light samples, so its mean variance is at most
// half the independent sampler's (measured ratio: 0.08).
TEST(Sampler, SobolReducesVarianceOfDirectLight) {
    Scene scene = scenes::loadScene("cornell-smallvcm-diffuse", 24, 24);
    auto meanPixelVariance = [&](SamplerKind kind) {
        RenderSettings st;
        st.algorithm = Algorithm::PT;
        st.maxLength = 2;
        st.sampler = kind;
        const int R = 8;
        std::vector<Image> reps;
        for (int r = 0; r < R; ++r) {
            st.seed = 500 + uint64_t(r);
            reps.push_back(render(scene, st, 16));
        }
        double total = 0;
        for (size_t i = 0; i < reps[0].rgb.size(); ++i) {
            double s = 0, s2 = 0;
            for (const Image& img : reps) {
                s += img.rgb[i];
                s2 += double(img.rgb[i]) * img.rgb[i];
            }
            total += (s2 - s * s / R) / (R - 1);
        }
        return total / double(reps[0].rgb.size());
    };
    const double independent = meanPixelVariance(SamplerKind::Independent);
    const double sobol = meanPixelVariance(SamplerKind::Sobol);
    ASSERT_GT(independent, 0.0);
    EXPECT_LT(sobol, 0.5 * independent) << "sobol " << sobol << " independent " << independent;
    std::printf("mean pixel variance: sobol %.3e independent %.3e (ratio %.2f)\n", sobol, independent,
                sobol / independent);
}
