// Renderer-only data in glTF `extras` (glTF 2.0 section 3.12): what glTF
// has no field for lives under extras.pathlab of the object it belongs to,
// so that the file still opens in Blender or any viewer:
//   scene:    {"name", "description", "environment": [r,g,b] (radiance)}
//   node:     {"sphere": {"center": [x,y,z], "radius": r, "inward": bool}}
//   material: {"type": "diffuse"|"mirror"|"glass", "diffuse": [r,g,b],
//              "phong": [r,g,b], "phongExponent": n, "specular": [r,g,b], "ior": eta}
//   camera:   {"width": W, "height": H, "lensRadius": r, "focusDistance": d}
// Every getter throws GltfError naming `what` when a value has the wrong type.
#pragma once
#include <optional>
#include <stdexcept>
#include <string>
#include <tiny_gltf.h>
#include "renderer/vecmath.h"

namespace pl::scenes::gltf {

// A problem in the file; the loader prefixes it with the file name.
struct GltfError : std::runtime_error {
    using std::runtime_error::runtime_error;
};

// extras.pathlab of an object (a null Value when absent). Throws when
// extras.pathlab exists but is not an object.
const tinygltf::Value& pathlabExtras(const tinygltf::Value& extras, const std::string& what);

std::optional<double> extraNumber(const tinygltf::Value& obj, const char* key, const std::string& what);
std::optional<Vec3> extraVec3(const tinygltf::Value& obj, const char* key, const std::string& what);
std::optional<std::string> extraString(const tinygltf::Value& obj, const char* key, const std::string& what);
std::optional<bool> extraBool(const tinygltf::Value& obj, const char* key, const std::string& what);
// An extension's parameter object (null Value when the extension is absent).
const tinygltf::Value& extension(const tinygltf::ExtensionMap& ext, const char* name);

}  // namespace pl::scenes::gltf
