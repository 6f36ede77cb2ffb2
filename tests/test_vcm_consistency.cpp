// Consistency of vertex merging: the bias of a merge and how the radius
// schedule r_i = r_0 i^((alpha - 1) / 2) (renderer/merge_radius.h) makes it vanish.
//
//  - Point light over a plane, closed form. A merge at x with the light
//    vertices within r is a density estimate: its expected value is L
//    averaged over the disc of radius r around x,
//      E[L_r(x)] = rho / pi * (1 / (pi r^2)) * integral_disc E(y) dA(y),
//    with E(y) = I h / (h^2 + |y|^2)^(3/2). After N iterations the image's
//    expectation is the mean of that over r_1 .. r_N. PPM must match this
//    prediction at N = 16 and N = 256 (per pixel and over the region): the
//    bias falls exactly as the schedule says, while the predictions of a
//    fixed radius, of r_i = r_0 i^(alpha - 1) and the unbiased closed form
//    are each rejected by more than 5 standard errors; r_1 = r_0 exactly.
//  - VCM on the diffuse Cornell box and on cornell-smallvcm against a BPT
//    reference: the error falls by the factor the schedule predicts
//    (Knaus and Zwicker 2011); a fixed radius must fail (see below).
#include <gtest/gtest.h>
#include "renderer/merge_radius.h"
#include "renderer/progressive_renderer.h"
#include "renderer/vertex_merging.h"
#include "test_support.h"

using namespace pl;

namespace {

constexpr double kI = 10.0, kH = 1.0, kRho = 0.5;

double irradiance(double x, double y) {
    const double q = kH * kH + x * x + y * y;
    return kI * kH / (q * std::sqrt(q));
}

// Mean irradiance over the disc of radius r whose centre is at distance d from the light's foot point
// (Gauss-Legendre in the disc's radius, the trapezoidal rule in its angle).
double discMean(double d, double r) {
    if (r <= 0.0) return irradiance(d, 0.0);
    static const double node[4] = {0.1834346424956498, 0.5255324099163290, 0.7966664774136267, 0.9602898564975363};
    static const double weight[4] = {0.3626837833783620, 0.3137066458778873, 0.2223810344533745, 0.1012285362903763};
    const int nPhi = 24;  // over the half disc y >= 0 (E is symmetric in y)
    double sum = 0.0;
    for (int k = 0; k < 8; ++k) {
        const double s = 0.5 * r * (1.0 + (k < 4 ? -node[k] : node[k - 4]));
        const double ws = 0.5 * r * weight[k % 4] * s;
        for (int j = 0; j < nPhi; ++j) {
            const double phi = M_PI * (j + 0.5) / nPhi;
            sum += ws * (2.0 * M_PI / nPhi) * irradiance(d + s * std::cos(phi), s * std::sin(phi));
        }
    }
    return sum / (M_PI * r * r);
}

// The expected radiance after the given radii, tabulated over the distance from the foot point.
struct Prediction {
    static constexpr double kStep = 0.01;
    std::vector<double> table;
    explicit Prediction(const std::vector<double>& radii) {
        for (double d = 0.0; d <= 6.0 + kStep; d += kStep) {
            double m = 0.0;
            for (double r : radii) m += discMean(d, r);
            table.push_back(kRho / M_PI * m / double(radii.size()));
        }
    }
    double at(double d) const {
        const double u = d / kStep;
        const size_t i = std::min(size_t(u), table.size() - 2);
        const double f = u - double(i);
        return table[i] * (1.0 - f) + table[i + 1] * f;
    }
    // The pixel's value: the prediction over its footprint (16x16 sub-pixel rays).
    double pixel(const Camera& cam, int px, int py) const {
        double sum = 0.0;
        const int n = 16;
        for (int j = 0; j < n; ++j)
            for (int i = 0; i < n; ++i) {
                CameraRay ray = cam.generateRay(px + (i + 0.5f) / n, py + (j + 0.5f) / n, 0.5f, 0.5f);
                const float t = -ray.lensPoint.z / ray.dir.z;
                const Vec3 p = ray.lensPoint + ray.dir * t;
                sum += at(std::hypot(double(p.x), double(p.y)));
            }
        return sum / (n * n);
    }
};

std::vector<double> radii(double r0, double exponent, int n) {
    std::vector<double> r;
    for (int i = 1; i <= n; ++i) r.push_back(r0 * std::pow(double(i), exponent));
    return r;
}

// The region's pixels (footprint centre within 3 of the foot point) and each
// iteration's own estimate there: a merge uses light vertices that
// neighbouring pixels share, so the pixels are correlated within an
// iteration and only the iterations are independent samples.
struct PlaneSamples {
    std::vector<std::pair<int, int>> pixels;
    std::vector<std::vector<double>> iterations;  // [i][pixel]: iteration i's value
};

PlaneSamples renderPlane(const Scene& scene, const RenderSettings& st, int n) {
    PlaneSamples out;
    for (int y = 0; y < scene.camera.height(); ++y)
        for (int x = 0; x < scene.camera.width(); ++x) {
            CameraRay ray = scene.camera.generateRay(x + 0.5f, y + 0.5f, 0.5f, 0.5f);
            const Vec3 c = ray.lensPoint + ray.dir * (-ray.lensPoint.z / ray.dir.z);
            if (std::hypot(double(c.x), double(c.y)) <= 3.0) out.pixels.push_back({x, y});
        }
    ProgressiveRenderer r(scene, st, false, 2);
    std::vector<double> before(out.pixels.size(), 0.0);
    for (int i = 1; i <= n; ++i) {
        r.renderIteration();
        const Image img = r.film().image();  // the mean of i iterations
        std::vector<double> x(out.pixels.size());
        for (size_t j = 0; j < x.size(); ++j) {
            const double mean = img.at(out.pixels[j].first, out.pixels[j].second).x;
            x[j] = i * mean - (i - 1) * before[j];
            before[j] = mean;
        }
        out.iterations.push_back(std::move(x));
    }
    return out;
}

// Mean and standard error over the first n iterations of a per-iteration statistic.
test::MeanSe overIterations(const PlaneSamples& s, int n, const std::function<double(const std::vector<double>&)>& f) {
    std::vector<double> v;
    for (int i = 0; i < n; ++i) v.push_back(f(s.iterations[size_t(i)]));
    return test::meanSe(v);
}

}  // namespace

