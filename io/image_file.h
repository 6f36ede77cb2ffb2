// Image files: .exr (tinyexr, float32), .hdr and .png (stb; PNG is clamped
// and sRGB-encoded after scaling by `exposure`), .pfm.
#pragma once
#include <string>
#include "renderer/image.h"

namespace pl {

// Throws std::runtime_error("FILE: reason") on failure.
void writeImage(const std::string& path, const Image& img, float exposure = 1.f);
Image readImage(const std::string& path);  // .exr, .pfm or .hdr (rgbe_file.h)

}  // namespace pl
