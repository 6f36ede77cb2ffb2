// Radiance .hdr (RGBE) files, read with each value at the middle of its
// mantissa step (rgbe_file.cpp). Writing is stb's (image_file.cpp).
#pragma once
#include <string>
#include "renderer/image.h"

namespace pl {

// Throws std::runtime_error("FILE: reason").
Image readRgbe(const std::string& path);

}  // namespace pl
