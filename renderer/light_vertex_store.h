// The light vertices of one iteration, for vertex merging: every vertex of
// every light subpath (the merge's MIS weight needs the whole prefix), and
// k-d trees (nanoflann) over those an eye vertex can merge with: surface
// vertices y1, y2, ... that are not purely specular. The mergeable vertices
// are split by median cuts into kParts spatial parts, one tree each, built in
// parallel; each tree's points are copied into its leaves' order, so a query
// reads contiguous positions. The subpaths are added in a fixed order and the
// number of parts is fixed, so the trees and every query's order of results
// are the same whatever the number of threads.
#pragma once
#include <cstdint>
#include <memory>
#include <vector>
#include "light_subpath.h"
#include "path_class.h"
#include "path_vertex.h"
#include "vecmath.h"

namespace pl {

// Enough of a PathVertex to merge with it and to connect to it: the BSDF
// is rebuilt from the material, the normals and wi (VertexMerging::lightSubpath).
struct StoredLightVertex {
    Vec3 p{0.f}, n{0.f}, ns{0.f};
    Vec3 wi{0.f};        // unit direction towards the previous vertex
    Rgb beta{0.f};       // throughput f / p of y0 .. y_i (the photon's power times N_L)
    float pdfFwd = 0.f;  // as PathVertex
    float pdfRev = 0.f;
    float continuation = 1.f;                 // Russian roulette's continuation probability here (1 without it)
    double dVCM = 0.0, dVC = 0.0, dVM = 0.0;  // as PathVertex (mis_recursive.h)
    Vec2 uv{0.f};
    int light = -1, material = -1;
    uint32_t path = 0;   // index of its subpath
    uint16_t depth = 0;  // i of y_i
    VertexKind kind = VertexKind::Surface;
    bool delta = false;  // purely specular, or a surface vertex without a valid BSDF
    bool infinite = false;
};

// What a merge reads of a mergeable vertex, in the trees' order (queries
// read neighbouring records).
struct MergeableVertex {
    Vec3 wi{0.f};
    Rgb beta{0.f};
    float continuation = 1.f;
    uint32_t vertex = 0;  // index into the store's vertices
    double dVCM = 0.0, dVM = 0.0;
    uint16_t depth = 0;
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
    static constexpr int kParts = 16;  // spatial parts, one tree each (a power of two)
    // Replaces the store by the chunks, in their order (emptying them), and
    // builds the trees (in parallel, in the caller's task arena).
    void build(std::vector<LightVertexChunk>& chunks);

    const StoredLightVertex& vertex(uint32_t i) const { return vertices_[i]; }
    const StoredLightPath& path(uint32_t i) const { return paths_[i]; }  // one per pixel, y * width + x
    // The class of vertex i (L for y0); the classes of one subpath are contiguous.
    const VertexClass* classes(uint32_t i) const { return classes_.data() + i; }
    size_t pathCount() const { return paths_.size(); }
    size_t vertexCount() const { return vertices_.size(); }
    size_t mergeableCount() const { return mergeable_.size(); }
    // The i-th mergeable vertex (i < mergeableCount()), as an index for vertex().
    uint32_t mergeable(size_t i) const { return mergeable_[i]; }
    size_t bytes() const;  // vertices, subpaths and the tree's index

    // The mergeable vertices within distance r of p, into `out` (in the tree's order).
    void query(const Vec3& p, float r, std::vector<uint32_t>& out) const;
    // The same as indices of merge records (mergeRecord(i).vertex: the vertex).
    void queryRecords(const Vec3& p, float r, std::vector<uint32_t>& out) const;
    const MergeableVertex& mergeRecord(uint32_t i) const { return records_[i]; }

private:
    struct Part;
    void buildParts(const std::vector<Vec3>& p);

    std::vector<StoredLightVertex> vertices_;
    std::vector<StoredLightPath> paths_;
    std::vector<VertexClass> classes_;
    std::vector<uint32_t> mergeable_;       // indices into vertices_, grouped by part, each in its tree's order
    std::vector<Vec3> points_;              // their positions, in the same order
    std::vector<MergeableVertex> records_;  // and what merges read, in the same order
    std::vector<std::unique_ptr<Part>> parts_;
};

}  // namespace pl
