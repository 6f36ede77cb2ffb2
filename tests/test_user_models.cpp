// Models as a user brings them (tests/user_models, written by
// make_user_models.py): no light, mostly no camera. Each renders under the
// default light (a constant white environment of radiance Le = 1, with a
// one-line warning naming it), finite and not black, from the default view
// of its bounds; with the default light switched off it is refused as before.
#include <gtest/gtest.h>
#include <cmath>
#include "scenes_test_support.h"

using namespace pl;

namespace {

const char* const kModels[] = {"cube.gltf", "textured-sphere.gltf", "transmission.gltf", "hierarchy.gltf",
                               "instancing.gltf"};

std::string modelPath(const std::string& name) { return test::sourceDir() + "/tests/user_models/" + name; }

Scene load(const std::string& path, std::vector<std::string>& warnings, bool defaultLight = true) {
    scenes::LoadOptions o;
    o.width = 48;
    o.height = 36;
    o.warnings = &warnings;
    o.defaultLight = defaultLight;
    return scenes::loadScene(path, o);
}

RenderSettings settings(Algorithm a) {
    RenderSettings s;
    s.algorithm = a;
    s.maxLength = 8;
    s.seed = 7;
    return s;
}

TEST(UserModels, EachRendersUnderTheDefaultLightFiniteAndNotBlack) {
    for (const char* name : kModels) {
        SCOPED_TRACE(name);
        std::vector<std::string> warnings;
        const Scene sc = load(modelPath(name), warnings);
        int named = 0;
        for (const std::string& w : warnings)
            if (w.find("default light") != std::string::npos) {
                ++named;
                EXPECT_EQ(w.rfind(modelPath(name) + ": the scene has no light", 0), 0u) << w;
                EXPECT_NE(w.find("constant white environment of radiance 1"), std::string::npos) << w;
                EXPECT_NE(w.find("--no-default-light"), std::string::npos) << w;
                EXPECT_EQ(w.find('\n'), std::string::npos) << w;
            }
        EXPECT_EQ(named, 1);
        ASSERT_EQ(sc.lights.size(), 1u);
        EXPECT_EQ(sc.lights[0].type, LightType::Environment);
        for (Algorithm a : {Algorithm::PT, Algorithm::BPT}) {
            SampleCounters c;
            const Image img = test::render(sc, settings(a), 8, &c);
            EXPECT_EQ(c.nan + c.inf + c.negative, 0u);
            double sum = 0;
            int model = 0;  // pixels that do not show the bare environment (1, 1, 1)
            for (int y = 0; y < img.height; ++y)
                for (int x = 0; x < img.width; ++x) {
                    const Rgb v = img.at(x, y);
                    ASSERT_TRUE(std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z));
                    sum += (v.x + v.y + v.z) / 3;
                    model += std::abs(v.x - 1.f) + std::abs(v.y - 1.f) + std::abs(v.z - 1.f) > 0.05f;
                }
            const int n = img.width * img.height;
            EXPECT_GT(sum / n, 0.1) << "black";
            // The default camera frames the model: it covers a good part of the image, not all of it.
            EXPECT_GT(model, n / 10) << "the model is not in view";
            EXPECT_LT(model, n) << "no background in view";
        }
    }
}

// A convex diffuse cube (albedo rho = 0.5) under a constant environment Le:
// every point of it sees the unoccluded sky over its whole hemisphere and
// nothing else, so L = rho Le exactly (one bounce; no path can bounce twice);
// the background is Le. Checked at the centre of the view (the front face)
// within 5 standard errors, and at the corners exactly.
TEST(UserModels, CubeUnderTheDefaultLightShowsAlbedoTimesItsRadiance) {
    std::vector<std::string> warnings;
    const Scene sc = load(modelPath("cube.gltf"), warnings);
    const float Le = scenes::kDefaultLightRadiance;
    EXPECT_EQ(Le, 1.f);
    for (Algorithm a : {Algorithm::PT, Algorithm::BPT}) {
        SCOPED_TRACE(a == Algorithm::PT ? "pt" : "bpt");
        ProgressiveRenderer r(sc, settings(a), false, 2);
        for (int i = 0; i < 64; ++i) r.renderIteration();
        const Image img = r.film().image(), se = r.film().standardError();
        double sum = 0, var = 0;
        int n = 0;
        for (int y = img.height / 2 - 2; y < img.height / 2 + 2; ++y)
            for (int x = img.width / 2 - 2; x < img.width / 2 + 2; ++x)
                for (int ch = 0; ch < 3; ++ch) {
                    sum += img.rgb[(size_t(y) * img.width + x) * 3 + ch];
                    const double s = se.rgb[(size_t(y) * img.width + x) * 3 + ch];
                    var += s * s;
                    ++n;
                }
        const double mean = sum / n, seMean = std::sqrt(var) / n;
        EXPECT_NEAR(mean, 0.5 * Le, 5 * seMean + 1e-6) << "SE " << seMean;
        if (a != Algorithm::PT) continue;  // PT: the background is the one technique (0,2), exactly Le
        for (auto [x, y] :
             {std::pair{0, 0}, {img.width - 1, 0}, {0, img.height - 1}, {img.width - 1, img.height - 1}}) {
            EXPECT_NEAR(img.at(x, y).x, Le, 1e-6) << x << "," << y;
        }
    }
}

TEST(UserModels, WithoutTheDefaultLightEachIsRefusedInOneLine) {
    for (const char* name : kModels) {
        SCOPED_TRACE(name);
        std::vector<std::string> warnings;
        try {
            load(modelPath(name), warnings, false);
            ADD_FAILURE() << "loaded without a light";
        } catch (const std::runtime_error& e) {
            const std::string msg = e.what();
            EXPECT_EQ(msg.rfind(modelPath(name) + ": the scene has no light", 0), 0u) << msg;
            EXPECT_EQ(msg.find('\n'), std::string::npos) << msg;
        }
    }
}

// A scene with its own light gets no default light, and built-in scenes never do.
TEST(UserModels, ScenesWithLightsAreLeftAlone) {
    for (const char* spec : {"cornell", "furnace", "veach-mis"}) {
        std::vector<std::string> warnings;
        scenes::LoadOptions o;
        o.warnings = &warnings;
        const Scene sc = scenes::loadScene(spec, o);
        for (const std::string& w : warnings) EXPECT_EQ(w.find("default light"), std::string::npos) << w;
    }
}

}  // namespace
