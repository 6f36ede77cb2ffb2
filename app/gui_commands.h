// The GUI's command-line entry points: `pathlab gui`, `pathlab screenshot`,
// and `pathlab` without arguments (the GUI, or a headless render when there
// is no display). Each returns the process exit code.
#pragma once
#include <string>
#include "gui_actions.h"
#include "gui_app.h"
#include "gui_state.h"

namespace pl::app {

struct GuiOptions {
    GuiState state;
    int threads = 0;
    int frames = 0;             // > 0: quit after this many frames (tests)
    std::string screenshot;     // with frames: the window's last frame as PNG
    std::string saveState;      // on quit: the state as JSON
    std::string stateFile;      // the state file it started from (the state field shows it)
    std::string tour;           // a built-in tour or a tour file: start presenting it
    bool checkDrawing = false;  // tests: compare every incremental frame with a full redraw
    int windowWidth = 1600, windowHeight = 1000;
    float uiScale = 0.f;   // 0: from the monitor's content scale
    ActionScript actions;  // --actions: a scripted session (gui_action_runner.h)
};

struct ScreenshotOptions {
    GuiState state;
    std::string panel = "window";  // render | scene | grid | inspector | error | window
    int spp = 4;
    int threads = 0;
    int width = 0, height = 0;  // window / scene panel size (0: default)
    std::string out;
    bool quiet = false;
    int pixelStudy = 0;  // > 0: study the pixel over this many samples and inspect its brightest contribution
};

int guiCommand(const GuiOptions& o);
int screenshotCommand(const ScreenshotOptions& o);
// No display: one line saying so, then the default scene rendered headless
// into pathlab-output/ (the image and a window screenshot).
int headlessFallback(const GuiOptions& o, const std::string& why);

// Draws `frames` frames of the whole window offscreen (Dear ImGui + the
// OpenGL 3 backend into a framebuffer) and returns the last one.
viz::Rgba8Image drawWindowOffscreen(GuiApp& app, int width, int height, int frames, float uiScale);

}  // namespace pl::app
