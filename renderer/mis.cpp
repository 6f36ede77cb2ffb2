#include "mis.h"
#include <limits>

namespace pl {

const char* heuristicName(MisHeuristic h) {
    switch (h) {
    case MisHeuristic::Balance: return "balance";
    case MisHeuristic::Power: return "power";
    case MisHeuristic::Uniform: return "uniform";
    }
    return "?";
}

namespace {
double safeLog(double x) { return x > 0.0 ? std::log(x) : -std::numeric_limits<double>::infinity(); }
}  // namespace

double techniqueDensityLog(const PathDensities& d, int j, bool& possible) {
    const int k = d.k();
    possible = false;
    if (j < 0 || j > k + 1) return -INFINITY;
    // The connecting segment (x_{j-1}, x_j) must not touch a specular vertex.
    if (j >= 1 && j <= k && (d.delta[j - 1] || d.delta[j])) return -INFINITY;
    if (j == 1 && k == 1 && d.lightDirectional) return -INFINITY;
    double logp = 0.0;
    if (j >= 1) logp += safeLog(j == 1 && k >= 2 ? d.pDirect0 : d.pL[0]);
    for (int i = 1; i < j; ++i) logp += safeLog(d.pL[i]);
    for (int i = j; i <= k; ++i) logp += safeLog(d.pE[i]);
    if (k + 1 - j <= 1) logp += std::log(d.lightPaths);
    possible = std::isfinite(logp);
    return logp;
}

namespace {
// Density of x0 under technique j >= 1.
double x0Density(const PathDensities& d, int j) { return j == 1 && d.k() >= 2 ? d.pDirect0 : d.pL[0]; }
double multiplicity(const PathDensities& d, int j) { return d.k() + 1 - j <= 1 ? d.lightPaths : 1.0; }
bool connectable(const PathDensities& d, int j) {
    const int k = d.k();
    if (j >= 1 && j <= k && (d.delta[j - 1] || d.delta[j])) return false;
    return !(j == 1 && k == 1 && d.lightDirectional);
}
double x0OrOne(const PathDensities& d, int j) { return j == 0 ? 1.0 : x0Density(d, j); }
// p_j / p_{j+1} = X0(j) pE[j] M(j) / (X0(j+1) pL[j] M(j+1)), with X0(0) = 1 and no pL[0] factor
// (x0's light-side density is X0). Returned as numerator and denominator.
void ratioParts(const PathDensities& d, int j, double& num, double& den) {
    num = x0OrOne(d, j) * d.pE[j] * multiplicity(d, j);
    den = x0OrOne(d, j + 1) * (j >= 1 ? d.pL[j] : 1.0) * multiplicity(d, j + 1);
}
}  // namespace

double explicitWeight(const PathDensities& d, int s, const MisConfig& cfg, const TechniquePlan& plan) {
    const int k = d.k();
    if (!connectable(d, s)) return 0.0;
    double sum = 1.0, ratio = 1.0;
    double num, den;
    for (int j = s - 1; j >= 0; --j) {  // p_j / p_s, fewer light vertices
        ratioParts(d, j, num, den);
        ratio *= num / den;
        if (!(ratio > 0.0) || !std::isfinite(ratio)) break;
        if (connectable(d, j) && plan.active(j, k + 1 - j)) sum += cfg.mis(ratio);
    }
    ratio = 1.0;
    for (int j = s + 1; j <= k + 1; ++j) {  // p_j / p_s, more light vertices
        ratioParts(d, j - 1, num, den);
        ratio *= den / num;
        if (!(ratio > 0.0) || !std::isfinite(ratio)) break;
        if (connectable(d, j) && plan.active(j, k + 1 - j)) sum += cfg.mis(ratio);
    }
    return 1.0 / sum;
}

// k = 1, s = 1: explicitWeight's two walks have one step each, to j = 0, (0,2),
// and to j = 2, (2,0). The same products and quotients in the same order
// (its factors 1.0 and its multiplicities written out), so the same bits.
double explicitWeightLengthOne(double pE0, double pL0, double pE1, double pL1, double lightPaths, const MisConfig& cfg,
                               const TechniquePlan& plan) {
    double sum = 1.0;
    const double toEye = pE0 / (pL0 * lightPaths);  // p_0 / p_1
    if (toEye > 0.0 && std::isfinite(toEye) && plan.active(0, 2)) sum += cfg.mis(toEye);
    const double toLens = (pL0 * pL1 * lightPaths) / (pL0 * pE1 * lightPaths);  // p_2 / p_1
    if (toLens > 0.0 && std::isfinite(toLens) && plan.active(2, 0)) sum += cfg.mis(toLens);
    return 1.0 / sum;
}

double definitionWeight(const PathDensities& d, int s, const MisConfig& cfg, const TechniquePlan& plan) {
    const int k = d.k();
    bool ok;
    double logPs = techniqueDensityLog(d, s, ok);
    if (!ok) return 0.0;
    double beta = cfg.beta();
    double sum = 0.0;
    for (int j = 0; j <= k + 1; ++j) {
        if (!plan.active(j, k + 1 - j)) continue;
        double logPj = techniqueDensityLog(d, j, ok);
        if (!ok) continue;
        sum += cfg.heuristic == MisHeuristic::Uniform ? 1.0 : std::exp(beta * (logPj - logPs));
    }
    return sum > 0.0 ? 1.0 / sum : 0.0;
}

std::vector<double> techniqueDensities(const PathDensities& d) {
    std::vector<double> out(size_t(d.k() + 2), 0.0);
    for (int j = 0; j <= d.k() + 1; ++j) {
        bool ok;
        double l = techniqueDensityLog(d, j, ok);
        out[j] = ok ? std::exp(l) : 0.0;
    }
    return out;
}

}  // namespace pl
