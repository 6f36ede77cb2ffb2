// The scenes a user can name: built-in classroom scenes defined in code, and
// scene files (glTF 2.0). Each says what it teaches.
#pragma once
#include <string>
#include <vector>
#include "renderer/scene.h"

namespace pl::scenes {

struct SceneEntry {
    std::string name;
    std::string summary;  // one line
};

std::vector<SceneEntry> builtinScenes();

// A built-in name (optionally with parameters, "furnace:albedo=0.8,emission=2")
// or a .gltf/.glb file. width/height <= 0 keep the scene's own resolution.
// Throws std::runtime_error with a one-line message naming the scene or file.
Scene loadScene(const std::string& nameOrFile, int width = 0, int height = 0);

// Built-in scenes (builtin_scenes.cpp).
Scene cornellSmallVcm(bool glossyFloor, bool largeMirrorSphere);
Scene furnace(float albedo, float emission, float radius);
Scene pointOverPlane(float intensity, float height, float albedo);

}  // namespace pl::scenes
