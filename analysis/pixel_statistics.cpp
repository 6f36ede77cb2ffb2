#include "pixel_statistics.h"
#include <algorithm>
#include <cmath>

namespace pl {

namespace {
// Running sums over iterations of X_st,i, U_st,i and X_st,i * X_i.
struct Moments {
    std::vector<double> x, xx, xt, u, uu;
    double t = 0, tt = 0;
    explicit Moments(size_t n) : x(n, 0.0), xx(n, 0.0), xt(n, 0.0), u(n, 0.0), uu(n, 0.0) {}
    void add(const std::vector<double>& xi, const std::vector<double>& ui) {
        double total = 0;
        for (double v : xi) total += v;
        for (size_t j = 0; j < xi.size(); ++j) {
            x[j] += xi[j];
            xx[j] += xi[j] * xi[j];
            xt[j] += xi[j] * total;
            u[j] += ui[j];
            uu[j] += ui[j] * ui[j];
        }
        t += total;
        tt += total * total;
    }
};

// Sample (co)variance from sums: (sum ab - sum a sum b / n) / (n - 1).
double covariance(double ab, double a, double b, double n) { return n > 1 ? (ab - a * b / n) / (n - 1) : 0.0; }

void tagLargest(PixelStatistics& st, const PixelSamples& s, int count) {
    std::vector<int> order(s.contributions.size());
    for (size_t i = 0; i < order.size(); ++i) order[i] = int(i);
    auto value = [&](int i) { return contributionValue(s.contributions[size_t(i)].c.weighted); };
    const size_t m = std::min(order.size(), size_t(std::max(count, 0)));
    std::partial_sort(order.begin(), order.begin() + long(m), order.end(),
                      [&](int a, int b) { return value(a) > value(b) || (value(a) == value(b) && a < b); });
    st.largest.assign(order.begin(), order.begin() + long(m));
}
}  // namespace

PixelStatistics pixelStatistics(const PixelSamples& s, const TechniquePlan& plan, int largestCount) {
    PixelStatistics st;
    st.region = s.region;
    st.iterations = s.iterations;
    st.heuristic = s.settings.heuristic;
    const size_t slots = size_t(plan.slotCount());
    st.techniques.resize(slots);
    for (size_t j = 0; j < slots; ++j) {
        st.techniques[j].slot = int(j);
        st.techniques[j].st = plan.slotTechnique(int(j));
    }
    const double pixels = double(s.region.pixels()), n = double(s.iterations);
    Moments m(slots);
    std::vector<double> xi(slots), ui(slots);
    std::vector<double> mean(slots * 3, 0.0);
    size_t i = 0;
    for (int it = 0; it < s.iterations; ++it) {
        std::fill(xi.begin(), xi.end(), 0.0);
        std::fill(ui.begin(), ui.end(), 0.0);
        for (; i < s.contributions.size() && s.contributions[i].sample == uint64_t(it); ++i) {
            const Contribution& c = s.contributions[i].c;
            if (c.slot < 0 || size_t(c.slot) >= slots) continue;
            TechniqueStatistics& t = st.techniques[size_t(c.slot)];
            const double v = contributionValue(c.weighted);
            xi[size_t(c.slot)] += v / pixels;
            ui[size_t(c.slot)] += contributionValue(c.unweighted) / pixels;
            for (int ch = 0; ch < 3; ++ch) mean[size_t(c.slot) * 3 + size_t(ch)] += c.weighted[ch];
            if (!isBlack(c.weighted) || !isBlack(c.unweighted)) ++t.count;
            if (t.maxIndex < 0 || v > t.max) {
                t.max = v;
                t.maxIndex = int(i);
            }
        }
        m.add(xi, ui);
    }
    const double varTotal = covariance(m.tt, m.t, m.t, n);
    for (size_t j = 0; j < slots && n > 0; ++j) {
        TechniqueStatistics& t = st.techniques[j];
        t.mean = Rgb(float(mean[j * 3] / (n * pixels)), float(mean[j * 3 + 1] / (n * pixels)),
                     float(mean[j * 3 + 2] / (n * pixels)));
        t.value = m.x[j] / n;
        t.variance = covariance(m.xx[j], m.x[j], m.x[j], n);
        t.share = varTotal > 0 ? covariance(m.xt[j], m.x[j], m.t, n) / varTotal : 0.0;
        t.unweighted = m.u[j] / n;
        t.unweightedStdError = std::sqrt(std::max(0.0, covariance(m.uu[j], m.u[j], m.u[j], n)) / n);
    }
    st.value = n > 0 ? m.t / n : 0.0;
    st.variance = varTotal;
    Rgb sum(0.f);
    for (int y = s.region.y; y < s.region.y + s.region.height; ++y)
        for (int x = s.region.x; x < s.region.x + s.region.width; ++x) {
            st.pixels.push_back(filmValue(s, x, y));
            sum += st.pixels.back();
        }
    st.total = st.pixels.size() == 1 ? st.pixels[0] : sum / float(pixels);
    tagLargest(st, s, largestCount);
    return st;
}

}  // namespace pl
