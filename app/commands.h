// The command-line commands of `pathlab`. Each returns the process exit code.
#pragma once
#include <string>
#include "renderer/bpt.h"

namespace pl::app {

struct RenderOptions {
    std::string scene = "cornell-smallvcm";
    std::string camera;  // glTF scenes: the camera (or camera node) to render from; empty = the first
    RenderSettings settings;
    int spp = 16;
    double seconds = 0;  // > 0: render for this long instead of spp
    int width = 0, height = 0;
    int threads = 0;
    std::string out, techniqueImages, stats;
    bool quiet = false;
};

int renderCommand(const RenderOptions& o);
int inspectCommand(const RenderOptions& o, int px, int py, uint64_t sample, bool json);
int scenesCommand(const std::string& techniquesOf, int maxLength);

}  // namespace pl::app
