// Renderer scene -> glTF 2.0 file (.gltf with the buffer embedded, or .glb),
// the inverse of gltf_loader.h: what the classroom scene generator and the
// tests use. glTF fields carry what glTF can say (so the file opens in any
// viewer); extras.pathlab carries the rest (gltf_extras.h). Loading the
// written file gives back the same scene, field by field, except textures
// (stored as 8-bit sRGB PNG).
#pragma once
#include <optional>
#include <string>
#include "renderer/scene.h"

namespace pl::scenes {

// The camera as its constructor takes it. Written as the camera node's matrix
// (-forward and up in its columns, exactly), so that loading calls Camera()
// with the very same numbers.
struct CameraSpec {
    Vec3 position{0.f}, forward{0.f, 0.f, -1.f}, up{0.f, 1.f, 0.f};
    float fovX = 45.f;
    int width = 512, height = 512;
    float lensRadius = 0.f, focusDistance = 1.f;
    static CameraSpec of(const Camera& c);
};

// Throws std::runtime_error("FILE: problem").
void writeGltf(const Scene& scene, const std::string& path, const std::optional<CameraSpec>& camera = std::nullopt);

}  // namespace pl::scenes
