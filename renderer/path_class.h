// The class of every vertex of a path, in Heckbert's letters (path_expression.h):
// x0 is L (on a light), xk is E (the camera), and a surface vertex in between is
// classified by its material:
//   S  mirror or glass (a delta BSDF),
//   G  a Phong lobe with exponent n >= kGlossyExponent that reflects at least as
//      much as the diffuse part (max channel of rho_s >= max channel of rho_d),
//   D  everything else (Lambert, or Lambert with a weak or wide Phong lobe).
#pragma once
#include <string>
#include <vector>
#include "material.h"
#include "path_expression.h"
#include "path_vertex.h"
#include "technique.h"

namespace pl {

constexpr float kGlossyExponent = 10.f;

VertexClass materialClass(const Material& m);

// The classes of a scene's materials, by index, and of the vertices of a
// technique's path x0 .. xk = y0 .. y_{s-1} z_{t-1} .. z0 (s = 0: z_{t-1} is
// x0 on the light; t = 0: the lens vertex is xk; s = 1: the sampled light
// point is x0).
class PathClassifier {
public:
    PathClassifier() = default;
    explicit PathClassifier(const std::vector<Material>& materials);

    VertexClass surface(const PathVertex& v) const {
        return v.material >= 0 && size_t(v.material) < classes_.size() ? classes_[size_t(v.material)] : VertexClass::D;
    }
    // Runs the automaton over the path of technique st.
    bool matches(const PathExpression& e, const Technique& st, const std::vector<PathVertex>& light,
                 const std::vector<PathVertex>& eye) const;
    // The path's letters, e.g. "LDSE".
    std::string letters(const Technique& st, const std::vector<PathVertex>& light,
                        const std::vector<PathVertex>& eye) const;

    // A merged path (vertex_merging.h): L, the stored light prefix's classes
    // y1 .. y_{s-2} (`prefix`, n = s - 2 of them), the merge vertex counted
    // once as z_{t-1} (the BSDF the merge evaluates), z_{t-2} .. z1, E.
    bool matchesMerge(const PathExpression& e, const VertexClass* prefix, int n, const std::vector<PathVertex>& eye,
                      int t) const;
    std::string mergeLetters(const VertexClass* prefix, int n, const std::vector<PathVertex>& eye, int t) const;

private:
    template <class F>
    void forEachInterior(const Technique& st, const std::vector<PathVertex>& light, const std::vector<PathVertex>& eye,
                         F&& f) const;
    std::vector<VertexClass> classes_;
};

}  // namespace pl
