// A Phong lobe sharp enough (exponent 1e5, no diffuse part) that glTF's
// approximation of it (metallic 1, roughness 0.047 <= kMirrorRoughness)
// reads as an ideal mirror must come back from a glTF file as the Phong lobe
// it was (stress cases phong-near-mirror and specular-wedge): the writer
// says so in extras.pathlab.type. As a mirror, every vertex on it was a
// delta and next-event estimation silently disappeared.
#include <gtest/gtest.h>
#include <filesystem>
#include "scenes/gltf_writer.h"
#include "scenes/scene_library.h"

using namespace pl;

TEST(StressGltfPhong, SharpPhongLobeSurvivesTheRoundTrip) {
    Scene sc;
    for (float rhoD : {0.f, 0.02f}) {
        Material m;
        m.name = "sharp Phong " + std::to_string(rhoD);
        m.diffuse = Rgb(rhoD);
        m.phong = Rgb(0.9f);
        m.phongExponent = 1e5f;
        sc.materials.push_back(m);
    }
    for (int i = 0; i < 2; ++i) {
        Mesh q;
        const float z = float(i);
        q.positions = {{-1, -1, z}, {1, -1, z}, {1, 1, z}, {-1, 1, z}};
        q.triangles = {{0, 1, 2}, {2, 3, 0}};
        q.material = i;
        sc.meshes.push_back(q);
    }
    Light l;
    l.type = LightType::Point;
    l.position = Vec3(0, 0, 3);
    l.emission = Rgb(1.f);
    sc.lights.push_back(l);
    sc.camera = Camera(Vec3(0, -3, 3), Vec3(0, 1, -1), Vec3(0, 0, 1), 40.f, 8, 8);
    const std::string path = (std::filesystem::temp_directory_path() / "pathlab_test_sharp_phong.gltf").string();
    scenes::writeGltf(sc, path);
    Scene back = scenes::loadScene(path);
    std::filesystem::remove(path);
    ASSERT_GE(back.materials.size(), 2u);
    for (int i = 0; i < 2; ++i) {
        const Material& m = back.materials[size_t(i)];
        EXPECT_EQ(m.type, MaterialType::Diffuse) << m.name << ": loaded as a mirror or glass";
        EXPECT_FLOAT_EQ(m.phongExponent, 1e5f) << m.name;
        EXPECT_FLOAT_EQ(m.phong.x, 0.9f) << m.name;
    }
}
