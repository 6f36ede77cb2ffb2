// ShadowBatch (renderer/shadow_batch.h) traces a sample's shadow rays in
// packets of sixteen; each answer must be Scene::visible's (single rays on
// Embree's AVX2 kernels) for the same segment, at every packet width the
// machine traces natively: 16 (Embree's AVX-512 kernels on their own BVH,
// which a CPU with AVX-512 must get), 8 and 1.
// Segments join points on the scene's surfaces (found by random rays, with
// their normals), points in the air (zero normals), grazing pairs on one
// surface and coincident ends, in batches of 1 to 40 (full and partial
// packets, single rays), the batch reused after clear(). Three scenes: SmallVCM's
// Cornell box (its sphere tested directly), twelve spheres in a box (the
// spheres in Embree's user geometry, whose occlusion callback then sees
// packets) and the grazing-light stress scene. Both answers must occur often
// among the segments that went to Embree, so that packets answering "visible"
// (or "blocked") throughout fail. The
// spheres' closest-hit callback, too, must answer a packet lane by lane as it
// answers single rays (the bench's stream queries may hand it packets).
#include <gtest/gtest.h>
#include <cstdio>
#include <cstdlib>
#include <embree3/rtcore.h>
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

// A random end: on a surface (seen from a point in the scene's bounds, or a
// little beyond: outside a box, its walls block), or in the air.
End randomEnd(const Scene& sc, CounterRng& rng) {
    const BoundingSphere& b = sc.bounds();
    const Vec3 o = b.center + unitVector(rng) * (1.2f * b.radius * rng.next());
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
    int segments = 0, mismatches = 0;
    int traced = 0, visible = 0, blocked = 0;  // the segments that went to Embree
};

Tally compare(const Scene& sc, uint64_t seed, int batches, int width) {
    CounterRng rng(seed, 0, 0, Stream::Eye);
    ShadowBatch batch;
    Tally t;
    std::vector<std::pair<End, End>> segs;
    for (int k = 0; k < batches; ++k) {
        const int n = 1 + k % 40;  // 1 .. 40: single rays, partial and full packets
        segs.clear();
        batch.clear();
        std::vector<int> index;
        for (int i = 0; i < n; ++i) {
            segs.push_back(randomSegment(sc, rng));
            index.push_back(
                batch.add(sc, segs.back().first.p, segs.back().first.n, segs.back().second.p, segs.back().second.n));
        }
        batch.trace(sc, width);
        for (int i = 0; i < n; ++i) {
            const auto& [a, b] = segs[size_t(i)];
            const bool expected = sc.visible(a.p, a.n, b.p, b.n);
            t.mismatches += batch.visible(index[size_t(i)]) != expected;
            if (batch.traced(index[size_t(i)])) {
                ++t.traced;
                t.visible += expected;
                t.blocked += !expected;
            }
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
    sc.camera = scenes::cameraOf(scenes::lookAt(Vec3(0.f, -0.9f, 0.1f), Vec3(0.f, 0.f, -0.5f), 60.f, 16, 16));
    sc.commit();
    return sc;
}

// Whether Embree's own choice of kernels has native 16-wide packets here (AVX-512).
bool cpuHasPackets16() {
    RTCDevice d = rtcNewDevice(nullptr);
    const bool yes = d && rtcGetDeviceProperty(d, RTC_DEVICE_PROPERTY_NATIVE_RAY16_SUPPORTED);
    if (d) rtcReleaseDevice(d);
    return yes;
}

void expectSameAnswers(const Scene& sc, uint64_t seed) {
    std::printf("native occlusion packets: %d wide\n", sc.occlusionPacketWidth());
    if (!std::getenv("PATHLAB_EMBREE_CONFIG")) {
        EXPECT_EQ(sc.occlusionPacketWidth() == 16, cpuHasPackets16());
    }
    for (int width : {16, 8, 1}) {
        if (width > sc.occlusionPacketWidth()) continue;  // trace() would narrow it: the same run as a narrower width
        const Tally t = compare(sc, seed, 200, width);
        EXPECT_EQ(t.mismatches, 0) << t.segments << " segments, width " << width;
        EXPECT_GT(t.traced, t.segments / 4);
        EXPECT_GT(t.visible, t.traced / 10) << t.traced << " traced";
        EXPECT_GT(t.blocked, t.traced / 10) << t.traced << " traced";
    }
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

TEST(ShadowBatch, SphereClosestHitsInPacketsAsSingleRays) {
    const Scene sc = manySpheres();
    CounterRng rng(4, 0, 0, Stream::Eye);
    int sphereHits = 0, lanes = 0;
    for (int k = 0; k < 200; ++k) {
        alignas(32) RTCRayHit8 p;
        alignas(32) int valid[8];
        RTCRayHit single[8];
        for (int j = 0; j < 8; ++j) {
            const Vec3 o = Vec3(0.f, 0.f, -0.2f) + unitVector(rng) * (0.5f * rng.next());
            const Vec3 d = unitVector(rng);
            valid[j] = j < 1 + k % 8 ? -1 : 0;  // 1 to 8 lanes on
            RTCRay r{o.x, o.y, o.z, 0.f, d.x, d.y, d.z, 0.f, INFINITY, ~0u, unsigned(j), 0u};
            single[j].ray = r;
            single[j].hit.geomID = single[j].hit.instID[0] = RTC_INVALID_GEOMETRY_ID;
            p.ray.org_x[j] = o.x, p.ray.org_y[j] = o.y, p.ray.org_z[j] = o.z, p.ray.tnear[j] = 0.f;
            p.ray.dir_x[j] = d.x, p.ray.dir_y[j] = d.y, p.ray.dir_z[j] = d.z, p.ray.time[j] = 0.f;
            p.ray.tfar[j] = INFINITY, p.ray.mask[j] = ~0u, p.ray.id[j] = unsigned(j), p.ray.flags[j] = 0u;
            p.hit.geomID[j] = p.hit.instID[0][j] = RTC_INVALID_GEOMETRY_ID;
        }
        RTCIntersectContext ctx;
        rtcInitIntersectContext(&ctx);
        rtcIntersect8(valid, sc.embreeScene(), &ctx, &p);
        for (int j = 0; j < 8 && valid[j]; ++j) {
            rtcIntersect1(sc.embreeScene(), &ctx, &single[j]);
            ++lanes;
            EXPECT_EQ(p.hit.geomID[j], single[j].hit.geomID);
            EXPECT_EQ(p.ray.tfar[j], single[j].ray.tfar);
            if (single[j].hit.geomID == RTC_INVALID_GEOMETRY_ID) continue;  // a miss sets nothing else
            EXPECT_EQ(p.hit.primID[j], single[j].hit.primID);
            EXPECT_EQ(p.hit.Ng_x[j], single[j].hit.Ng_x);
            sphereHits += single[j].hit.geomID == 1;  // the spheres: the box is geometry 0
        }
    }
    EXPECT_GT(sphereHits, lanes / 20);
}
