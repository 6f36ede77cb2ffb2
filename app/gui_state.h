// Everything a lecture needs to resume the GUI where it was: scene, render
// settings, display, cameras, the inspected pixel and sample, the grid's
// image kind and the window layout. Saved and loaded as a small JSON file
// (`pathlab gui --state FILE`, `pathlab screenshot --state FILE`).
#pragma once
#include <nlohmann/json.hpp>
#include <map>
#include <optional>
#include <string>
#include "analysis/error_curve.h"
#include "renderer/bpt.h"
#include "renderer/film.h"
#include "viz/merge_overlay.h"
#include "viz/orbit_camera.h"
#include "viz/render_view.h"
#include "viz/tone_map.h"

namespace pl::app {

// One window's place on screen.
struct WindowLayout {
    glm::vec2 pos{0.f}, size{0.f};
    bool open = true;
};

struct GuiState {
    std::string scene = "cornell-smallvcm";
    std::string camera;         // glTF scenes: the camera (or its node) to render from; empty: the first
    int width = 0, height = 0;  // 0: the scene's own resolution
    std::string reference;      // error against time: "analytic" (the closed form) or a REF.exr; empty: none
    RenderSettings settings;
    int targetSpp = 0;         // 0: no limit
    double targetSeconds = 0;  // 0: no limit
    bool paused = false;
    viz::ToneMap toneMap;
    viz::ImageViewport viewport;
    std::optional<viz::OrbitCamera> orbit;  // none: the scene's default view
    bool cutaway = true;
    // Vertex merging in the scene view: the last iteration's stored light
    // vertices, how they are coloured, and the merge radius at the inspected eye vertices.
    bool lightVertices = false;
    viz::LightVertexColouring lightVertexColour = viz::LightVertexColouring::Depth;
    bool mergeRadius = true;
    Film::TechniqueImage gridKind = Film::TechniqueImage::Weighted;
    std::optional<Technique> largeTechnique;  // the grid cell opened large
    std::optional<glm::ivec2> pixel;          // the inspected pixel
    uint64_t sample = 0;
    int step = -1;                               // path inspector: last revealed step, -1 = all
    std::map<std::string, WindowLayout> layout;  // by window title; empty: the default layout
    glm::vec2 layoutDisplay{0.f};                // the window size the layout was made for (0: unknown)
    std::vector<ErrorCurve> errorCurves;         // error against time of earlier configurations
};

nlohmann::json stateToJson(const GuiState& s);
// Throws std::runtime_error("what: reason") naming the bad field.
GuiState stateFromJson(const nlohmann::json& j);
// Throws std::runtime_error("FILE: reason").
GuiState loadState(const std::string& path);
void saveState(const std::string& path, const GuiState& s);

}  // namespace pl::app
