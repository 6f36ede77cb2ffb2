// The part of a GUI state (app/gui_state.h, the same JSON schema) that a
// render without a window needs: scene, size, render settings and target,
// the grid's image, the inspected pixel and sample, the exposure. Read by
// `pathlab tour` and the tests; the window reads the whole state with
// stateFromJson.
#pragma once
#include <nlohmann/json.hpp>
#include <array>
#include <optional>
#include <string>
#include "renderer/render_settings.h"

namespace pl::app {

struct StepSetup {
    std::string scene = "cornell-smallvcm";
    std::string camera;
    int width = 0, height = 0;  // 0: the scene's own resolution
    std::string reference;      // "analytic", a REF.exr, or ""
    RenderSettings settings;
    int targetSpp = 0;
    double targetSeconds = 0;
    std::string gridImage = "weighted";           // weighted, unweighted, weight
    std::optional<std::array<int, 2>> largeCell;  // (s, t) opened large
    std::optional<std::array<int, 2>> pixel;      // inspected pixel
    uint64_t sample = 0;
    int step = -1;
    float exposure = 0.f;
    std::string displayMode = "srgb";  // srgb, gamma2.2, linear, false-colour
};

// Throws std::runtime_error("'render.algorithm': unknown value 'x' (use bpm, bpt, lt, ppm, pt, vcm)")
// naming the field, as stateFromJson does.
StepSetup stepSetup(const nlohmann::json& state);

}  // namespace pl::app
