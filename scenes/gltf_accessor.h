// Reading glTF accessors (glTF 2.0 section 3.6): typed views into buffers.
// Every offset, stride and count is checked against the buffer it points
// into before a byte is read, so a malformed file gives an error, not a crash.
#pragma once
#include <cstdint>
#include <string>
#include <vector>
#include "gltf_extras.h"

namespace pl::scenes::gltf {

// `components` numbers per element (2 = VEC2, 3 = VEC3), converted to float;
// normalized integer types map to [0, 1] (or [-1, 1]). Accessors without a
// bufferView read as zeros (as the spec says). Throws GltfError naming `what`.
std::vector<float> readFloats(const tinygltf::Model& model, int accessor, int components, const std::string& what);

// Scalar unsigned indices (UNSIGNED_BYTE, UNSIGNED_SHORT or UNSIGNED_INT).
std::vector<uint32_t> readIndices(const tinygltf::Model& model, int accessor, const std::string& what);

}  // namespace pl::scenes::gltf
