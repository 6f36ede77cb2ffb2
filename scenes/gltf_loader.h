// glTF 2.0 files (.gltf with external or embedded buffers, .glb) -> renderer
// scenes, through tinygltf. Errors are one line, "FILE: problem", thrown as
// std::runtime_error; problems the render survives (a skipped line
// primitive, dropped zero-area triangles, an ignored texture) are returned
// as warnings, "FILE: problem", one per line. tinygltf's own messages are
// captured the same way, never printed.
#pragma once
#include <string>
#include <vector>
#include "renderer/scene.h"

namespace pl::scenes {

// `camera`: name of the camera (or its node) to render from; empty = the first.
// The scene is not committed (loadScene does that).
Scene loadGltf(const std::string& path, const std::string& camera, std::vector<std::string>& warnings);

// The same from bytes in memory (.glb when they start with "glTF"); external
// files are looked up in `baseDir`; `name` stands for the file in messages.
Scene loadGltfFromMemory(const unsigned char* data, size_t size, const std::string& name, const std::string& baseDir,
                         const std::string& camera, std::vector<std::string>& warnings);

}  // namespace pl::scenes