// PPM over the plane against the schedule's prediction R. Per pixel: the mean
// squared z-score (each pixel's own standard error over the iterations) below
// 1.5. Over the region, with standard errors from the iterations (the pixels
// are correlated): the summed error within 4 SE, and along the direction from
// R to each wrong prediction W (a fixed radius, r_0 i^(alpha - 1), the unbiased
// closed form) the image sits at lambda = <avg - R, W - R> / |W - R|^2: within
// 4 SE of 0 (R) and more than 5 SE from 1 (W; at N = 16 the closed form only).
// Measured at N = 256: lambda 0.03 +- 0.04 (fixed), -0.08 +- 0.12 (r_0 i^(alpha-1)),
// -0.05 +- 0.08 (closed form): W rejected by 22, 9 and 14 SE.
TEST(MergeBiasOverPlane, FallsAsTheScheduleSays) {
    const double r0 = 0.6, alpha = 0.75;
    Scene scene = scenes::loadScene("point-over-plane:intensity=10,height=1,albedo=0.5", 48, 48);
    RenderSettings st;
    st.algorithm = Algorithm::PPM;
    st.maxLength = 4;
    st.seed = 31;
    st.mergeRadius = r0;
    st.mergeAlpha = alpha;
    const PlaneSamples samples = renderPlane(scene, st, 256);
    const size_t m = samples.pixels.size();
    auto predicted = [&](const std::vector<double>& radii) {
        const Prediction p(radii);
        std::vector<double> e(m);
        for (size_t j = 0; j < m; ++j) e[j] = p.pixel(scene.camera, samples.pixels[j].first, samples.pixels[j].second);
        return e;
    };
    for (int n : {16, 256}) {
        const std::vector<double> right = predicted(radii(r0, 0.5 * (alpha - 1.0), n));
        double z2 = 0.0;
        for (size_t j = 0; j < m; ++j) {
            const test::MeanSe px = overIterations(samples, n, [&](const std::vector<double>& x) { return x[j]; });
            z2 += (px.mean - right[j]) * (px.mean - right[j]) / (px.se * px.se);
        }
        const test::MeanSe sum = overIterations(samples, n, [&](const std::vector<double>& x) {
            double d = 0.0;
            for (size_t j = 0; j < m; ++j) d += x[j] - right[j];
            return d;
        });
        std::printf("N=%d (%zu pixels): schedule mean z^2 %.3f, summed error %.2f se;", n, m, z2 / double(m),
                    sum.mean / sum.se);
        EXPECT_LT(z2 / double(m), 1.5) << n;
        EXPECT_LT(std::abs(sum.mean / sum.se), 4.0) << n;
        const std::pair<const char*, std::vector<double>> wrong[] = {
            {"fixed radius", predicted(radii(r0, 0.0, n))},
            {"r_0 i^(alpha-1)", predicted(radii(r0, alpha - 1.0, n))},
            {"closed form", predicted({0.0})}};
        for (const auto& [name, w] : wrong) {
            double norm2 = 0.0;
            for (size_t j = 0; j < m; ++j) norm2 += (w[j] - right[j]) * (w[j] - right[j]);
            const test::MeanSe lambda = overIterations(samples, n, [&](const std::vector<double>& x) {
                double d = 0.0;
                for (size_t j = 0; j < m; ++j) d += (x[j] - right[j]) * (w[j] - right[j]);
                return d / norm2;
            });
            std::printf(" %s: lambda %.3f +- %.3f;", name, lambda.mean, lambda.se);
            EXPECT_LT(std::abs(lambda.mean), 4.0 * lambda.se) << n << " " << name;
            // After 16 iterations the schedules hardly differ yet (r_16 = 0.71 r_0): only the bias itself must show.
            if (n == 256 || std::string(name) == "closed form") {
                EXPECT_GT(1.0 - lambda.mean, 5.0 * lambda.se) << n << " " << name;
            }
        }
        std::printf("\n");
    }
}

