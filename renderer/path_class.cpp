#include "path_class.h"
#include <algorithm>

namespace pl {

namespace {
float maxChannel(const Rgb& c) { return std::max(c.x, std::max(c.y, c.z)); }
}  // namespace

VertexClass materialClass(const Material& m) {
    if (m.isSpecular()) return VertexClass::S;
    const bool glossy =
        !isBlack(m.phong) && m.phongExponent >= kGlossyExponent && maxChannel(m.phong) >= maxChannel(m.diffuse);
    return glossy ? VertexClass::G : VertexClass::D;
}

PathClassifier::PathClassifier(const std::vector<Material>& materials) {
    for (const Material& m : materials) classes_.push_back(materialClass(m));
}

// The interior vertices x1 .. x_{k-1} in path order: y1 .. y_{s-1} (t = 0:
// up to y_{s-2}, the lens is xk), then z_{t-1} .. z1 (s = 0: from z_{t-2},
// z_{t-1} is on the light).
template <class F>
void PathClassifier::forEachInterior(const Technique& st, const std::vector<PathVertex>& light,
                                     const std::vector<PathVertex>& eye, F&& f) const {
    const int lastLight = st.t == 0 ? st.s - 2 : st.s - 1;
    for (int i = 1; i <= lastLight; ++i) f(surface(light[size_t(i)]));
    const int firstEye = st.s == 0 ? st.t - 2 : st.t - 1;
    for (int j = firstEye; j >= 1; --j) f(surface(eye[size_t(j)]));
}

bool PathClassifier::matches(const PathExpression& e, const Technique& st, const std::vector<PathVertex>& light,
                             const std::vector<PathVertex>& eye) const {
    int state = e.step(e.start(), VertexClass::L);
    forEachInterior(st, light, eye, [&](VertexClass c) { state = e.step(state, c); });
    return e.accepts(e.step(state, VertexClass::E));
}

std::string PathClassifier::letters(const Technique& st, const std::vector<PathVertex>& light,
                                    const std::vector<PathVertex>& eye) const {
    std::string out = "L";
    forEachInterior(st, light, eye, [&](VertexClass c) { out += vertexClassLetter(c); });
    return out + "E";
}

bool PathClassifier::matchesMerge(const PathExpression& e, const VertexClass* prefix, int n,
                                  const std::vector<PathVertex>& eye, int t) const {
    int state = e.step(e.start(), VertexClass::L);
    for (int i = 0; i < n; ++i) state = e.step(state, prefix[i]);
    for (int j = t - 1; j >= 1; --j) state = e.step(state, surface(eye[size_t(j)]));
    return e.accepts(e.step(state, VertexClass::E));
}

std::string PathClassifier::mergeLetters(const VertexClass* prefix, int n, const std::vector<PathVertex>& eye,
                                         int t) const {
    std::string out = "L";
    for (int i = 0; i < n; ++i) out += vertexClassLetter(prefix[i]);
    for (int j = t - 1; j >= 1; --j) out += vertexClassLetter(surface(eye[size_t(j)]));
    return out + "E";
}

}  // namespace pl
