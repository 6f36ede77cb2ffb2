// Technique masks, the scene's possible techniques with their reasons, and
// the path classes no enabled technique can sample.
#include <gtest/gtest.h>
#include <algorithm>
#include "renderer/bpt.h"
#include "scenes/scene_library.h"

using namespace pl;

namespace {
// A diffuse floor, a mirror sphere and a point light, seen by a pinhole: the classic SDS setting.
Scene pointLightMirrorScene() {
    Scene sc;
    Material floor;
    floor.diffuse = Rgb(0.5f);
    Material mirror;
    mirror.type = MaterialType::Mirror;
    sc.materials = {floor, mirror};
    Mesh m;
    m.positions = {{-5, -5, 0}, {5, -5, 0}, {5, 5, 0}, {-5, 5, 0}};
    m.triangles = {{0, 1, 2}, {2, 3, 0}};
    m.material = 0;
    sc.meshes.push_back(m);
    Sphere s;
    s.center = Vec3(0, 0, 1);
    s.radius = 0.5f;
    s.material = 1;
    sc.spheres.push_back(s);
    Light l;
    l.type = LightType::Point;
    l.position = Vec3(0, 0, 3);
    l.emission = Rgb(5.f);
    sc.lights.push_back(l);
    sc.camera = Camera(Vec3(0, -6, 2), Vec3(0, 1, -0.2f), Vec3(0, 0, 1), 45.f, 16, 16);
    sc.commit();
    return sc;
}
bool contains(const std::vector<std::string>& v, const std::string& s) {
    return std::find(v.begin(), v.end(), s) != v.end();
}
}  // namespace

TEST(TechniqueMask, Parse) {
    TechniqueMask m = TechniqueMask::parse("s0,s1", 4);
    EXPECT_TRUE(m.enabled(0, 3));
    EXPECT_TRUE(m.enabled(1, 2));
    EXPECT_FALSE(m.enabled(2, 1));
    m = TechniqueMask::parse("all,-s0t3", 4);
    EXPECT_FALSE(m.enabled(0, 3));
    EXPECT_TRUE(m.enabled(0, 2));
    m = TechniqueMask::parse("-k1", 3);
    EXPECT_FALSE(m.enabled(0, 2));
    EXPECT_FALSE(m.enabled(1, 1));
    EXPECT_TRUE(m.enabled(1, 2));
    m = TechniqueMask::parse("k2,-t1", 3);
    EXPECT_TRUE(m.enabled(1, 2));
    EXPECT_FALSE(m.enabled(2, 1));
    EXPECT_FALSE(m.enabled(1, 3));
    EXPECT_TRUE(TechniqueMask::parse("all", 5).isAll());
    EXPECT_FALSE(TechniqueMask::parse("-t0", 5).isAll());
    EXPECT_THROW(TechniqueMask::parse("s1x", 3), std::invalid_argument);
    EXPECT_THROW(TechniqueMask::parse("", 3), std::invalid_argument);
}

// Merge items: mN (length N), m / merge (every length); kN takes its merges
// along, sN / tN / sNtM do not; all and none cover both kinds.
TEST(TechniqueMask, MergeItems) {
    TechniqueMask m = TechniqueMask::parse("all,-m3", 4);
    EXPECT_TRUE(m.mergeEnabled(2));
    EXPECT_FALSE(m.mergeEnabled(3));
    EXPECT_TRUE(m.mergeEnabled(4));
    EXPECT_TRUE(m.enabled(1, 3));
    EXPECT_FALSE(m.isAll());
    m = TechniqueMask::parse("-m", 4);
    for (int k = 2; k <= 4; ++k) EXPECT_FALSE(m.mergeEnabled(k));
    EXPECT_TRUE(m.enabled(2, 2));
    m = TechniqueMask::parse("merge", 4);
    for (int k = 2; k <= 4; ++k) EXPECT_TRUE(m.mergeEnabled(k));
    EXPECT_FALSE(m.enabled(1, 2));
    m = TechniqueMask::parse("s0,s1", 4);  // path tracing's techniques: no merges
    EXPECT_FALSE(m.mergeEnabled(2));
    m = TechniqueMask::parse("-k3", 4);
    EXPECT_FALSE(m.mergeEnabled(3));
    EXPECT_TRUE(m.mergeEnabled(2));
    m = TechniqueMask::parse("all,-s2", 4);
    EXPECT_TRUE(m.mergeEnabled(2));
    m = TechniqueMask::parse("none,m2", 4);
    EXPECT_TRUE(m.mergeEnabled(2));
    EXPECT_FALSE(m.mergeEnabled(3));
    EXPECT_FALSE(m.enabled(0, 2));
    EXPECT_TRUE(m.enabled(Technique::mergeCell(2)));
    m.set(Technique::mergeCell(3), true);
    EXPECT_TRUE(m.mergeEnabled(3));
    for (const char* bad : {"m0", "m1", "m5", "m99", "mx", "m2x", "-", "s99999999999"})
        EXPECT_THROW(TechniqueMask::parse(bad, 4), std::invalid_argument) << bad;
}

