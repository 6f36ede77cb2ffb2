// The classroom scene set (assets/scenes): every scene is listed with its
// description, loads without warnings, renders without NaN/Inf, and its
// technique plan is what the scene's contents imply (delta lights remove
// s=0, a pinhole t=0, a lone directional light s=1,t=1). The committed
// files are exactly what the generator writes. Two scenes are checked
// against what they teach: glass-sphere-black is black under light tracing,
// point-over-plane.gltf matches its closed form.
#include <gtest/gtest.h>
#include <cstdlib>
#include <fstream>
#include "renderer/technique.h"
#include "scenes/classroom_scenes.h"
#include "scenes_test_support.h"

using namespace pl;

namespace {

// What each scene contains, stated by hand: only delta lights? only a directional light?
struct Expect {
    const char* name;
    bool deltaLightsOnly, directionalOnly;
};
const Expect kScenes[] = {
    {"cornell", false, false},
    {"cornell-smallvcm-0", true, true},
    {"cornell-smallvcm-1", false, false},
    {"cornell-smallvcm-2", true, false},
    {"cornell-smallvcm-3", false, false},
    {"veach-mis", false, false},
    {"veach-bidir", false, false},
    {"caustic", false, false},
    {"glass-sphere-black", false, false},
    {"sds", true, false},
    {"furnace.gltf", false, false},
    {"point-over-plane.gltf", true, false},
};

class Classroom : public ::testing::TestWithParam<Expect> {};

TEST_P(Classroom, LoadsWithoutWarningsAndRendersFiniteSamples) {
    std::vector<std::string> warnings;
    scenes::LoadOptions o;
    o.width = 16;
    o.height = 12;
    o.warnings = &warnings;
    Scene sc = scenes::loadScene(GetParam().name, o);
    EXPECT_TRUE(warnings.empty()) << warnings.front();
    EXPECT_GT(sc.description.size(), 100u) << "a classroom scene says what it teaches";
    EXPECT_TRUE(sc.camera.isPinhole());
    for (Algorithm a : {Algorithm::BPT, Algorithm::PT, Algorithm::LT}) {
        RenderSettings s;
        s.algorithm = a;
        SampleCounters c;
        const Image img = test::render(sc, s, 2, &c);
        EXPECT_EQ(c.nan, 0u) << algorithmName(a);
        EXPECT_EQ(c.inf, 0u) << algorithmName(a);
        EXPECT_EQ(c.negative, 0u) << algorithmName(a);
        double sum = 0;
        for (float v : img.rgb) {
            EXPECT_TRUE(std::isfinite(v));
            sum += v;
        }
        if (a == Algorithm::BPT) {
            EXPECT_GT(sum, 0.0) << "a black image";
        }
    }
}

TEST_P(Classroom, TechniquePlanFollowsTheSceneContents) {
    const Expect& e = GetParam();
    Scene sc = scenes::loadScene(e.name, 16, 16);
    const int K = 10;
    TechniquePlan plan(sc, K, TechniqueMask::all(K));
    for (int k = 1; k <= K; ++k)
        for (int s = 0; s <= k + 1; ++s) {
            const int t = k + 1 - s;
            const TechniqueInfo& i = plan.info(s, t);
            std::string why;
            if (t == 0)
                why = "pinhole";  // every classroom camera is a pinhole
            else if (s == 0 && e.deltaLightsOnly)
                why = "delta";
            else if (s == 1 && t == 1 && e.directionalOnly)
                why = "directional";
            EXPECT_EQ(i.possible, why.empty()) << e.name << " " << techniqueName(i.st) << ": " << i.reason;
            if (!why.empty()) {
                EXPECT_NE(i.reason.find(why), std::string::npos)
                    << e.name << " " << techniqueName(i.st) << ": " << i.reason;
            }
        }
}

INSTANTIATE_TEST_SUITE_P(Scenes, Classroom, ::testing::ValuesIn(kScenes), [](const auto& info) {
    std::string n = info.param.name;
    for (char& c : n)
        if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
    return n;
});

// Only specular surfaces (glass, a mirror, a black emitter): every connection
// at a surface vertex is impossible; s=0 (eye path hits the light) and s=1,t=1 remain.
TEST(ClassroomPlan, SpecularOnlySceneKeepsOnlyUnconnectedTechniques) {
    Scene sc = scenes::loadScene("cornell-smallvcm-1", 8, 8);
    Scene spec;
    spec.materials = sc.materials;
    for (Material& m : spec.materials)
        if (m.type == MaterialType::Diffuse && !m.isBlack()) m.type = MaterialType::Mirror;
    for (const Mesh& m : sc.meshes) spec.meshes.push_back(m);
    for (const Sphere& s : sc.spheres) spec.spheres.push_back(s);
    spec.camera = sc.camera;
    spec.commit();
    TechniquePlan plan(spec, 5, TechniqueMask::all(5));
    for (int k = 1; k <= 5; ++k)
        for (int s = 0; s <= k + 1; ++s) {
            const int t = k + 1 - s;
            const bool expected = (s == 0 && t >= 2) || (s == 1 && t == 1);
            EXPECT_EQ(plan.info(s, t).possible, expected) << techniqueName({s, t}) << ": " << plan.info(s, t).reason;
        }
}

// sds: the mirrored caustic (light, glass, glass, floor, mirror, eye) is a path class no technique samples.
TEST(ClassroomPlan, SdsHasAPathClassNoTechniqueSamples) {
    Scene sds = scenes::loadScene("sds", 8, 8), cornell = scenes::loadScene("cornell", 8, 8);
    const auto missing = TechniquePlan(sds, 10, TechniqueMask::all(10)).uncoveredPathClasses(5);
    EXPECT_NE(std::find(missing.begin(), missing.end(), "L S S D S E"), missing.end());
    EXPECT_TRUE(TechniquePlan(cornell, 10, TechniqueMask::all(10)).uncoveredPathClasses(5).empty());
}

TEST(ClassroomList, EveryFileIsListedWithItsDescription) {
    std::map<std::string, scenes::SceneEntry> byName;
    for (const auto& e : scenes::builtinScenes()) byName[e.name] = e;
    for (const Expect& x : kScenes) {
        ASSERT_TRUE(byName.count(x.name)) << x.name << " is not listed";
        EXPECT_FALSE(byName[x.name].file.empty()) << x.name;
        Scene sc = scenes::loadScene(x.name, 8, 8);
        EXPECT_EQ(byName[x.name].summary, sc.description) << x.name << ": the list shows the file's own description";
    }
    EXPECT_TRUE(byName.count("furnace") && byName["furnace"].file.empty()) << "the built-in furnace keeps its name";
}

// PATHLAB_ASSETS points the lookup elsewhere.
TEST(ClassroomList, AssetsDirFromTheEnvironment) {
    const std::string dir = test::tempDir("assets");
    std::filesystem::create_directories(dir + "/scenes");
    std::filesystem::copy_file(test::sourceDir() + "/assets/scenes/caustic.gltf", dir + "/scenes/elsewhere.gltf");
    setenv("PATHLAB_ASSETS", dir.c_str(), 1);
    EXPECT_EQ(scenes::assetsDir(), dir);
    Scene sc = scenes::loadScene("elsewhere", 8, 8);
    EXPECT_EQ(sc.name, "caustic");
    EXPECT_THROW(scenes::loadScene("cornell", 8, 8), std::runtime_error);  // not in that directory
    unsetenv("PATHLAB_ASSETS");
    EXPECT_NO_THROW(scenes::loadScene("cornell", 8, 8));
}

// The committed files are the generator's output, byte for byte
// (regenerate: build/scenes/pathlab_make_scenes assets/scenes).
TEST(ClassroomFiles, AreUpToDateWithTheGenerator) {
    const std::string dir = test::tempDir("generated");
    const auto all = scenes::classroomScenes();
    EXPECT_EQ(all.size(), std::size(kScenes));
    for (const auto& c : all) {
        scenes::writeGltf(c.scene, dir + "/" + c.file, c.camera);
        auto slurp = [](const std::string& p) {
            std::ifstream f(p, std::ios::binary);
            return std::string((std::istreambuf_iterator<char>(f)), std::istreambuf_iterator<char>());
        };
        EXPECT_TRUE(slurp(dir + "/" + c.file) == slurp(test::sourceDir() + "/assets/scenes/" + c.file))
            << c.file << " differs from what classroom_scenes.cpp writes: regenerate it";
    }
}

// The quiz: under light tracing (t <= 1) the glass sphere is black; path tracing sees through it.
TEST(ClassroomTeaching, GlassSphereIsBlackUnderLightTracing) {
    Scene sc = scenes::loadScene("glass-sphere-black", 32, 24);
    int glass = -1;
    for (size_t i = 0; i < sc.materials.size(); ++i)
        if (sc.materials[i].type == MaterialType::Glass) glass = int(i);
    ASSERT_GE(glass, 0);
    // Pixels whose whole footprint (corners and centre) sees the glass first.
    std::vector<std::pair<int, int>> onGlass;
    for (int y = 0; y < 24; ++y)
        for (int x = 0; x < 32; ++x) {
            bool all = true;
            for (auto [dx, dy] : {std::pair{0.f, 0.f}, {1.f, 0.f}, {0.f, 1.f}, {1.f, 1.f}, {0.5f, 0.5f}}) {
                CameraRay r = sc.camera.generateRay(float(x) + dx, float(y) + dy, 0.5f, 0.5f);
                Hit h;
                all = all && sc.intersect(r.lensPoint, r.dir, 0.f, INFINITY, h) && h.material == glass;
            }
            if (all) onGlass.push_back({x, y});
        }
    ASSERT_GT(onGlass.size(), 20u);
    RenderSettings lt, pt;
    lt.algorithm = Algorithm::LT;
    pt.algorithm = Algorithm::PT;
    const Image a = test::render(sc, lt, 8), b = test::render(sc, pt, 8);
    double sumLt = 0, sumPt = 0, sumLtAll = 0;
    for (auto [x, y] : onGlass) {
        sumLt += a.at(x, y).x + a.at(x, y).y + a.at(x, y).z;
        sumPt += b.at(x, y).x + b.at(x, y).y + b.at(x, y).z;
    }
    for (float v : a.rgb) sumLtAll += v;
    EXPECT_EQ(sumLt, 0.0) << "light tracing reached the glass sphere";
    EXPECT_GT(sumPt / onGlass.size(), 0.05) << "path tracing should see through the glass";
    EXPECT_GT(sumLtAll, 0.0) << "light tracing must light the rest";
}

// L = rho I h / (pi (h^2 + x^2)^1.5) through the glTF file (intensity in candela / 683).
TEST(ClassroomTeaching, PointOverPlaneFileMatchesItsClosedForm) {
    const int W = 16;
    Scene sc = scenes::loadScene("point-over-plane.gltf", W, W);
    RenderSettings s;
    s.algorithm = Algorithm::PT;
    ProgressiveRenderer r(sc, s, false, 2);
    for (int i = 0; i < 64; ++i) r.renderIteration();
    const Image img = r.film().image(), se = r.film().standardError();
    const float rho = 0.5f, I = 10.f, h = 1.f;
    for (int py = W / 2 - 2; py < W / 2 + 2; ++py)
        for (int px = W / 2 - 2; px < W / 2 + 2; ++px) {
            // The pixel's mean radiance: average of L over its footprint on the plane (parallel to the image).
            double expect = 0;
            const int n = 64;
            for (int j = 0; j < n; ++j)
                for (int i = 0; i < n; ++i) {
                    CameraRay ray = sc.camera.generateRay(px + (i + 0.5f) / n, py + (j + 0.5f) / n, 0.5f, 0.5f);
                    const Vec3 p = ray.lensPoint + ray.dir * (-ray.lensPoint.z / ray.dir.z);
                    const double x2 = p.x * p.x + p.y * p.y;
                    expect += rho * I * h / (kPi * std::pow(h * h + x2, 1.5));
                }
            expect /= n * n;
            EXPECT_NEAR(img.at(px, py).x, expect, 5.0 * se.at(px, py).x + 1e-4 * expect) << "pixel " << px << "," << py;
        }
}

}  // namespace
