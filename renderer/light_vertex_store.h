// The light vertices of one iteration, for vertex merging: every vertex of
// every light subpath (the merge's MIS weight needs the whole prefix), and a
// k-d tree (nanoflann) over those an eye vertex can merge with: surface
// vertices y1, y2, ... that are not purely specular. The subpaths are added
// in a fixed order, so the tree and every query's order of results are the
// same whatever the number of threads.
#pragma once
#include <cstdint>
#include <memory>
#include <vector>
#include "light_subpath.h"
#include "path_class.h"
#include "vecmath.h"

namespace pl {

struct StoredLightVertex {
    Vec3 p{0.f}, n{0.f};
    Vec3 wi{0.f};        // unit direction towards the previous vertex
    Rgb beta{0.f};       // throughput f / p of y0 .. y_i (the photon's power times N_L)
    float pdfFwd = 0.f;  // as PathVertex
    float pdfRev = 0.f;
    float continuation = 1.f;  // Russian roulette's continuation probability here (1 without it)
    uint32_t path = 0;         // index of its subpath
    uint16_t depth = 0;        // i of y_i
    bool delta = false;
    bool infinite = false;
};

struct StoredLightPath {
    uint32_t first = 0;  // index of y0
    uint32_t count = 0;
    double pDirect0 = 0.0;
    bool deltaLight = false, directional = false;
    uint32_t pixel = 0;  // the pixel (y * width + x) whose light subpath it is (fits the padding)
};

// One thread's share of an iteration's subpaths, in order.
struct LightVertexChunk {
    std::vector<StoredLightVertex> vertices;
    std::vector<StoredLightPath> paths;
    std::vector<VertexClass> classes;  // per vertex: its Heckbert class (path expressions, the inspector)
    void add(const LightSubpath& sp, uint32_t pixel, bool russianRoulette, const PathClassifier& classifier);
    void clear() {
        vertices.clear();
        paths.clear();
        classes.clear();
    }
};

class LightVertexStore {
public:
    LightVertexStore();
    ~LightVertexStore();
    // Replaces the store by the chunks, in their order, and builds the tree.
    void build(const std::vector<LightVertexChunk>& chunks);

    const StoredLightVertex& vertex(uint32_t i) const { return vertices_[i]; }
    const StoredLightPath& path(uint32_t i) const { return paths_[i]; }
    // The class of vertex i (L for y0); the classes of one subpath are contiguous.
    const VertexClass* classes(uint32_t i) const { return classes_.data() + i; }
    size_t vertexCount() const { return vertices_.size(); }
    size_t mergeableCount() const { return mergeable_.size(); }
    // The i-th mergeable vertex (i < mergeableCount()), as an index for vertex().
    uint32_t mergeable(size_t i) const { return mergeable_[i]; }
    size_t bytes() const;  // vertices, subpaths and the tree's index

    // The mergeable vertices within distance r of p, into `out` (in the tree's order).
    void query(const Vec3& p, float r, std::vector<uint32_t>& out) const;

    // nanoflann's dataset interface.
    size_t kdtree_get_point_count() const { return mergeable_.size(); }
    float kdtree_get_pt(size_t i, size_t dim) const { return vertices_[mergeable_[i]].p[int(dim)]; }
    template <class B>
    bool kdtree_get_bbox(B&) const {
        return false;
    }

private:
    struct Tree;

    std::vector<StoredLightVertex> vertices_;
    std::vector<StoredLightPath> paths_;
    std::vector<VertexClass> classes_;
    std::vector<uint32_t> mergeable_;  // indices into vertices_
    std::unique_ptr<Tree> tree_;
};

}  // namespace pl
