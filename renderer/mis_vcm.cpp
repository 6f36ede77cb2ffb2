#include "mis_vcm.h"
#include <limits>

namespace pl {

namespace {

double safeLog(double x) { return x > 0.0 ? std::log(x) : -std::numeric_limits<double>::infinity(); }
bool anyMergeable(const PathDensities& d) {
    for (int j = 1; j <= d.k() - 1; ++j)
        if (!d.delta[j]) return true;
    return false;
}
// The first non-specular vertex from the eye: the largest mergeable j, or -1.
int firstFromEye(const PathDensities& d) {
    for (int j = d.k() - 1; j >= 1; --j)
        if (!d.delta[j]) return j;
    return -1;
}
double x0Density(const PathDensities& d, int j) { return j == 1 && d.k() >= 2 ? d.pDirect0 : d.pL[0]; }
double multiplicity(const PathDensities& d, int j) { return d.k() + 1 - j <= 1 ? d.lightPaths : 1.0; }
double x0OrOne(const PathDensities& d, int j) { return j == 0 ? 1.0 : x0Density(d, j); }
// p_conn(j) / p_conn(j+1) as numerator and denominator (as in mis.cpp).
void ratioParts(const PathDensities& d, int j, double& num, double& den) {
    num = x0OrOne(d, j) * d.pE[j] * multiplicity(d, j);
    den = x0OrOne(d, j + 1) * (j >= 1 ? d.pL[j] : 1.0) * multiplicity(d, j + 1);
}

}  // namespace

bool VcmWeights::merges(const PathDensities& d, int j) const {
    if (!mergeableVertex(d, j) || plan_->mergeSlot(d.k()) < 0) return false;  // the mask's merges of length k
    return algorithm_ != Algorithm::PPM || j == firstFromEye(d);
}

bool VcmWeights::connects(const PathDensities& d, int s) const {
    const int k = d.k();
    if (!plan_->active(s, k + 1 - s)) return false;
    if (s >= 1 && s <= k && (d.delta[s - 1] || d.delta[s])) return false;
    return !(s == 1 && k == 1 && d.lightDirectional);
}

double VcmWeights::mergeDensityLog(const PathDensities& d, int j, bool& possible) const {
    possible = false;
    if (!mergeableVertex(d, j)) return -INFINITY;
    double logp = std::log(eta_);
    for (int i = 0; i <= j; ++i) logp += safeLog(d.pL[i]);
    for (int i = j; i <= d.k(); ++i) logp += safeLog(d.pE[i]);
    possible = std::isfinite(logp);
    return logp;
}

// The ratio walk of explicitWeight (mis.cpp) from connection technique
// `base`, adding each merge j as p_merge(j) / p_conn(j) = eta pL[j] (times
// pL[0] / pDirect0 for j = 1, whose connection samples x0 from x1).
double VcmWeights::weigh(const PathDensities& d, int base, bool merge) const {
    const int k = d.k();
    auto mergeRatio = [&](int j) { return eta_ * d.pL[j] * (j == 1 && k >= 2 ? d.pL[0] / d.pDirect0 : 1.0); };
    auto term = [&](int j, double ratio) {
        double sum = connects(d, j) ? mis_.mis(ratio) : 0.0;
        if (algorithm_ == Algorithm::VCM && merges(d, j)) sum += mis_.mis(ratio * mergeRatio(j));
        return sum;
    };
    const double self = merge ? mis_.mis(mergeRatio(base)) : 1.0;
    if (!(self > 0.0) || !std::isfinite(self)) return 0.0;
    double sum = term(base, 1.0), ratio = 1.0, num, den;
    for (int j = base - 1; j >= 0; --j) {  // fewer light vertices
        ratioParts(d, j, num, den);
        ratio *= num / den;
        if (!(ratio > 0.0) || !std::isfinite(ratio)) break;
        sum += term(j, ratio);
    }
    ratio = 1.0;
    for (int j = base + 1; j <= k + 1; ++j) {  // more light vertices
        ratioParts(d, j - 1, num, den);
        ratio *= den / num;
        if (!(ratio > 0.0) || !std::isfinite(ratio)) break;
        sum += term(j, ratio);
    }
    return sum > 0.0 ? self / sum : 0.0;
}

double VcmWeights::connection(const PathDensities& d, int s) const {
    if (algorithm_ != Algorithm::VCM) {  // s = 0 takes the paths no active merge produces
        const bool merged = anyMergeable(d) && plan_->mergeSlot(d.k()) >= 0;
        return s == 0 && !merged && connects(d, 0) ? 1.0 : 0.0;
    }
    if (!connects(d, s)) return 0.0;
    return weigh(d, s, false);
}

double VcmWeights::merge(const PathDensities& d, int j) const {
    if (!merges(d, j)) return 0.0;
    if (algorithm_ == Algorithm::PPM) return 1.0;
    if (algorithm_ == Algorithm::VCM) return weigh(d, j, true);
    // BPM: p_merge(i) / p_merge(j) = prod of the light-side over eye-side ratios between them.
    double sum = 1.0;
    for (int i = 1; i <= d.k() - 1; ++i) {
        if (i == j || !merges(d, i)) continue;
        bool a, b;
        const double logRatio = mergeDensityLog(d, i, a) - mergeDensityLog(d, j, b);
        if (a && b) sum += mis_.mis(std::exp(logRatio));
    }
    return 1.0 / sum;
}

double VcmWeights::byDefinition(const PathDensities& d, int index, bool merge) const {
    const int k = d.k();
    bool ok;
    const double logSelf = merge ? mergeDensityLog(d, index, ok) : techniqueDensityLog(d, index, ok);
    if (!ok) return 0.0;
    double sum = 0.0;
    auto add = [&](double logp) {
        sum += mis_.heuristic == MisHeuristic::Uniform ? 1.0 : std::exp(mis_.beta() * (logp - logSelf));
    };
    for (int j = 0; j <= k + 1; ++j) {
        if (algorithm_ == Algorithm::VCM && connects(d, j)) {
            const double l = techniqueDensityLog(d, j, ok);
            if (ok) add(l);
        }
        if (merges(d, j)) {
            const double l = mergeDensityLog(d, j, ok);
            if (ok) add(l);
        }
    }
    return sum > 0.0 ? 1.0 / sum : 0.0;
}

double VcmWeights::connectionByDefinition(const PathDensities& d, int s) const {
    if (algorithm_ != Algorithm::VCM) return connection(d, s);  // an indicator, no densities
    return connects(d, s) ? byDefinition(d, s, false) : 0.0;
}

double VcmWeights::mergeByDefinition(const PathDensities& d, int j) const {
    if (!merges(d, j)) return 0.0;
    if (algorithm_ == Algorithm::PPM) return 1.0;
    return byDefinition(d, j, true);
}

}  // namespace pl
