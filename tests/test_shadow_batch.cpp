// ShadowBatch (renderer/shadow_batch.h) traces a sample's shadow rays in
// packets of eight; each answer must be Scene::visible's for the same segment.
// Segments join points on the scene's surfaces (found by random rays, with
// their normals), points in the air (zero normals), grazing pairs on one
// surface and coincident ends, in batches of 1 to 20 (full and partial
// packets, single rays), the batch reused after clear(). Three scenes: SmallVCM's
// Cornell box (its sphere tested directly), twelve spheres in a box (the
// spheres in Embree's user geometry, whose occlusion callback then sees
// packets) and the grazing-light stress scene. Both answers must occur often,
// so that a batch answering "visible" (or "blocked") throughout fails.
#include <gtest/gtest.h>
#include "renderer/rng.h"
#include "renderer/shadow_batch.h"
#include "scenes/scene_builder.h"
#include "scenes/scene_library.h"
#include "test_support.h"

using namespace pl;

namespace {

struct End {
    Vec3 p, n;
};

Vec3 unitVector(CounterRng& rng) {
    const float z = 1.f - 2.f * rng.next(), phi = 6.2831853f * rng.next();
    const float r = std::sqrt(std::max(0.f, 1.f - z * z));
    return {r * std::cos(phi), r * std::sin(phi), z};
}

// A random end: on a surface (seen from a point in the scene's bounds), or in the air.
End randomEnd(const Scene& sc, CounterRng& rng) {
    const BoundingSphere& b = sc.bounds();
    const Vec3 o = b.center + unitVector(rng) * (0.6f * b.radius * rng.next());
    if (rng.next() < 0.25f) return {o, Vec3(0.f)};
    Hit h;
    if (!sc.intersect(o, unitVector(rng), 0.f, INFINITY, h)) return {o, Vec3(0.f)};
    return {h.p, h.ng};
}

// Two ends; some on one surface at a grazing angle, some the same point.
std::pair<End, End> randomSegment(const Scene& sc, CounterRng& rng) {
    const End a = randomEnd(sc, rng);
    const float kind = rng.next();
    if (kind < 0.1f) return {a, a};
    if (kind < 0.3f && glm::dot(a.n, a.n) > 0.f) {  // along a's surface, slightly off it
        const Vec3 t = glm::normalize(glm::cross(a.n, unitVector(rng)));
        const float len = 0.3f * sc.bounds().radius * rng.next();
        return {a, {a.p + t * len + a.n * (len * 1e-3f * (rng.next() - 0.5f)), a.n}};
    }
    return {a, randomEnd(sc, rng)};
}

struct Tally {
    int segments = 0, mismatches = 0, visible = 0, blocked = 0;
};

Tally compare(const Scene& sc, uint64_t seed, int batches) {
    CounterRng rng(seed, 0, 0, Stream::Eye);
    ShadowBatch batch;
    Tally t;
    std::vector<std::pair<End, End>> segs;
    for (int k = 0; k < batches; ++k) {
        const int n = 1 + k % 20;  // 1 .. 20: single rays, partial and full packets
        segs.clear();
        batch.clear();
        std::vector<int> index;
        for (int i = 0; i < n; ++i) {
            segs.push_back(randomSegment(sc, rng));
            index.push_back(
                batch.add(sc, segs.back().first.p, segs.back().first.n, segs.back().second.p, segs.back().second.n));
        }
        batch.trace(sc);
        for (int i = 0; i < n; ++i) {
            const auto& [a, b] = segs[size_t(i)];
            const bool expected = sc.visible(a.p, a.n, b.p, b.n);
            t.mismatches += batch.visible(index[size_t(i)]) != expected;
            t.visible += expected;
            t.blocked += !expected;
            ++t.segments;
        }
    }
    return t;
}

// Twelve spheres (more than Scene tests directly) in an open box.
Scene manySpheres() {
    Scene sc;
    const int white = scenes::addMaterial(sc, scenes::diffuse("white", Rgb(0.8f)));
    Mesh m = scenes::mesh(white);
    scenes::box(m, Vec3(-1.f), Vec3(1.f), true);
    sc.meshes.push_back(m);
    for (int i = 0; i < 12; ++i)
        sc.spheres.push_back(
            scenes::sphere(Vec3(-0.6f + 0.4f * (i % 4), -0.4f + 0.4f * (i / 4 % 3), -0.5f), 0.15f, white));
    sc.lights.push_back(scenes::pointLight(Vec3(0.f, 0.f, 0.8f), Rgb(1.f)));
    sc.camera = scenes::cameraOf(scenes::lookAt(Vec3(0.f, -0.9f, 0.f), Vec3(0.f), 60.f, 16, 16));
    sc.commit();
    return sc;
}

void expectSameAnswers(const Scene& sc, uint64_t seed) {
    const Tally t = compare(sc, seed, 400);
    EXPECT_EQ(t.mismatches, 0) << t.segments << " segments";
    EXPECT_GT(t.visible, t.segments / 10);
    EXPECT_GT(t.blocked, t.segments / 10);
}

}  // namespace

TEST(ShadowBatch, AnswersAsSceneVisibleInCornellBox) { expectSameAnswers(scenes::loadScene("cornell-smallvcm"), 1); }

TEST(ShadowBatch, AnswersAsSceneVisibleWithSpheresInEmbree) {
    const Scene sc = manySpheres();
    ASSERT_FALSE(sc.directSpheres());
    expectSameAnswers(sc, 2);
}

TEST(ShadowBatch, AnswersAsSceneVisibleAtGrazingAngles) {
    expectSameAnswers(scenes::loadScene(std::string(PATHLAB_SOURCE_DIR) + "/assets/scenes/stress/grazing-light.gltf"),
                      3);
}
