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
    bool noDefaultLight = false;  // refuse a glTF scene without light instead of adding the default light
};

// render_command.cpp
int renderCommand(const RenderOptions& o);
// Without a subcommand in a build without the GUI: the default scene into pathlab-output/.
int renderDefaultScene();
// inspect_command.cpp: replays one sample and prints its path record.
int inspectCommand(const RenderOptions& o, int px, int py, uint64_t sample, bool json);
// scenes_command.cpp: the built-in scenes, or one scene's possible techniques.
int scenesCommand(const std::string& techniquesOf, int maxLength);

}  // namespace pl::app
