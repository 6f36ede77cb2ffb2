// Option values written as text: a size "WxH" (512x512) and a pixel "X,Y"
// (12,34). Every option that takes one of them parses it here, so that all
// accept the same spellings and report a bad value in the same words.
#pragma once
#include <CLI/CLI.hpp>
#include <glm/vec2.hpp>
#include <map>
#include <string>
#include "renderer/render_settings.h"

namespace pl::app {

// A width and a height in pixels (an image, a window, a panel).
struct Extent {
    int width = 0, height = 0;
};

// "WxH" (or "WXH") with 1 <= W, H <= 16384. Throws std::invalid_argument
// "OPTION: expected WxH with 1..16384, got 'TEXT'".
Extent parseSize(const std::string& text, const std::string& option);

// "X,Y" with any integers (whether the pixel lies in the image is the
// command's check). Throws std::invalid_argument "OPTION: expected X,Y, got 'TEXT'".
glm::ivec2 parsePixel(const std::string& text, const std::string& option);

// For the options that name a file or directory to write: a value that
// starts with '-' is a flag that lost its place ("--stats --quiet" would
// otherwise write a file called "--quiet").
inline CLI::Validator outputPath() {
    return CLI::Validator(
        [](std::string& v) {
            return !v.empty() && v[0] == '-' ? "expected a file name, got '" + v + "'" : std::string();
        },
        "PATH");
}

// Every algorithm by its name ("pt", "lt", "bpt", "ppm", "bpm", "vcm"), for
// the flag, state-file and tour readers.
inline std::map<std::string, Algorithm> algorithmNames() {
    std::map<std::string, Algorithm> names;
    for (Algorithm a : kAlgorithms) names[algorithmName(a)] = a;
    return names;
}

}  // namespace pl::app
