#include "vertex_merging.h"
#include <tbb/enumerable_thread_specific.h>
#include <tbb/parallel_for.h>

namespace pl {

namespace {
constexpr int kRowsPerTile = 4;

// A solid-angle density at `from` towards the stored vertex v as an area density of v.
double toAreaAt(double pdfW, const Vec3& from, const StoredLightVertex& v) {
    if (v.infinite) return pdfW;
    const Vec3 d = v.p - from;
    const double dist2 = glm::dot(d, d);
    return pdfW * std::abs(glm::dot(v.n, d)) / (dist2 * std::sqrt(dist2));
}
}  // namespace

VertexMerging::VertexMerging(const Scene& scene, const RenderSettings& settings, const TechniquePlan& plan,
                             double lightPaths)
    : scene_(scene),
      settings_(settings),
      plan_(plan),
      lightPaths_(lightPaths),
      // Merges need s <= K light vertices (t >= 2 eye vertices, k = s + t - 2 <= K).
      tracer_(scene, settings, settings.maxLength),
      weights_(MisConfig{settings.heuristic}, settings.algorithm, plan),
      recursiveMis_(MisConfig{settings.heuristic}, TechniqueSet{}, lightPaths),
      schedule_(mergeRadius(settings, scene.bounds())),
      classifier_(scene.materials) {
    recursive_ = TechniqueMask::parse(settings.techniques, settings.maxLength).isAll() && !settings.explicitMis;
    if (!settings.paths.empty()) filter_ = PathExpression::parse(settings.paths);
}

uint64_t VertexMerging::prepare(uint64_t sampleIndex, tbb::task_arena& arena) {
    // r_i for iteration i = sampleIndex + 1; eta = pi r^2 N_L (Georgiev et al. 2012, eq. 15).
    radius_ = schedule_.at(sampleIndex + 1);
    weights_.setEta(kPi * radius_ * radius_ * lightPaths_);
    const bool vm = settings_.algorithm != Algorithm::PPM;  // PPM's weights are indicators
    recursiveMis_.setMerging(
        {vm ? recursiveMis_.mis(weights_.eta()) : 0.0, settings_.algorithm == Algorithm::VCM, wrongDvm_});
    const int w = scene_.camera.width(), h = scene_.camera.height();
    const int tiles = (h + kRowsPerTile - 1) / kRowsPerTile;
    chunks_.resize(size_t(tiles));
    tbb::enumerable_thread_specific<LightSubpath> subpaths;
    tbb::enumerable_thread_specific<uint64_t> rays(0);
    arena.execute([&] {
        tbb::parallel_for(0, tiles, [&](int tile) {
            LightSubpath& sp = subpaths.local();
            LightVertexChunk& chunk = chunks_[size_t(tile)];
            chunk.clear();
            for (int y = tile * kRowsPerTile; y < std::min(h, (tile + 1) * kRowsPerTile); ++y)
                for (int x = 0; x < w; ++x) {
                    rays.local() += tracer_.trace(uint64_t(y) * w + x, sampleIndex, recursiveMis_, sp);
                    // One subpath per pixel, maybe empty.
                    chunk.add(sp, uint32_t(y) * w + x, settings_.russianRoulette, classifier_);
                }
        });
    });
    uint64_t traced = 0;
    for (uint64_t r : rays) traced += r;
    arena.execute([&] { store_.build(chunks_); });
    return traced;
}

void VertexMerging::merge(int px, int py, const std::vector<PathVertex>& eye, ContributionSink& sink,
                          std::vector<uint32_t>& found, PathDensities& d, SampleObserver* observer) const {
    const int nE = int(eye.size()), K = settings_.maxLength;
    for (int t = 2; t <= nE && t <= K; ++t) {  // k = s + t - 2 >= t - 1 + 1
        const PathVertex& z = eye[size_t(t - 1)];
        if (z.kind != VertexKind::Surface || z.delta || !z.bsdf.valid()) continue;
        store_.queryRecords(z.p, float(radius_), found);
        mergeAt(px, py, eye, t, found, d, sink, observer);
        if (settings_.algorithm == Algorithm::PPM) break;  // PPM merges once, at the first non-specular vertex
    }
}

// Every light vertex y found near z = z_{t-1}: f/p = beta(z) fs(z) beta(y) / (pi r^2 N_L), its weight, the film.
void VertexMerging::mergeAt(int px, int py, const std::vector<PathVertex>& eye, int t,
                            const std::vector<uint32_t>& found, PathDensities& d, ContributionSink& sink,
                            SampleObserver* observer) const {
    const PathVertex& z = eye[size_t(t - 1)];
    const float norm = float(1.0 / weights_.eta());
    for (uint32_t r : found) {
        const MergeableVertex& y = store_.mergeRecord(r);
        const int s = y.depth + 1, k = s + t - 2;
        if (k > settings_.maxLength || plan_.mergeSlot(k) < 0) continue;  // beyond K, or switched off by the mask
        const BsdfEval ez = z.bsdf.evaluate(y.wi);
        if (isBlack(ez.f)) continue;
        Contribution c;
        c.st = {s, t};
        c.merge = true;
        c.slot = plan_.mergeSlot(k);
        c.x = px;
        c.y = py;
        c.unweighted = z.beta * ez.f * y.beta * norm;
        if (isBlack(c.unweighted)) continue;
        const uint32_t i = y.vertex;  // the stored light vertex
        const bool matches = !filter_ || inClass(i, eye, t);
        if (!matches && !observer) continue;
        if (observer || !recursive_) fillMergeDensities(d, i, eye, t, ez);  // the explicit weight's densities
        c.weight = float(recursive_ ? recursiveWeight(z, ez, y) : weights_.merge(d, s - 1));
        c.weighted = c.unweighted * c.weight;
        if (observer) observer->merge({s, t, i, radius_, norm, z.beta, ez.f, y.beta, &d, matches}, c, *this, eye);
        if (matches) sink.add(c);
    }
}

// The merged path y0 .. y_{s-2} z_{t-1} .. z0 against the path expression.
bool VertexMerging::inClass(uint32_t lightVertex, const std::vector<PathVertex>& eye, int t) const {
    const StoredLightVertex& y = store_.vertex(lightVertex);
    const uint32_t first = store_.path(y.path).first;
    return classifier_.matchesMerge(*filter_, store_.classes(first + 1), int(y.depth) - 1, eye, t);
}

// [G12] eqs. 38, 39: revY, z's BSDF towards y's previous vertex (z's
// Russian roulette), revZ, towards z's previous vertex (y's); PPM: 1.
double VertexMerging::mergeWeightRecursive(const PathVertex& z, const BsdfEval& ez, uint32_t lightVertex) const {
    const StoredLightVertex& v = store_.vertex(lightVertex);
    MergeableVertex y;
    y.continuation = v.continuation;
    y.dVCM = v.dVCM;
    y.dVM = v.dVM;
    return recursiveWeight(z, ez, y);
}

double VertexMerging::recursiveWeight(const PathVertex& z, const BsdfEval& ez, const MergeableVertex& y) const {
    if (settings_.algorithm == Algorithm::PPM) return 1.0;
    const float cz = settings_.russianRoulette ? z.bsdf.continuationProb() : 1.f;
    return recursiveMis_.merge(double(ez.pdfFwd) * cz, y.dVCM, y.dVM, double(ez.pdfRev) * y.continuation, z);
}

void VertexMerging::lightSubpath(uint64_t pixel, int maxVertices, std::vector<PathVertex>& y, double& pDirect0) const {
    const StoredLightPath& path = store_.path(uint32_t(pixel));
    y.clear();
    y.reserve(size_t(maxVertices) + 1);
    pDirect0 = path.pDirect0;
    for (uint32_t i = 0; i < path.count && int(i) < maxVertices; ++i) {
        const StoredLightVertex& v = store_.vertex(path.first + i);
        PathVertex& q = y.emplace_back();
        q.p = v.p;
        q.n = v.n;
        q.ns = v.ns;
        q.beta = v.beta;
        q.pdfFwd = v.pdfFwd;
        q.pdfRev = v.pdfRev;
        q.dVCM = v.dVCM;
        q.dVC = v.dVC;
        q.dVM = v.dVM;
        q.light = v.light;
        q.material = v.material;
        q.uv = v.uv;
        q.kind = v.kind;
        q.infinite = v.infinite;
        if (v.kind != VertexKind::Surface) continue;
        // As the walk built it (random_walk.cpp): the photon's incoming direction is the fixed one.
        const Material& mat = scene_.materials[size_t(v.material)];
        q.bsdf.init(mat, scene_.diffuseAlbedo(mat, v.uv), v.n, v.ns, v.wi, TransportMode::Importance);
        q.delta = q.bsdf.isDelta();
    }
}

void VertexMerging::fillMergeDensities(PathDensities& d, uint32_t lightVertex, const std::vector<PathVertex>& eye,
                                       int t, const BsdfEval& ez) const {
    const StoredLightVertex& y = store_.vertex(lightVertex);
    const StoredLightPath& path = store_.path(y.path);
    const int j = y.depth, k = j + t - 1;
    const PathVertex& z = eye[size_t(t - 1)];
    d.pL.resize(size_t(k) + 1);
    d.pE.resize(size_t(k) + 1);
    d.delta.resize(size_t(k) + 1);
    for (int i = 0; i < j; ++i) {  // the light prefix y0 .. y_{j-1}
        const StoredLightVertex& v = store_.vertex(path.first + uint32_t(i));
        d.pL[i] = v.pdfFwd;
        d.pE[i] = v.pdfRev;
        d.delta[i] = v.delta;
    }
    // y_{j-1} sampled from the merge point on the eye side (z's BSDF, y's geometry).
    const float cz = settings_.russianRoulette ? z.bsdf.continuationProb() : 1.f;
    const StoredLightVertex& yp = store_.vertex(path.first + uint32_t(j - 1));
    d.pE[j - 1] = (j == 1 && path.deltaLight) ? 0.0 : toAreaAt(double(ez.pdfFwd) * cz, y.p, yp);
    d.pL[j] = y.pdfFwd;
    d.pE[j] = z.pdfFwd;
    d.delta[j] = 0;
    for (int i = j + 1; i <= k; ++i) {  // the eye suffix z_{t-2} .. z0
        const PathVertex& e = eye[size_t(k - i)];
        d.pE[i] = e.pdfFwd;
        d.pL[i] = e.pdfRev;
        d.delta[i] = e.delta;
    }
    // z_{t-2} sampled from the merge point on the light side (z's BSDF, y's Russian roulette).
    const PathVertex& zp = eye[size_t(t - 2)];
    const bool pinhole = zp.kind == VertexKind::Camera && scene_.camera.isPinhole();
    d.pL[j + 1] = pinhole ? 0.0 : double(toArea(ez.pdfRev * y.continuation, z.p, zp));
    d.delta[0] = 0;
    d.pDirect0 = path.pDirect0;
    d.lightPaths = lightPaths_;
    d.lightDirectional = path.directional;
}

}  // namespace pl
