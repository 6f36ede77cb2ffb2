// The path inspector's arithmetic: for random samples of every classroom scene
// and every technique the renderer evaluated, the product of the listed
// factors is the recorded f/p (relative 1e-5: the same float numbers
// multiplied in another order), and the weight times f/p is what the film
// received. The tables and the JSON name materials and lights.
#include <gtest/gtest.h>
#include <cmath>
#include <set>
#include "io/render_output.h"
#include "renderer/bpt.h"
#include "renderer/rng.h"
#include "scenes/classroom_scenes.h"
#include "scenes/scene_library.h"

namespace pl {
namespace {

struct NullSink : ContributionSink {
    void add(const Contribution&) override {}
};

double relativeError(const Rgb& a, const Rgb& b) {
    const double scale = std::max({std::abs(b.x), std::abs(b.y), std::abs(b.z), 1e-30f});
    return std::max({std::abs(a.x - b.x), std::abs(a.y - b.y), std::abs(a.z - b.z)}) / scale;
}

struct Covered {
    std::set<std::string> kinds;  // "s=0", "s=1", "t=0", "t=1", "s,t>=2"
};

void checkScene(const std::string& spec, Algorithm a, Covered& cov, int samples = 60) {
    Scene scene = scenes::loadScene(spec, 48, 48);
    RenderSettings st;
    st.algorithm = a;
    st.maxLength = 7;
    st.seed = 11;
    BidirectionalIntegrator integ(scene, st);
    NullSink sink;
    BidirectionalIntegrator::Scratch sc;
    CounterRng pick(3, 0, 0, Stream::Eye);
    int checked = 0;
    for (int i = 0; i < samples; ++i) {
        const int x = std::min(47, int(pick.next() * 48)), y = std::min(47, int(pick.next() * 48));
        PathRecord rec;
        integ.sample(x, y, uint64_t(i), sink, sc, &rec);
        for (const TechniqueRecord& t : rec.techniques) {
            const std::string what = spec + " " + techniqueName(t.st) + " sample " + std::to_string(i);
            ASSERT_FALSE(t.factors.empty()) << what;
            Rgb product(1.f);
            for (const FactorRecord& f : t.factors) product *= f.value;
            EXPECT_LE(relativeError(product, t.unweighted), 1e-5) << what;
            const Rgb expected = t.visible ? t.unweighted * float(t.weight) : Rgb(0.f);
            EXPECT_LE(relativeError(t.weighted, expected), 1e-6) << what;
            if (t.st.s >= 1 && t.st.t >= 1 && !isBlack(t.unweighted)) {
                EXPECT_GT(t.G, 0.0) << what;
            }
            EXPECT_EQ(t.pathClass.size(), size_t(t.st.k() + 1)) << what;  // x0 .. xk
            EXPECT_EQ(t.pathClass.front(), 'L') << what;
            EXPECT_EQ(t.pathClass.back(), 'E') << what;
            cov.kinds.insert(t.st.s == 0   ? "s=0"
                             : t.st.t == 0 ? "t=0"
                             : t.st.s == 1 ? "s=1"
                             : t.st.t == 1 ? "t=1"
                                           : "s,t>=2");
            ++checked;
        }
    }
    EXPECT_GT(checked, 0) << spec;
}

TEST(InspectorFactors, ProductIsFOverPForEveryClassroomScene) {
    Covered cov;
    for (const scenes::ClassroomScene& c : scenes::classroomScenes())
        checkScene(std::string(PATHLAB_SOURCE_DIR) + "/assets/scenes/" + c.file, Algorithm::BPT, cov);
    checkScene("cornell-smallvcm", Algorithm::BPT, cov);
    checkScene("furnace:lens=0.1", Algorithm::BPT, cov, 4000);  // t = 0: a light subpath must hit the lens
    EXPECT_EQ(cov.kinds.size(), 5u) << "every kind of technique: s=0, s=1, t=0, t=1, s,t>=2";
}

TEST(InspectorFactors, OneOneListsLeGAndWe) {
    Scene scene = scenes::loadScene("cornell-smallvcm", 48, 48);
    RenderSettings st;
    st.maxLength = 3;
    BidirectionalIntegrator integ(scene, st);
    NullSink sink;
    BidirectionalIntegrator::Scratch sc;
    for (uint64_t i = 0; i < 64; ++i) {
        PathRecord rec;
        integ.sample(24, 24, i, sink, sc, &rec);
        for (const TechniqueRecord& t : rec.techniques)
            if (t.st.s == 1 && t.st.t == 1 && !isBlack(t.unweighted)) {
                std::vector<std::string> names;
                for (const FactorRecord& f : t.factors) names.push_back(f.name);
                EXPECT_EQ(names, (std::vector<std::string>{"beta(y0)", "Le", "G(y0,z0)", "We/p(z0)", "1/N_L"}));
                EXPECT_GT(t.G, 0.0);
                return;
            }
    }
    FAIL() << "no (1,1) contribution in 64 samples";
}

TEST(InspectorFactors, JsonNamesMaterialsAndLights) {
    Scene scene = scenes::loadScene("cornell-smallvcm", 48, 48);
    RenderSettings st;
    st.maxLength = 4;
    BidirectionalIntegrator integ(scene, st);
    NullSink sink;
    BidirectionalIntegrator::Scratch sc;
    std::set<std::string> materials, lights;
    for (uint64_t i = 0; i < 32; ++i) {
        PathRecord rec;
        integ.sample(24, 40, i, sink, sc, &rec);
        const nlohmann::json j = pathRecordJson(rec);
        for (const char* side : {"light_subpath", "eye_subpath"})
            for (const auto& v : j[side]) {
                materials.insert(v["material_name"].get<std::string>());
                lights.insert(v["light_name"].get<std::string>());
            }
        for (const auto& t : j["techniques"]) {
            ASSERT_TRUE(t.contains("factors"));
            ASSERT_TRUE(t.contains("path_class"));
            for (const auto& f : t["factors"]) {
                EXPECT_TRUE(f["name"].is_string());
                EXPECT_EQ(f["value"].size(), 3u);
            }
        }
    }
    EXPECT_TRUE(materials.count("glossy floor")) << "the eye subpath of a pixel looking at the floor";
    EXPECT_TRUE(lights.count("light box")) << "y0 lies on the light box";
}

TEST(InspectorFactors, ClassroomLightsHaveTheirNames) {
    Scene scene = scenes::loadScene(std::string(PATHLAB_SOURCE_DIR) + "/assets/scenes/veach-mis.gltf", 32, 32);
    ASSERT_EQ(scene.lights.size(), 4u);
    for (int i = 0; i < 4; ++i) EXPECT_EQ(scene.lights[size_t(i)].name, "sphere light " + std::to_string(i + 1));
}

}  // namespace
}  // namespace pl