// The schedule's first iterations: r_1 = r_0 (the render's sample index 0 is iteration 1), r_4 = r_0 4^((alpha-1)/2).
TEST(MergeRadiusSchedule, IterationOneHasTheInitialRadius) {
    Scene scene = scenes::loadScene("cornell-smallvcm-diffuse", 8, 8);
    RenderSettings st;
    st.algorithm = Algorithm::VCM;
    st.maxLength = 3;
    st.mergeRadius = 0.2;
    st.mergeAlpha = 0.5;
    BidirectionalIntegrator integ(scene, st);
    VertexMerging merging(scene, st, integ.plan(), 64.0);
    tbb::task_arena arena(1);
    merging.prepare(0, arena);
    EXPECT_DOUBLE_EQ(merging.radius(), 0.2);
    merging.prepare(1, arena);
    EXPECT_DOUBLE_EQ(merging.radius(), 0.2 * std::pow(2.0, -0.25));
    merging.prepare(3, arena);
    EXPECT_DOUBLE_EQ(merging.radius(), 0.2 * std::pow(4.0, -0.25));
}

namespace {

// 4x4-pixel block means of all channels (single pixels' noise averaged down).
std::vector<double> blockMeans(const Image& img) {
    std::vector<double> b;
    for (int by = 0; by + 4 <= img.height; by += 4)
        for (int bx = 0; bx + 4 <= img.width; bx += 4) {
            double d = 0;
            for (int y = by; y < by + 4; ++y)
                for (int x = bx; x < bx + 4; ++x)
                    for (int c = 0; c < 3; ++c) d += img.rgb[(size_t(y) * img.width + x) * 3 + c];
            b.push_back(d / 48.0);
        }
    return b;
}

// The schedule's prediction for MSE(n2) / MSE(n1) (Knaus and Zwicker 2011): the merges' variance falls as
// sum_i r_i^-2 / n^2, their squared bias as (sum_i r_i^2 / n)^2, the connections' variance as 1 / n; the
// slowest of the three bounds the ratio.
double predictedMseRatio(double alpha, int n1, int n2) {
    auto sums = [&](int n) {
        double v = 0, b = 0;
        for (int i = 1; i <= n; ++i) {
            v += std::pow(double(i), 1.0 - alpha);
            b += std::pow(double(i), alpha - 1.0);
        }
        return std::make_pair(v / (double(n) * n), (b / n) * (b / n));
    };
    const auto [v1, b1] = sums(n1);
    const auto [v2, b2] = sums(n2);
    return std::max({v2 / v1, b2 / b1, double(n1) / n2});
}

// The median over blocks of the squared block error: a few blocks that a rare path lit (the same in every
// radius, as it comes from a connection) cannot move it.
double medianSquaredDifference(const std::vector<double>& a, const std::vector<double>& b) {
    std::vector<double> d;
    for (size_t i = 0; i < a.size(); ++i) d.push_back((a[i] - b[i]) * (a[i] - b[i]));
    std::nth_element(d.begin(), d.begin() + d.size() / 2, d.end());
    return d[d.size() / 2];
}

}  // namespace

