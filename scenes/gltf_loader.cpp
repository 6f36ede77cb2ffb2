// glTF 2.0 scenes (tinygltf). Placeholder until the scenes issue lands.
#include <stdexcept>
#include "scene_library.h"

namespace pl::scenes {
Scene loadGltf(const std::string& path) { throw std::runtime_error(path + ": glTF loading is not implemented yet"); }
}  // namespace pl::scenes
