// MIS over vertex connections and vertex merges (Georgiev et al. 2012,
// "Light transport simulation with vertex connection and merging", sec. 4-5;
// docs/vcm.md). A path x0 .. xk has the connection techniques j = 0 .. k+1
// of BPT (j light vertices, mis.h) and one merging technique per interior
// vertex x_j, 1 <= j <= k-1, that is not purely specular: the light subpath
// reaches x_j (j + 1 light vertices), the eye subpath reaches it too, and
// the two are merged within the radius r. Its density is
//   p_merge(j) = eta * prod_{i<=j} pL[i] * prod_{i>=j} pE[i],  eta = pi r^2 N_L
// (the kernel's area times the N_L light subpaths it merges with), i.e. the
// connection technique j's density times eta pL[j] (x0 from emission).
//
// Which techniques take part depends on the algorithm:
//   VCM - every active connection and every merge, the usual heuristic;
//   BPM - the merges, the heuristic among them; the eye subpath finding a
//         light (s = 0) only for paths no merge can produce (L S* E);
//   PPM - one merge, at the first non-specular eye vertex (weight 1), and
//         s = 0 for the paths without one, as BPM.
// Only the techniques of the plan take part: a connection the mask switched
// off, or the merges of a length it switched off (TechniqueMask, mN), are
// left out of every sum (for BPM and PPM, s = 0 then takes those paths).
#pragma once
#include "mis.h"
#include "render_settings.h"
#include "technique.h"

namespace pl {

class VcmWeights {
public:
    VcmWeights(MisConfig mis, Algorithm algorithm, const TechniquePlan& plan)
        : mis_(mis), algorithm_(algorithm), plan_(&plan) {}
    void setEta(double eta) { eta_ = eta; }  // pi r^2 N_L of this iteration
    double eta() const { return eta_; }
    Algorithm algorithm() const { return algorithm_; }

    // Weight of connection technique s (s light vertices) for the path d.
    double connection(const PathDensities& d, int s) const;
    // Weight of the merge at vertex x_j.
    double merge(const PathDensities& d, int j) const;
    // The same two by the definition, w = p^beta / sum_i p_i^beta over the
    // log densities of every technique: the reference for tests.
    double connectionByDefinition(const PathDensities& d, int s) const;
    double mergeByDefinition(const PathDensities& d, int j) const;

    // Whether the algorithm merges at x_j of this path.
    bool merges(const PathDensities& d, int j) const;
    // log p_merge(j); possible is false when the merge cannot produce the path.
    double mergeDensityLog(const PathDensities& d, int j, bool& possible) const;

private:
    bool connects(const PathDensities& d, int s) const;  // connection s takes part in the MIS
    double weigh(const PathDensities& d, int base, bool merge) const;
    double byDefinition(const PathDensities& d, int index, bool merge) const;

    MisConfig mis_;
    Algorithm algorithm_;
    const TechniquePlan* plan_;
    double eta_ = 1.0;
};

// Whether x_j is an interior, non-specular vertex (a merge is possible there).
inline bool mergeableVertex(const PathDensities& d, int j) { return j >= 1 && j <= d.k() - 1 && !d.delta[j]; }

}  // namespace pl