TEST(TechniquePlan, AlgorithmsAndReasons) {
    Scene sc = pointLightMirrorScene();
    RenderSettings st;
    st.maxLength = 5;
    BidirectionalIntegrator bpt(sc, st);
    const TechniquePlan& p = bpt.plan();
    EXPECT_FALSE(p.info(0, 3).possible);  // point light: s = 0 impossible
    EXPECT_NE(p.info(0, 3).reason.find("delta"), std::string::npos);
    EXPECT_FALSE(p.info(3, 0).possible);  // pinhole: t = 0 impossible
    EXPECT_NE(p.info(3, 0).reason.find("pinhole"), std::string::npos);
    EXPECT_TRUE(p.info(1, 2).possible);
    EXPECT_TRUE(p.info(2, 1).possible);
    // k techniques per length (k + 2 minus s=0 and t=0), all active.
    EXPECT_EQ(p.slotCount(), 1 + 2 + 3 + 4 + 5);
    st.algorithm = Algorithm::PT;
    BidirectionalIntegrator pt(sc, st);
    EXPECT_TRUE(pt.plan().active(1, 3));
    EXPECT_FALSE(pt.plan().active(2, 2));
    EXPECT_FALSE(pt.plan().active(1, 1));
    EXPECT_EQ(pt.plan().uncoveredLengths(), std::vector<int>{1});  // the point light seen directly
    st.algorithm = Algorithm::LT;
    BidirectionalIntegrator lt(sc, st);
    EXPECT_TRUE(lt.plan().active(3, 1));
    EXPECT_FALSE(lt.plan().active(1, 3));
    EXPECT_TRUE(lt.plan().uncoveredLengths().empty());
}

TEST(TechniquePlan, UncoveredPathClasses) {
    Scene sc = pointLightMirrorScene();
    TechniquePlan all(sc, 5, TechniqueMask::all(5));
    auto c = all.uncoveredPathClasses(5);
    EXPECT_TRUE(contains(c, "L S E"));      // point light in the mirror, pinhole: every connection touches S
    EXPECT_TRUE(contains(c, "L S D S E"));  // the SDS caustic seen in the mirror
    EXPECT_FALSE(contains(c, "L D E"));
    EXPECT_FALSE(contains(c, "L D S E"));  // (2,2)? no: (1,3) connects x0 to the diffuse x1
    EXPECT_FALSE(contains(c, "L S D E"));  // the caustic on the floor: t = 1 connects the floor to the camera
    // Light tracing alone cannot see anything in the mirror.
    TechniquePlan lt(sc, 5, TechniqueMask::parse("t0,t1", 5));
    EXPECT_TRUE(contains(lt.uncoveredPathClasses(5), "L D S E"));
    // An area light makes every class reachable by s = 0.
    Scene cornell = scenes::loadScene("cornell-smallvcm", 8, 8);
    EXPECT_TRUE(TechniquePlan(cornell, 6, TechniqueMask::all(6)).uncoveredPathClasses(6).empty());
}
