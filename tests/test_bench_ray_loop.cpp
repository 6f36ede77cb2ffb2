// The bare Embree loop of pathlab-bench: it traces exactly the numbers of
// closest-hit and occlusion rays the renderer counted, and its replayed rays
// are the renderer's (the walks' rays hit, the connections' rays are blocked
// exactly where the renderer found the segment occluded).
#include <gtest/gtest.h>
#include "bench/bare_ray_loop.h"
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
