// `pathlab tour --export DIR`: every step rendered headless and drawn as its
// focused panel (step-NN.png), and a handout for students, index.html and
// index.md, with the titles, captions, questions, answers and images.
#pragma once
#include <string>
#include <vector>
#include "tour_json.h"

namespace pl::app {

struct ExportOptions {
    std::string dir;
    int width = 0, height = 0;  // render size; 0: the step's state, else the scene's
    int spp = 0;                // 0: the step's render.targetSpp, else 32
    int threads = 0;
    bool quiet = false;
};

struct ExportedStep {
    std::string png;    // file name inside the directory
    std::string panel;  // the panel drawn
    int spp = 0;
};

// The step's picture at DIR/png. Built with the GUI: the focused panel (render,
// scene, grid, inspector; error: the step's error curves), drawn as the window
// draws it; without: the render.
ExportedStep exportStepImage(const Tour& tour, size_t i, const ExportOptions& o, const std::string& png);
// The window's full state check (stateFromJson) in GUI builds, else none.
StateCheck windowStateCheck();

// index.html and index.md. Throws std::runtime_error("FILE: cannot write").
void writeHandout(const Tour& tour, const std::vector<ExportedStep>& steps, const std::string& dir);
int exportTour(const Tour& tour, const ExportOptions& o);

}  // namespace pl::app
