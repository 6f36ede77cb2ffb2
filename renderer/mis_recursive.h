// The MIS weights of bidirectional path tracing in O(1) per technique: the
// recursive form of Georgiev, "Implementing Vertex Connection and Merging"
// (tech. report, 2012; [G12] below), without merging, in area measure
// (docs/notation.md, "Recursive MIS weights"). Every subpath vertex carries
//   dVCM - Mis of the density ratio to the nearest technique on its side,
//   dVC  - the same sum for all techniques further away,
// so that a technique's weight w = 1 / (wLight + 1 + wCamera) ([G12] eq. 37;
// Veach's thesis eq. 9.13 for the power heuristic) needs only its two end
// vertices. explicitWeight() in mis.h computes the same numbers from the
// definition; the tests hold the two against each other.
#pragma once
#include "mis.h"
#include "path_vertex.h"
#include "render_settings.h"

namespace pl {

// The techniques a weight sums over: all of BPT, or the algorithm's own set
// (PT has no technique with s >= 2, LT none with t >= 2).
struct TechniqueSet {
    bool withS2 = true;  // techniques with two or more light vertices
    bool withT2 = true;  // techniques with two or more eye vertices
    static TechniqueSet of(Algorithm a) { return {a != Algorithm::PT, a != Algorithm::LT}; }
};

// With vertex merging ([G12] sec. 4) every vertex also carries
//   dVM  - the sums of dVC, normalised for a merge at the vertex instead of a
//          connection from it,
// and the merges at the vertices a recursion passes add Mis(eta), eta =
// pi r^2 N_L, next to dVCM (a merge at x_j has density eta pL[j] times
// connection j's). Without merging misEta = 0 and the BPT numbers are
// unchanged bit for bit.
struct MergeTerms {
    double misEta = 0.0;      // Mis(eta) when merges take part (VCM, BPM), else 0
    bool connections = true;  // connections take part (BPT, VCM; not BPM)
    bool dropEta = false;     // a deliberately wrong variant for tests: dVM without eta
};

class RecursiveMis {
public:
    RecursiveMis(MisConfig mis, TechniqueSet set, double lightPaths) : mis_(mis), set_(set), lightPaths_(lightPaths) {}
    double mis(double x) const { return mis_.mis(x); }
    double lightPaths() const { return lightPaths_; }
    void setMerging(const MergeTerms& m) { vm_ = m; }
    const MergeTerms& merging() const { return vm_; }
    const TechniqueSet& techniques() const { return set_; }
    // Whether v takes part as a merge vertex: a surface vertex that is not purely specular.
    static bool mergeable(const PathVertex& v) { return v.kind == VertexKind::Surface && !v.delta; }

    // A new subpath vertex v after prev ([G12] eqs. 34-36; 53-55 after a
    // specular prev). g turns a solid-angle density at v towards prev into an
    // area density of prev; prevRevW is prev's reverse solid-angle density;
    // m = N_L at the first eye vertex (t <= 1 techniques), 1 elsewhere.
    //   dVCM_i = Mis(m / p_i)
    //   dVC_i  = Mis(g_i / p_i) (dVCM_{i-1} + dVC_{i-1} Mis(prevRevW))
    // With merging ([G12] eqs. 34-36 with their VM terms):
    //   dVC_i = Mis(g_i / p_i) (dVCM_{i-1} + Mis(eta) + dVC_{i-1} Mis(prevRevW))
    //   dVM_i = Mis(g_i / p_i) (dVCM_{i-1} / Mis(eta) + 1 + dVM_{i-1} Mis(prevRevW))
    // the middle terms only when prev is mergeable, dVCM_{i-1} only when connections take part.
    void extend(PathVertex& v, const PathVertex& prev, float g, float prevRevW, double m) const {
        const double gp = mis(double(g) / v.pdfFwd);
        if (prev.delta) {
            v.dVCM = 0.0;
            v.dVC = gp * prev.dVC * mis(prevRevW);
            v.dVM = vm_.misEta > 0.0 ? gp * prev.dVM * mis(prevRevW) : 0.0;
        } else {
            v.dVCM = mis(m / v.pdfFwd);
            const bool merge = vm_.misEta > 0.0 && mergeable(prev);
            const double vc = vm_.connections ? prev.dVCM : 0.0;
            v.dVC = gp * (vc + (merge ? vm_.misEta : 0.0) + prev.dVC * mis(prevRevW));
            v.dVM = vm_.misEta > 0.0 ? gp * (vc / etaDivisor() + (merge ? 1.0 : 0.0) + prev.dVM * mis(prevRevW)) : 0.0;
        }
    }

    // extend() without the far sums, when no technique reads them (no s >= 2
    // for an eye vertex, no t >= 2 for a light vertex): dVCM_i only, dVC_i = dVM_i = 0.
    void extendNearest(PathVertex& v, const PathVertex& prev, double m) const {
        v.dVCM = prev.delta ? 0.0 : mis(m / v.pdfFwd);
        v.dVC = v.dVM = 0.0;
    }

