// Sampling techniques (s,t) of bidirectional path tracing: s light-subpath
// vertices, t eye-subpath vertices, one connecting segment, path length
// k = s + t - 1; k + 2 techniques for each length k (s = 0 .. k+1).
#pragma once
#include <string>
#include <vector>

namespace pl {

class Scene;

struct Technique {
    int s = 0, t = 0;
    // A merging cell (vertex_merging.h): all merges of length k, written {-1, k + 2, true}.
    bool merge = false;
    int k() const { return s + t - 1; }
    bool operator==(const Technique& o) const { return s == o.s && t == o.t && merge == o.merge; }
    static Technique mergeCell(int k) { return {-1, k + 2, true}; }
};
std::string techniqueName(const Technique& st);  // "k2 (s=1,t=2)", "k3 (merge)"
// Short: "(1,2)" for a technique, "m3" (the --techniques item) for the merges of length 3.
std::string techniqueLabel(const Technique& st);

// Which techniques the user switched on. Syntax of parse(): comma separated
// items, each optionally prefixed by '-' (remove): all, none, sN, tN, kN,
// sNtM, and for vertex merging mN (the merges of length N, 2 <= N <= K) and
// m or merge (every merge); kN takes the merges of length N along (e.g.
// "all,-s0t3", "s0,s1" for path tracing's techniques, "all,-m" for VCM
// without its merges). The merge items only matter to PPM, BPM and VCM.
class TechniqueMask {
public:
    TechniqueMask() = default;
    static TechniqueMask all(int maxLength);
    // Throws std::invalid_argument with a one-line message on a bad list.
    static TechniqueMask parse(const std::string& list, int maxLength);
    bool enabled(int s, int t) const;
    void set(int s, int t, bool on);
    // The merges of length k (a merging cell, Technique::mergeCell(k)).
    bool mergeEnabled(int k) const;
    void setMerge(int k, bool on);
    // Either kind: st.merge ? mergeEnabled(st.k()) : enabled(st.s, st.t).
    bool enabled(const Technique& st) const { return st.merge ? mergeEnabled(st.k()) : enabled(st.s, st.t); }
    void set(const Technique& st, bool on) { st.merge ? setMerge(st.k(), on) : set(st.s, st.t, on); }
    bool isAll() const;
    int maxLength() const { return maxLength_; }

private:
    int index(int s, int t) const { return s * (maxLength_ + 2) + t; }
    void setAll(bool on);
    void applyItem(const std::string& item, const std::string& body, bool on);
    int maxLength_ = 0;
    std::vector<unsigned char> bits_;
    std::vector<unsigned char> mergeBits_;  // per k = 0..K (k >= 2 used)
};

// Techniques a scene makes possible, and why the others are left out
// (docs/notation.md, "Impossible techniques"): s = 0 with delta lights only, t = 0 with a pinhole, any
// technique that must connect at a purely specular vertex in a scene with
// only specular surfaces, a directional light connected straight to the camera.
struct TechniqueInfo {
    Technique st;
    bool possible = true;
    bool enabled = true;
    std::string reason;  // why impossible
    int slot = -1;       // index of its technique buffers, -1 when none
};

class TechniquePlan {
public:
    TechniquePlan() = default;
    TechniquePlan(const Scene& scene, int maxLength, const TechniqueMask& mask);

    int maxLength() const { return maxLength_; }
    const std::vector<TechniqueInfo>& all() const { return infos_; }  // k = 1..K, s = 0..k+1
    const TechniqueInfo& info(int s, int t) const { return infos_[index(s, t)]; }
    bool active(int s, int t) const {  // possible and enabled
        const int k = s + t - 1;
        return k >= 1 && k <= maxLength_ && s >= 0 && t >= 0 && active_[size_t(index(s, t))];
    }
    int slot(int s, int t) const { return slots_[size_t(index(s, t))]; }
    int slotCount() const { return int(slotTechniques_.size()); }
    const Technique& slotTechnique(int slot) const { return slotTechniques_[slot]; }
    int maxLightVertices() const { return maxS_; }
    int maxEyeVertices() const { return maxT_; }
    // Path lengths with no active technique (their light is missing: bias).
    std::vector<int> uncoveredLengths() const;
    // Heckbert path classes up to length maxK that no active technique can
    // sample, e.g. "L S D S E" with a point light and a pinhole: every
    // connection would touch a specular vertex or a delta end.
    std::vector<std::string> uncoveredPathClasses(int maxK) const;
    bool pinhole() const { return pinhole_; }
    // Vertex merging: one more slot per length k = 2 .. K for its merges,
    // after the (s,t) slots. A merge covers every path with a non-specular
    // interior vertex.
    // A length the mask switched off gets no slot (mergeEnabled says why).
    void addMergeCells();
    bool mergePossible() const { return hasDiffuse_; }
    bool mergeEnabled(int k) const { return k >= 0 && k < int(mergeMask_.size()) && mergeMask_[size_t(k)]; }
    int mergeSlot(int k) const { return k >= 2 && k < int(mergeSlots_.size()) ? mergeSlots_[size_t(k)] : -1; }
    bool hasMergeCells() const { return !mergeSlots_.empty(); }
    // The slot of a technique or a merging cell, -1 when it has none.
    int slotOf(const Technique& st) const {
        const int k = st.k();
        if (st.merge) return mergeSlot(k);
        return k >= 1 && k <= maxLength_ && st.s >= 0 && st.t >= 0 ? slot(st.s, st.t) : -1;
    }

private:
    // Rows k = 1..K hold k + 2 entries: the offset of row k is sum_{j<k} (j + 2).
    static int index(int s, int t) {
        const int k = s + t - 1;
        return (k - 1) * (k + 4) / 2 + s;
    }
    int maxLength_ = 0, maxS_ = 0, maxT_ = 0;
    bool pinhole_ = true;
    bool hasSpecular_ = false, hasDiffuse_ = false, hittableLight_ = false;
    std::vector<TechniqueInfo> infos_;
    std::vector<unsigned char> active_;  // per index: possible and enabled (compact, for the render loop)
    std::vector<int> slots_;             // per index: technique buffer slot, -1 when none
    std::vector<Technique> slotTechniques_;
    std::vector<int> mergeSlots_;           // per k, -1 when none
    std::vector<unsigned char> mergeMask_;  // per k: the mask's merge bit
};

}  // namespace pl