// VCM against BPT on the diffuse Cornell box and on cornell-smallvcm (32x32, K = 6, the light seen directly
// left out, r_0 = 0.15 of the scene radius): the median squared error of 4x4 block means against a BPT
// reference must fall from 16 to 256 iterations by the schedule's predicted factor (alpha = 2/3: 0.181),
// within half again for the noise of a median over 64 blocks (geometric mean over two seeds), while a fixed
// radius (alpha = 1, the deliberately wrong schedule) keeps its bias and must fail the same check.
class MergeErrorCornell : public ::testing::TestWithParam<const char*> {};

TEST_P(MergeErrorCornell, FallsAtTheScheduleRate) {
    const char* name = GetParam();
    Scene scene = scenes::loadScene(name, 32, 32);
    RenderSettings st;
    st.maxLength = 6;
    st.techniques = "all,-k1";
    st.algorithm = Algorithm::BPT;
    std::vector<double> half[2];
    for (int h = 0; h < 2; ++h) {
        st.seed = 90 + h;
        ProgressiveRenderer ref(scene, st, false, 2);
        for (int i = 0; i < 1024; ++i) ref.renderIteration();
        half[h] = blockMeans(ref.film().image());
    }
    std::vector<double> reference(half[0].size());
    for (size_t i = 0; i < reference.size(); ++i) reference[i] = 0.5 * (half[0][i] + half[1][i]);
    std::printf("%s: reference noise (median) %.2g\n", name, medianSquaredDifference(half[0], half[1]) / 4.0);
    const int n1 = 16, n2 = 256;
    auto errorRatio = [&](double alpha) {
        double logSum = 0.0;
        for (uint64_t seed : {7, 8}) {
            RenderSettings v = st;
            v.algorithm = Algorithm::VCM;
            v.seed = seed;
            v.mergeRadius = 0.15 * scene.bounds().radius;
            v.mergeAlpha = alpha;
            ProgressiveRenderer r(scene, v, false, 2);
            double e[2];
            for (int j = 0; j < 2; ++j) {
                while (r.film().iterations() < uint64_t(j ? n2 : n1)) r.renderIteration();
                e[j] = medianSquaredDifference(blockMeans(r.film().image()), reference);
            }
            std::printf("%s alpha %.2f seed %d: median squared error %.3g at %d, %.3g at %d iterations (ratio %.3f)\n",
                        name, alpha, int(seed), e[0], n1, e[1], n2, e[1] / e[0]);
            logSum += std::log(e[1] / e[0]);
        }
        return std::exp(logSum / 2.0);
    };
    const double predicted = predictedMseRatio(2.0 / 3.0, n1, n2);
    const double shrinking = errorRatio(2.0 / 3.0), fixed = errorRatio(1.0);
    std::printf("%s: ratio %.3f with the schedule, %.3f with a fixed radius; predicted %.3f\n", name, shrinking, fixed,
                predicted);
    EXPECT_LT(shrinking, 1.5 * predicted) << name;
    EXPECT_GT(fixed, 1.5 * predicted) << name << ": a fixed radius must fail";
}

INSTANTIATE_TEST_SUITE_P(Scenes, MergeErrorCornell, ::testing::Values("cornell-smallvcm-diffuse", "cornell-smallvcm"));