    // The first light vertex y1 after y0 ([G12] eqs. 31-33; 48-50: a delta
    // light cannot be reached by the eye side, dVC = 0). pDirect0: the density
    // of y0 under light sampling from y1.
    void startAtLight(PathVertex& y1, const PathVertex& y0, double pDirect0, float g, bool deltaLight) const {
        y1.dVCM = mis(pDirect0 / (double(y0.pdfFwd) * y1.pdfFwd));
        y1.dVC = deltaLight ? 0.0 : mis(double(g) / (double(y1.pdfFwd) * y0.pdfFwd));
        // dVM_1 = dVC_1 / Mis(eta) (s = 0 normalised for a merge at y1), when connections take part.
        y1.dVM = vm_.misEta > 0.0 && vm_.connections ? y1.dVC / etaDivisor() : 0.0;
    }

    // (0, t): the eye vertex z found a light by itself ([G12] eqs. 42, 43).
    // pDirect: the hit point under light sampling, pEmit: under emission.
    double eyeHitsLight(double pDirect, double pEmit, const PathVertex& z) const {
        const double nearest = mis(pDirect) * z.dVCM;                   // (1, t-1)
        const double further = set_.withS2 ? mis(pEmit) * z.dVC : 0.0;  // s >= 2
        return 1.0 / (1.0 + nearest + further);
    }

    // (s, 0): the light subpath entered the lens at z (a thin lens only).
    // revLens: the camera's direction density towards y_{s-1}.
    double lightHitsLens(double lensPdfA, double revLens, const PathVertex& z) const {
        const double further = set_.withT2 ? z.dVC * mis(revLens) / mis(lightPaths_) : 0.0;  // t >= 2
        return 1.0 / (1.0 + mis(lensPdfA) * (z.dVCM + further));
    }

    // (1, t): next-event estimation at z ([G12] eqs. 44, 45). pE0: the
    // light point's density from z's side, pDirect0: under light sampling,
    // pEmit0 * pL1: z's density from the light side, revZ: z's reverse density.
    double lightSample(double pE0, double pDirect0, double pEmit0, double pL1, double revZ, const PathVertex& z) const {
        const double wLight = mis(pE0 / pDirect0);
        const double wCamera =
            set_.withS2 ? mis(pEmit0 * pL1 / pDirect0) * (z.dVCM + ownMerge(z) + z.dVC * mis(revZ)) : 0.0;
        return 1.0 / (wLight + 1.0 + wCamera);
    }

    // (s, t), s, t >= 2: the connection y - z ([G12] eqs. 40, 41). pEy: y's
    // area density from z's side, pLz: z's from y's side.
    double connection(double pEy, double revY, const PathVertex& y, double pLz, double revZ,
                      const PathVertex& z) const {
        const double wLight = mis(pEy) * (y.dVCM + ownMerge(y) + y.dVC * mis(revY));
        const double wCamera = mis(pLz) * (z.dVCM + ownMerge(z) + z.dVC * mis(revZ));
        return 1.0 / (wLight + 1.0 + wCamera);
    }

    // (s, 1), s >= 2: y splatted to the lens point ([G12] eqs. 46, 47; the
    // thin-lens term t = 0 is PathLab's own). pEy carries no N_L: divided here.
    double cameraSplat(double pEy, double revY, const PathVertex& y, double pLz, double lensPdfA, bool lens) const {
        const double wLight = set_.withT2 ? mis(pEy / lightPaths_) * (y.dVCM + ownMerge(y) + y.dVC * mis(revY)) : 0.0;
        const double wCamera = lens ? mis(pLz / lensPdfA) : 0.0;
        return 1.0 / (wLight + 1.0 + wCamera);
    }

    // The merge of light vertex y and eye vertex z at one point ([G12] eqs.
    // 38, 39): revY is z's BSDF density towards y's previous vertex (times
    // z's continuation), revZ the same at z towards z's previous vertex with
    // y's incoming direction (times y's continuation).
    //   w = 1 / (wLight + 1 + wCamera),  wLight = dVCM_y / Mis(eta) + dVM_y Mis(revY)
    double merge(double revY, double yDVCM, double yDVM, double revZ, const PathVertex& z) const {
        const double vc = vm_.connections ? 1.0 / etaDivisor() : 0.0;
        const double wLight = yDVCM * vc + yDVM * mis(revY);
        const double wCamera = z.dVCM * vc + z.dVM * mis(revZ);
        return 1.0 / (wLight + 1.0 + wCamera);
    }

private:
    // Mis(eta) of the merge at the technique's own end vertex v, when it takes part.
    double ownMerge(const PathVertex& v) const { return vm_.misEta > 0.0 && mergeable(v) ? vm_.misEta : 0.0; }
    double etaDivisor() const { return vm_.dropEta ? 1.0 : vm_.misEta; }

    MergeTerms vm_;
    MisConfig mis_;
    TechniqueSet set_;
    double lightPaths_;
};

}  // namespace pl
