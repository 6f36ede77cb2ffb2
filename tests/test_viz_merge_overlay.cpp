// Vertex merging in the scene view, drawn headless and read back with a
// known small set of light vertices: each stored vertex is a point of its
// depth's colour where glm's lookAt/perspective (the textbook pipeline)
// projects it, nothing changes anywhere else, a vertex behind a wall is
// hidden, and so is one whose lit side faces away; the merge radius r is a disc whose projected radius is the closed
// form r f / d of a disc facing the camera at distance d, and the vertices
// the query found are drawn on it. Each check is also run on a variant that
// must fail (no cloud, an edge-on disc).
#include <gtest/gtest.h>
#include <glm/gtc/matrix_transform.hpp>
#include <cmath>
#include "scenes/scene_library.h"
#include "viz/canvas.h"
#include "viz/headless_context.h"
#include "viz/scene_view.h"

using namespace pl;
using namespace pl::viz;

namespace {

bool near(const uint8_t* p, const Colour& c, int tol = 2) {
    return std::abs(p[0] - int(std::lround(c.x * 255))) <= tol && std::abs(p[1] - int(std::lround(c.y * 255))) <= tol &&
           std::abs(p[2] - int(std::lround(c.z * 255))) <= tol;
}

bool samePixel(const Rgba8Image& a, const Rgba8Image& b, int x, int y) {
    return std::equal(a.at(x, y), a.at(x, y) + 3, b.at(x, y));
}

glm::vec2 projectHere(const OrbitCamera& cam, int w, int h, const Vec3& p) {
    glm::mat4 V = glm::lookAt(cam.eye(), cam.target, cam.up);
    glm::mat4 P = glm::perspective(glm::radians(cam.fovY), float(w) / float(h), 0.01f, 1000.f);
    glm::vec4 c = P * V * glm::vec4(p, 1.f);
    return {(c.x / c.w * 0.5f + 0.5f) * float(w), (0.5f - c.y / c.w * 0.5f) * float(h)};
}

class MergeOverlayTest : public ::testing::Test {
protected:
    static void SetUpTestSuite() { context_ = new HeadlessContext(); }
    static void TearDownTestSuite() {
        delete context_;
        context_ = nullptr;
    }
    static HeadlessContext* context_;
    static constexpr int W = 640, H = 480;

    void SetUp() override {
        scene_ = std::make_shared<const Scene>(scenes::loadScene("cornell-smallvcm-diffuse", 32, 32));
    }
    Rgba8Image draw(const OrbitCamera& cam, std::shared_ptr<const LightVertexCloud> cloud, const MergeOverlay* merge,
                    std::vector<float>* radii = nullptr) {
        SceneView view;
        view.setScene(scene_);
        view.setLightVertices(std::move(cloud), LightVertexColouring::Depth);
        Framebuffer fb;
        fb.resize(W, H);
        fb.bind();
        Canvas c;
        c.begin(W, H);
        SceneViewOptions opt;
        opt.legend = false;
        opt.frustum = false;
        PathOverlay overlay;
        overlay.merge = merge;
        ProjectedPath p = view.draw(c, {0, 0, float(W), float(H)}, H, cam, opt, overlay);
        c.end();
        if (radii) *radii = p.mergeDiscRadii;
        return fb.read();
    }
    std::shared_ptr<const Scene> scene_;
};
HeadlessContext* MergeOverlayTest::context_ = nullptr;

}  // namespace

