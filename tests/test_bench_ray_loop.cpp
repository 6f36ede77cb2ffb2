// The bare Embree loops of pathlab-bench: they trace exactly the numbers of
// closest-hit and occlusion rays the renderer counted; the replayed rays
// are the renderer's (the walks' rays hit, the connections' rays are blocked
// exactly where the renderer found the segment occluded); the random rays
// are uniform on the surfaces and in direction (closed forms on a sphere and
// a cube).
#include <gtest/gtest.h>
#include "bench/bare_ray_loop.h"
#include "bench/random_ray_loop.h"
#include "renderer/progressive_renderer.h"
#include "scenes/scene_library.h"

using namespace pl;
using namespace pl::bench;

namespace {

RenderSettings settings(Algorithm a) {
    RenderSettings st;
    st.algorithm = a;
    st.russianRoulette = true;
    st.maxLength = 10;
    return st;
}

void expectCountsTraced(Algorithm a) {
    Scene scene = scenes::loadScene("cornell-smallvcm", 48, 48);
    ProgressiveRenderer r(scene, settings(a), false, 2);
    r.renderIteration();
    r.renderIteration();
    const uint64_t shadow = r.shadowRays(), closest = r.rays() - r.shadowRays();
    ASSERT_GT(shadow, 0u);
    ASSERT_GT(closest, 0u);
    const RayPool pool = recordRayPool(scene, settings(a), 500, 3);
    for (bool streams : {false, true}) {
        BareLoopResult res = traceBareLoop(scene, pool, closest, shadow, 2, streams);
        EXPECT_EQ(res.closest, closest);
        EXPECT_EQ(res.shadow, shadow);
    }
}

}  // namespace

TEST(BenchRayLoop, TracesTheRenderersCountsBpt) { expectCountsTraced(Algorithm::BPT); }
TEST(BenchRayLoop, TracesTheRenderersCountsPt) { expectCountsTraced(Algorithm::PT); }

// Every recorded walk ray ended at a vertex, so replayed it hits; every recorded
// connection is blocked in the replay where the renderer found it occluded. The
// renderer treats grazing rays with its own-surface rule (Scene::visible), which
// a bare rtcOccluded1 does not: at most 0.1% of the connections may differ (3 of 17986 here).
TEST(BenchRayLoop, ReplaysTheRenderersRays) {
    Scene scene = scenes::loadScene("cornell-smallvcm", 48, 48);
    const RayPool pool = recordRayPool(scene, settings(Algorithm::BPT), 2000, 5);
    ASSERT_EQ(pool.shadow.size(), pool.shadowVisible.size());
    uint64_t occluded = 0;
    for (bool v : pool.shadowVisible) occluded += !v;
    ASSERT_GT(occluded, 0u);
    BareLoopResult res = traceBareLoop(scene, pool, pool.closest.size(), pool.shadow.size(), 2, false);
    EXPECT_GE(double(res.hits), 0.995 * double(pool.closest.size()));
    EXPECT_NEAR(double(res.blocked), double(occluded), 0.001 * double(pool.shadow.size()));
}

namespace {

// One sphere (tested directly, Scene::directSpheres) or a closed cube of 12 triangles.
Scene convexScene(bool cube) {
    Scene sc;
    sc.materials.push_back(Material{});
    if (cube) {
        Mesh m;
        for (int i = 0; i < 8; ++i)
            m.positions.push_back(Vec3(i & 1 ? 1.f : -1.f, i & 2 ? 1.f : -1.f, i & 4 ? 1.f : -1.f));
        m.triangles = {{0, 1, 3}, {0, 3, 2}, {4, 6, 7}, {4, 7, 5}, {0, 4, 5}, {0, 5, 1},
                       {2, 3, 7}, {2, 7, 6}, {0, 2, 6}, {0, 6, 4}, {1, 5, 7}, {1, 7, 3}};
        sc.meshes.push_back(m);
    } else {
        Sphere s;
        s.center = Vec3(0.3f, -0.2f, 0.1f);
        s.radius = 0.8f;
        sc.spheres.push_back(s);
    }
    Light l;
    l.type = LightType::Point;
    l.emission = Rgb(1.f);
    sc.lights.push_back(l);
    sc.camera = Camera(Vec3(0.f, 0.f, 5.f), Vec3(0.f, 0.f, -1.f), Vec3(0.f, 1.f, 0.f), 40.f, 8, 8);
    sc.commit();
    return sc;
}

}  // namespace

// From a point on a convex closed surface a uniform direction goes inside (and hits
// the surface again) with probability 1/2; a segment between two of its points is
// never blocked. 40000 rays: the hit fraction's standard error is 0.0025 (4 sigma: 0.01).
// A loop that only sent rays inwards, or counted a miss as a hit, would fail.
TEST(BenchRayLoop, RandomRaysAreUniformOnTheSurfacesAndInDirection) {
    for (bool cube : {false, true}) {
        Scene sc = convexScene(cube);
        for (int threads : {1, 2}) {
            BareLoopResult res = traceRandomLoop(sc, 40000, 20000, threads, 3);
            EXPECT_EQ(res.closest, 40000u);
            EXPECT_EQ(res.shadow, 20000u);
            EXPECT_NEAR(double(res.hits) / 40000.0, 0.5, 0.01) << (cube ? "cube" : "sphere");
            // None cross the sphere; in the cube only segments lying in one face (1 in 6) may meet it.
            EXPECT_LE(res.blocked, cube ? 20000u / 5 : 0u) << (cube ? "cube" : "sphere");
            EXPECT_GT(res.seconds, 0.0);
        }
    }
    Scene empty;
    EXPECT_THROW(traceRandomLoop(empty, 1, 1, 1, 3), std::invalid_argument);
}
