#include "light_vertex_store.h"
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
        v.wi = sp.wi[i];
        v.beta = y.beta;
        v.pdfFwd = y.pdfFwd;
        v.pdfRev = y.pdfRev;
        v.continuation = russianRoulette && y.kind == VertexKind::Surface ? y.bsdf.continuationProb() : 1.f;
        v.path = index;
        v.depth = uint16_t(i);
        v.delta = y.delta || (y.kind == VertexKind::Surface && !y.bsdf.valid());
        v.infinite = y.infinite;
        classes.push_back(i == 0 ? VertexClass::L : classifier.surface(y));
    }
    paths.push_back(path);
}

// A k-d tree over the mergeable vertices, and a result set that collects
// indices (nanoflann's radius search compares squared distances).
struct LightVertexStore::Tree {
    using Index = nanoflann::KDTreeSingleIndexAdaptor<nanoflann::L2_Simple_Adaptor<float, LightVertexStore>,
                                                      LightVertexStore, 3, uint32_t>;
    explicit Tree(const LightVertexStore& store) : index(3, store, nanoflann::KDTreeSingleIndexAdaptorParams(16)) {
        index.buildIndex();
    }
    Index index;
};

namespace {
struct Collect {
    float radius2;
    std::vector<uint32_t>& out;
    void init() { out.clear(); }
    void clear() { out.clear(); }
    size_t size() const { return out.size(); }
    bool full() const { return true; }
    float worstDist() const { return radius2; }
    bool addPoint(float dist2, uint32_t i) {
        if (dist2 < radius2) out.push_back(i);
        return true;
    }
};
}  // namespace

LightVertexStore::LightVertexStore() = default;
LightVertexStore::~LightVertexStore() = default;

void LightVertexStore::build(const std::vector<LightVertexChunk>& chunks) {
    vertices_.clear();
    paths_.clear();
    classes_.clear();
    mergeable_.clear();
    for (const LightVertexChunk& c : chunks) {
        const uint32_t vOffset = uint32_t(vertices_.size()), pOffset = uint32_t(paths_.size());
        for (StoredLightPath p : c.paths) {
            p.first += vOffset;
            paths_.push_back(p);
        }
        for (StoredLightVertex v : c.vertices) {
            v.path += pOffset;
            if (v.depth >= 1 && !v.delta) mergeable_.push_back(uint32_t(vertices_.size()));
            vertices_.push_back(v);
        }
        classes_.insert(classes_.end(), c.classes.begin(), c.classes.end());
    }
    tree_.reset();
    if (!mergeable_.empty()) tree_ = std::make_unique<Tree>(*this);
}

void LightVertexStore::query(const Vec3& p, float r, std::vector<uint32_t>& out) const {
    out.clear();
    if (!tree_) return;
    Collect collect{r * r, out};
    const float q[3] = {p.x, p.y, p.z};
    tree_->index.findNeighbors(collect, q, nanoflann::SearchParams(32, 0.f, false));
    for (uint32_t& i : out) i = mergeable_[i];
}

size_t LightVertexStore::bytes() const {
    // The tree holds one index per point and about two nodes per leaf of 16.
    const size_t tree = tree_ ? mergeable_.size() * sizeof(uint32_t) + mergeable_.size() / 8 * 64 : 0;
    return vertices_.capacity() * sizeof(StoredLightVertex) + paths_.capacity() * sizeof(StoredLightPath) +
           mergeable_.capacity() * sizeof(uint32_t) + classes_.capacity() + tree;
}

}  // namespace pl