TEST_F(MergeOverlayTest, StoredVerticesArePointsWhereTheyAreAndNowhereElse) {
    const OrbitCamera cam = defaultOrbit(*scene_);
    const BoundingSphere b = scene_->bounds();
    auto cloud = std::make_shared<LightVertexCloud>();
    // Four vertices in the room's air (in front of every wall), one of each depth colour.
    const float s = 0.25f * b.radius;
    const Vec3 at[4] = {b.center + Vec3(s, 0, 0), b.center + Vec3(-s, 0, 0.5f * s), b.center + Vec3(0, s, -0.5f * s),
                        b.center + Vec3(0, -s, 0)};
    auto facing = [&](const Vec3& p) { return glm::normalize(cam.eye() - p); };
    for (int i = 0; i < 4; ++i) cloud->points.push_back({at[i], facing(at[i]), Rgb(1.f), uint16_t(i + 1)});
    // A fifth behind the wall the view looks at: the ray from the eye through the centre, past its hit.
    const Vec3 dir = glm::normalize(b.center - cam.eye());
    Hit hit;
    ASSERT_TRUE(scene_->intersect(b.center, dir, 1e-4f, 1e30f, hit));
    const Vec3 behind = hit.p + dir * (0.05f * b.radius);
    cloud->points.push_back({behind, facing(behind), Rgb(1.f), 1});
    // A sixth in the air whose lit side faces away (as on a cut-away wall): not drawn.
    const Vec3 away = b.center + Vec3(0, 0, s);
    cloud->points.push_back({away, -facing(away), Rgb(1.f), 1});
    const float size = lightVertexPointSize(cloud->points.size(), {0, 0, float(W), float(H)});
    EXPECT_EQ(size, 3.f);

    const Rgba8Image bare = draw(cam, nullptr, nullptr);
    const Rgba8Image shot = draw(cam, cloud, nullptr);
    std::vector<glm::vec2> where;
    for (const LightVertexPoint& v : cloud->points) where.push_back(projectHere(cam, W, H, v.p));
    for (int i = 0; i < 4; ++i) {
        const glm::vec2 p = where[size_t(i)];
        ASSERT_TRUE(p.x > 4 && p.y > 4 && p.x < W - 4 && p.y < H - 4) << i;
        EXPECT_TRUE(near(shot.at(int(p.x), int(p.y)), depthColour(i + 1)))
            << "y" << i + 1 << " at " << p.x << "," << p.y;
        EXPECT_FALSE(near(bare.at(int(p.x), int(p.y)), depthColour(i + 1))) << "the check fails without the cloud";
    }
    for (int i : {4, 5}) {
        const glm::vec2 hidden = where[size_t(i)];
        EXPECT_TRUE(samePixel(shot, bare, int(hidden.x), int(hidden.y)))
            << (i == 4 ? "a vertex behind the wall shows" : "a vertex lit from behind shows");
    }
    // Nothing else changed: every differing pixel is within the point size of a visible vertex.
    int differing = 0;
    for (int y = 0; y < H; ++y)
        for (int x = 0; x < W; ++x) {
            if (samePixel(shot, bare, x, y)) continue;
            ++differing;
            bool close = false;
            for (int i = 0; i < 4; ++i)
                close |= std::abs(float(x) + 0.5f - where[size_t(i)].x) <= 0.5f * size + 0.01f &&
                         std::abs(float(y) + 0.5f - where[size_t(i)].y) <= 0.5f * size + 0.01f;
            EXPECT_TRUE(close) << "pixel " << x << "," << y << " changed away from every vertex";
        }
    EXPECT_GE(differing, 4);
    EXPECT_LE(differing, 4 * int((size + 1) * (size + 1)));
}

TEST_F(MergeOverlayTest, MergeDiscHasTheProjectedRadiusOfRAndShowsTheFoundVertices) {
    const BoundingSphere b = scene_->bounds();
    OrbitCamera cam = defaultOrbit(*scene_);
    cam.target = b.center;
    const float r = 0.05f * cam.distance;
    // The closed form: a disc facing the camera at distance d on the axis projects to a
    // circle of radius r f / d, f = (H / 2) / tan(fovY / 2) (exact up to r^2 / d^2 here).
    const float d = cam.distance, f = 0.5f * float(H) / std::tan(glm::radians(cam.fovY) * 0.5f);
    const float R = r * f / d;
    ASSERT_GT(R, 20.f);
    MergeQueryResult m;
    m.radius = r;
    m.query.at = {b.center};
    const Vec3 toEye = glm::normalize(cam.eye() - b.center);
    const Frame frame(toEye);
    const Vec3 inside = b.center + 0.6f * r * frame.s;  // found by the query (given here)
    m.found = {{LightVertexPoint{inside, toEye, Rgb(1.f), 2}}};
    MergeOverlay o;
    o.merges = &m;
    o.normals = {toEye};
    o.labels = false;
    const Rgba8Image bare = draw(cam, nullptr, nullptr);
    std::vector<float> radii;
    const Rgba8Image shot = draw(cam, nullptr, &o, &radii);
    ASSERT_EQ(radii.size(), 1u);
    EXPECT_NEAR(radii[0], R, 0.5f);
    const glm::vec2 c = projectHere(cam, W, H, b.center);
    // Covered inside R (less its outline's width and a pixel), untouched beyond R + 2.
    auto covered = [&](const Rgba8Image& img, float rho) {
        int n = 0, total = 0;
        for (int k = 0; k < 36; ++k) {
            const float a = 2.f * kPi * (float(k) + 0.5f) / 36.f;
            const glm::vec2 p = c + rho * glm::vec2(std::cos(a), std::sin(a));
            if (glm::length(projectHere(cam, W, H, inside) - p) < 8.f) continue;  // the found vertex's marker
            ++total;
            n += !samePixel(img, bare, int(p.x), int(p.y));
        }
        return std::pair{n, total};
    };
    for (float rho : {0.3f * R, 0.7f * R, R - 3.f}) {
        auto [n, total] = covered(shot, rho);
        EXPECT_EQ(n, total) << "at " << rho << " of R = " << R;
    }
    for (float rho : {R + 3.f, 1.5f * R}) {
        auto [n, total] = covered(shot, rho);
        EXPECT_EQ(n, 0) << "at " << rho << " of R = " << R;
    }
    const glm::vec2 pf = projectHere(cam, W, H, inside);
    EXPECT_TRUE(near(shot.at(int(pf.x), int(pf.y)), depthColour(2))) << "the found vertex is drawn";
    // The variant that must fail: the same disc edge-on leaves most of the ring at 0.7 R uncovered.
    o.normals = {frame.t};
    const Rgba8Image edgeOn = draw(cam, nullptr, &o);
    auto [n, total] = covered(edgeOn, 0.7f * R);
    EXPECT_LT(n, total / 2);
}
