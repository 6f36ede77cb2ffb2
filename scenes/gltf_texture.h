// glTF images and textures (glTF 2.0 sections 3.8.4, 5.1): decoding with
// stb_image under size limits, and 8-bit sRGB texels to the renderer's
// linear RGB.
#pragma once
#include <string>
#include <vector>
#include "gltf_extras.h"
#include "renderer/scene.h"

namespace pl::scenes::gltf {

// tinygltf's image callback: decodes PNG/JPEG to 8-bit RGBA. An image that
// does not decode, or is larger than kMaxTexels, is left empty with a
// warning (its texture is then ignored): the scene still renders.
constexpr long long kMaxTexels = 1LL << 26;
bool decodeImage(tinygltf::Image* image, int index, std::string* err, std::string* warn, int, int,
                 const unsigned char* bytes, int size, void*);

// The sRGB transfer function (IEC 61966-2-1), 8-bit code value -> linear.
float srgbToLinear(float encoded);

// glTF texture `index` as linear RGB (baseColor and emissive textures are
// sRGB-encoded). Returns false (and adds a warning) when it has no usable image.
bool convertTexture(const tinygltf::Model& model, int index, const std::string& what, Texture& out,
                    std::vector<std::string>& warnings);

Rgb averageTexel(const Texture& t);

}  // namespace pl::scenes::gltf
