#include "light_vertex_store.h"
#include <tbb/parallel_for.h>
#include <tbb/parallel_invoke.h>
#include <algorithm>
#include <nanoflann.hpp>

namespace pl {

void LightVertexChunk::add(const LightSubpath& sp, uint32_t pixel, bool russianRoulette,
                           const PathClassifier& classifier) {
    StoredLightPath path;
    path.first = uint32_t(vertices.size());
    path.count = uint32_t(sp.y.size());
    path.pixel = pixel;
    path.pDirect0 = sp.pDirect0;
    path.deltaLight = sp.deltaLight;
    path.directional = sp.directional;
    const uint32_t index = uint32_t(paths.size());
    for (size_t i = 0; i < sp.y.size(); ++i) {
        const PathVertex& y = sp.y[i];
        StoredLightVertex& v = vertices.emplace_back();
        v.p = y.p;
        v.n = y.n;
        v.ns = y.ns;
        v.wi = sp.wi[i];
        v.beta = y.beta;
        v.pdfFwd = y.pdfFwd;
        v.pdfRev = y.pdfRev;
        v.dVCM = y.dVCM;
        v.dVC = y.dVC;
        v.dVM = y.dVM;
        v.uv = y.uv;
        v.light = y.light;
        v.material = y.material;
        v.kind = y.kind;
        v.continuation = russianRoulette && y.kind == VertexKind::Surface ? y.bsdf.continuationProb() : 1.f;
        v.path = index;
        v.depth = uint16_t(i);
        v.delta = y.delta || (y.kind == VertexKind::Surface && !y.bsdf.valid());
        v.infinite = y.infinite;
        classes.push_back(i == 0 ? VertexClass::L : classifier.surface(y));
    }
    paths.push_back(path);
}

// One spatial part: its range of points_, their bounding box and a k-d tree
// over them (nanoflann reads the points through this dataset interface).
struct LightVertexStore::Part {
    using Index = nanoflann::KDTreeSingleIndexAdaptor<nanoflann::L2_Simple_Adaptor<float, Part>, Part, 3, uint32_t>;
    Part(const Vec3* p, uint32_t b, uint32_t e)
        : points(p), begin(b), end(e), index(3, *this, nanoflann::KDTreeSingleIndexAdaptorParams(16)) {}
    size_t kdtree_get_point_count() const { return end - begin; }
    float kdtree_get_pt(size_t i, size_t dim) const { return points[begin + i][int(dim)]; }
    template <class B>
    bool kdtree_get_bbox(B&) const {
        return false;
    }
    const Vec3* points;
    uint32_t begin, end;
    Vec3 lo{0.f}, hi{0.f};
    Index index;  // built by the constructor
};

namespace {
struct Collect {
    float radius2;
    std::vector<uint32_t>& out;
    uint32_t offset;
    void init() {}
    void clear() {}
    size_t size() const { return out.size(); }
    bool full() const { return true; }
    float worstDist() const { return radius2; }
    bool addPoint(float dist2, uint32_t i) {
        if (dist2 < radius2) out.push_back(offset + i);
        return true;
    }
};

// Splits [b, e) of order by median cuts along the widest axis into `parts`
// ranges (bounds: parts + 1 offsets); deterministic for a given input.
void medianSplit(const std::vector<Vec3>& p, std::vector<uint32_t>& order, uint32_t b, uint32_t e, int parts,
                 uint32_t* bounds) {
    if (parts == 1) return;
    Vec3 lo(INFINITY), hi(-INFINITY);
    for (uint32_t i = b; i < e; ++i) {
        lo = glm::min(lo, p[order[i]]);
        hi = glm::max(hi, p[order[i]]);
    }
    const Vec3 ext = hi - lo;
    const int axis = ext.x >= ext.y && ext.x >= ext.z ? 0 : (ext.y >= ext.z ? 1 : 2);
    const uint32_t m = b + (e - b) / 2;
    std::nth_element(order.begin() + b, order.begin() + m, order.begin() + e, [&](uint32_t u, uint32_t v) {
        return p[u][axis] < p[v][axis] || (p[u][axis] == p[v][axis] && u < v);
    });
    bounds[parts / 2] = m;
    tbb::parallel_invoke([&] { medianSplit(p, order, b, m, parts / 2, bounds); },
                         [&] { medianSplit(p, order, m, e, parts / 2, bounds + parts / 2); });
}
}  // namespace

LightVertexStore::LightVertexStore() = default;
LightVertexStore::~LightVertexStore() = default;

void LightVertexStore::build(std::vector<LightVertexChunk>& chunks) {
    size_t nv = 0, np = 0;
    for (const LightVertexChunk& c : chunks) nv += c.vertices.size(), np += c.paths.size();
    vertices_.clear();
    paths_.clear();
    classes_.clear();
    mergeable_.clear();
    vertices_.reserve(nv);
    paths_.reserve(np);
    std::vector<Vec3> p;
    for (LightVertexChunk& c : chunks) {
        const uint32_t vOffset = uint32_t(vertices_.size()), pOffset = uint32_t(paths_.size());
        for (StoredLightPath q : c.paths) {
            q.first += vOffset;
            paths_.push_back(q);
        }
        for (StoredLightVertex v : c.vertices) {
            v.path += pOffset;
            if (v.depth >= 1 && !v.delta) {
                mergeable_.push_back(uint32_t(vertices_.size()));
                p.push_back(v.p);
            }
            vertices_.push_back(v);
        }
        classes_.insert(classes_.end(), c.classes.begin(), c.classes.end());
        c = LightVertexChunk();  // its memory back before the next chunk is copied
    }
    buildParts(p);
}

void LightVertexStore::buildParts(const std::vector<Vec3>& p) {
    const uint32_t n = uint32_t(p.size());
    std::vector<uint32_t> order(n);
    for (uint32_t i = 0; i < n; ++i) order[i] = i;
    uint32_t bounds[kParts + 1] = {};
    bounds[kParts] = n;
    if (n >= uint32_t(kParts))
        medianSplit(p, order, 0, n, kParts, bounds);
    else
        std::fill(bounds + 1, bounds + kParts, n);  // one part holds every point
    points_.resize(n);
    std::vector<uint32_t> mergeable(n);
    for (uint32_t i = 0; i < n; ++i) points_[i] = p[order[i]], mergeable[i] = mergeable_[order[i]];
    parts_.clear();
    parts_.resize(kParts);
    tbb::parallel_for(0, kParts, [&](int k) {
        if (bounds[k] == bounds[k + 1]) return;
        auto part = std::make_unique<Part>(points_.data(), bounds[k], bounds[k + 1]);
        // The points in the tree's order: its leaves read contiguous memory.
        std::vector<uint32_t>& acc = part->index.vAcc;
        std::vector<Vec3> pts(acc.size());
        std::vector<uint32_t> idx(acc.size());
        for (size_t i = 0; i < acc.size(); ++i)
            pts[i] = points_[part->begin + acc[i]], idx[i] = mergeable[part->begin + acc[i]];
        part->lo = part->hi = pts[0];
        for (size_t i = 0; i < acc.size(); ++i) {
            points_[part->begin + i] = pts[i];
            mergeable[part->begin + i] = idx[i];
            acc[i] = uint32_t(i);
            part->lo = glm::min(part->lo, pts[i]);
            part->hi = glm::max(part->hi, pts[i]);
        }
        parts_[size_t(k)] = std::move(part);
    });
    mergeable_.swap(mergeable);
    records_.resize(n);
    tbb::parallel_for(uint32_t(0), n, [&](uint32_t i) {
        const StoredLightVertex& v = vertices_[mergeable_[i]];
        records_[i] = {v.wi, v.beta, v.continuation, mergeable_[i], v.dVCM, v.dVM, v.depth};
    });
}

void LightVertexStore::query(const Vec3& p, float r, std::vector<uint32_t>& out) const {
    queryRecords(p, r, out);
    for (uint32_t& i : out) i = mergeable_[i];
}

void LightVertexStore::queryRecords(const Vec3& p, float r, std::vector<uint32_t>& out) const {
    out.clear();
    const float q[3] = {p.x, p.y, p.z};
    for (const std::unique_ptr<Part>& part : parts_) {
        if (!part) continue;
        const Vec3 d = glm::max(glm::max(part->lo - p, p - part->hi), Vec3(0.f));
        if (glm::dot(d, d) > r * r) continue;
        Collect collect{r * r, out, part->begin};
        part->index.findNeighbors(collect, q, nanoflann::SearchParams(32, 0.f, false));
    }
}

size_t LightVertexStore::bytes() const {
    // The trees hold one index per point and about two nodes per leaf of 16.
    const size_t tree = mergeable_.size() * sizeof(uint32_t) + mergeable_.size() / 8 * 64;
    return vertices_.capacity() * sizeof(StoredLightVertex) + paths_.capacity() * sizeof(StoredLightPath) +
           mergeable_.capacity() * sizeof(uint32_t) + classes_.capacity() + points_.capacity() * sizeof(Vec3) +
           records_.capacity() * sizeof(MergeableVertex) + tree;
}

}  // namespace pl
