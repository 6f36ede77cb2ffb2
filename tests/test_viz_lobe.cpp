// The lobe at a vertex drawn headless in the scene view and read back: a
// mirror's delta lobe lights the pixels along the reflected direction and
// none along the direction mirrored the other way; a Lambert lobe is drawn
// above its surface, never below it.
#include <gtest/gtest.h>
#include <cstdlib>
#include <glm/gtc/matrix_transform.hpp>
#include "renderer/vertex_lobe.h"
#include "scenes/scene_builder.h"
#include "scenes/scene_library.h"
#include "viz/canvas.h"
#include "viz/headless_context.h"
#include "viz/lobe_view.h"
#include "viz/scene_view.h"

using namespace pl;
using namespace pl::viz;

namespace {

bool near(const uint8_t* p, const Colour& c, int tol = 12) {
    return std::abs(p[0] - int(std::lround(c.x * 255))) <= tol && std::abs(p[1] - int(std::lround(c.y * 255))) <= tol &&
           std::abs(p[2] - int(std::lround(c.z * 255))) <= tol;
}

// Screen position by the textbook pipeline: clip = P V p, NDC, then pixels (y down).
glm::vec2 projectHere(const OrbitCamera& cam, int w, int h, const Vec3& p) {
    glm::mat4 V = glm::lookAt(cam.eye(), cam.target, cam.up);
    glm::mat4 P = glm::perspective(glm::radians(cam.fovY), float(w) / float(h), 0.01f, 1000.f);
    glm::vec4 c = P * V * glm::vec4(p, 1.f);
    return {(c.x / c.w * 0.5f + 0.5f) * float(w), (0.5f - c.y / c.w * 0.5f) * float(h)};
}

class LobeViewTest : public ::testing::Test {
protected:
    static void SetUpTestSuite() { context_ = new HeadlessContext(); }
    static void TearDownTestSuite() {
        delete context_;
        context_ = nullptr;
    }
    static HeadlessContext* context_;

    Rgba8Image draw(std::shared_ptr<const Scene> scene, const OrbitCamera& cam, const LobeOverlay& lobe, int w, int h) {
        SceneView view;
        view.setScene(scene);
        Framebuffer fb;
        fb.resize(w, h);
        fb.bind();
        Canvas c;
        c.begin(w, h);
        SceneViewOptions opt;
        opt.legend = false;
        opt.frustum = false;
        PathOverlay overlay;
        overlay.lobe = &lobe;
        view.draw(c, {0, 0, float(w), float(h)}, h, cam, opt, overlay);
        c.end();
        return fb.read();
    }
};
HeadlessContext* LobeViewTest::context_ = nullptr;

const Vec3 kUp(0.f, 0.f, 1.f);  // the SmallVCM box is z up; its floor lies at z = -1.28

Lobe lobeOf(const Material& m, const Vec3& wFix) {
    return bsdfLobe(Bsdf(m, m.diffuse, kUp, kUp, glm::normalize(wFix), TransportMode::Radiance), kUp);
}

TEST_F(LobeViewTest, MirrorLobeLightsTheReflectedDirection) {
    auto scene = std::make_shared<const Scene>(scenes::loadScene("cornell-smallvcm-diffuse", 32, 32));
    const Lobe lobe = lobeOf(scenes::mirror("mirror"), Vec3(1.f, 0.f, 1.f));
    LobeOverlay o;
    o.at = Vec3(0.f, 0.f, -1.27f);
    o.lobe = &lobe;
    o.size = 1.f;
    const OrbitCamera cam = defaultOrbit(*scene);
    const int W = 640, H = 480;
    const Rgba8Image shot = draw(scene, cam, o, W, H);
    if (const char* dump = std::getenv("PATHLAB_DUMP_LOBE")) writePng(std::string(dump) + "-mirror.png", shot);
    const Vec3 reflected = glm::normalize(Vec3(-1.f, 0.f, 1.f)), other = glm::normalize(Vec3(1.f, 0.f, 1.f));
    for (float f : {0.3f, 0.5f, 0.7f, 0.9f}) {
        const glm::vec2 p = projectHere(cam, W, H, o.at + reflected * f), q = projectHere(cam, W, H, o.at + other * f);
        ASSERT_TRUE(p.x > 0 && p.y > 0 && p.x < W && p.y < H);
        EXPECT_TRUE(near(shot.at(int(p.x), int(p.y)), kLobeColour)) << "along the reflection at " << f;
        EXPECT_FALSE(near(shot.at(int(q.x), int(q.y)), kLobeColour)) << "along the other side at " << f;
    }
}

TEST_F(LobeViewTest, LambertLobeIsAboveItsSurface) {
    auto scene = std::make_shared<const Scene>(scenes::loadScene("cornell-smallvcm-diffuse", 32, 32));
    const Lobe lobe = lobeOf(scenes::diffuse("white", Rgb(0.8f)), Vec3(1.f, 0.f, 1.f));
    LobeOverlay o;
    o.at = Vec3(0.f, 0.f, -0.6f);  // in mid-air, so that below it the lobe could be seen
    o.lobe = &lobe;
    o.size = 0.5f;
    o.density = false;
    const OrbitCamera cam = defaultOrbit(*scene);
    const int W = 640, H = 480;
    const Rgba8Image shot = draw(scene, cam, o, W, H);
    if (const char* dump = std::getenv("PATHLAB_DUMP_LOBE")) writePng(std::string(dump) + "-lambert.png", shot);
    int lit = 0;
    for (int y = 0; y < H; ++y)
        for (int x = 0; x < W; ++x) lit += near(shot.at(x, y), kLobeColour);
    EXPECT_GT(lit, 200) << "the lobe is drawn";
    // f cos = rho/pi cos: a sphere of diameter `size` on the normal; nothing below the vertex.
    for (float f : {0.2f, 0.35f, 0.5f}) {
        const glm::vec2 below = projectHere(cam, W, H, o.at - kUp * f);
        for (int dx = -2; dx <= 2; ++dx) EXPECT_FALSE(near(shot.at(int(below.x) + dx, int(below.y)), kLobeColour)) << f;
    }
}

}  // namespace
