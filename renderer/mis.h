// Multiple importance sampling over the (s,t) techniques (docs/notation.md, "Multiple importance sampling"):
//   w_s(x) = p_s(x)^beta / sum_j p_j(x)^beta,
// the sum over the ENABLED, possible techniques j that could have produced
// the path x. beta = 1 balance, beta = 2 power; "uniform" (naive BPT) is the
// limit beta -> 0 with 0^0 = 0: 1 / (number of such techniques).
//
// Two ways to get the same number:
//   - explicitWeight(): the definition, from every vertex's pair of densities
//     (pL: sampled from the light side, pE: from the eye side), in log space;
//   - the recursive dVCM / dVC quantities (Georgiev 2012) stored on the
//     subpath vertices (mis_recursive.h), O(1) per connection.
#pragma once
#include <cmath>
#include <vector>
#include "technique.h"

namespace pl {

enum class MisHeuristic { Balance, Power, Uniform };
const char* heuristicName(MisHeuristic h);

struct MisConfig {
    MisHeuristic heuristic = MisHeuristic::Power;
    double beta() const {
        return heuristic == MisHeuristic::Balance ? 1.0 : heuristic == MisHeuristic::Power ? 2.0 : 0.0;
    }
    // Mis(x) = x^beta, with 0^0 = 0 for the uniform heuristic.
    double mis(double x) const {
        switch (heuristic) {
        case MisHeuristic::Balance: return x;
        case MisHeuristic::Power: return x * x;
        case MisHeuristic::Uniform: return x > 0.0 ? 1.0 : 0.0;
        }
        return x;
    }
};

// The densities of one full path x0 .. xk (x0 on a light, xk on the camera)
// under every technique. p_j = [x0 density of technique j] * prod_{0<i<j} pL[i]
// * prod_{i>=j} pE[i] * (N_L if t_j <= 1), with the x0 density pDirect0 for
// s = 1, t >= 2 (the light was sampled for the eye vertex) and pL[0] (emission)
// otherwise. Delta (specular) vertices carry discrete probabilities and
// cannot be connected through.
struct PathDensities {
    std::vector<double> pL, pE;        // size k + 1
    std::vector<unsigned char> delta;  // vertex i is purely specular (no connection through it)
    double pDirect0 = 0.0;             // density of x0 under direct light sampling from x1
    double lightPaths = 1.0;           // N_L: light subpaths per eye subpath (every pixel)
    bool lightDirectional = false;     // x0 is a directional light: (1,1) is impossible
    int k() const { return int(pL.size()) - 1; }
};

// Density p_j of technique j (j light vertices) for this path; 0 if it cannot produce it.
double techniqueDensityLog(const PathDensities& d, int j, bool& possible);
// w_s by the definition, re-normalised over the techniques `plan` has active:
// walks from s towards both ends multiplying the ratios p_j / p_{j+1}
// (pbrt-v3 style), so it costs O(distance to the last active technique).
double explicitWeight(const PathDensities& d, int s, const MisConfig& cfg, const TechniquePlan& plan);
// explicitWeight() of technique (1,1) on a path of length k = 1 (the light's
// point y0 seen by the camera point z0), with the same arithmetic on the four
// densities it reads: pE0 = y0 from the eye side, pL0 = y0's emission density,
// pE1 = z0's lens density, pL1 = z0 from y0 (0 for a pinhole). Not for a
// directional light, where (1,1) is impossible.
double explicitWeightLengthOne(double pE0, double pL0, double pE1, double pL1, double lightPaths, const MisConfig& cfg,
                               const TechniquePlan& plan);
// The same from the log densities of every technique, O(k^2): the reference for tests.
double definitionWeight(const PathDensities& d, int s, const MisConfig& cfg, const TechniquePlan& plan);
// All p_j (0 where impossible), for the path inspector. Values can over/underflow
// a double for long specular chains; the log densities are exact.
std::vector<double> techniqueDensities(const PathDensities& d);

}  // namespace pl
