// A scripted session of the window: `pathlab gui --actions FILE.json` reads a
// JSON array of actions, each a one-key object ({"algorithm": "pt"}) or, for
// the actions without an argument, a bare string ("reset"):
//   scene NAME|FILE      algorithm pt|lt|bpt     heuristic balance|power|uniform
//   techniques LIST      maxLength 1..20         seed N
//   exposure STOPS       display srgb|gamma2.2|linear|false-colour
//   pixel [X, Y]         sample N                step N (-1: the whole path)
//   grid weighted|unweighted|weight              reset  pause  resume
//   lightVertices true|false   lightVertexColour depth|throughput   mergeRadius true|false
//   resize [W, H]        loadState FILE          saveState FILE
//   screenshot FILE.png  wait FRAMES             waitSpp N          quit
// The window applies them one per frame through the same functions its
// widgets call (gui_action_apply.cpp); the runner (gui_action_runner.h) times
// them. Files named in actions are not checked here: a broken state file is
// the GUI's to refuse, as when a user loads it.
#pragma once
#include <nlohmann/json.hpp>
#include <cstdint>
#include <string>
#include <vector>

namespace pl::app {

struct GuiAction {
    enum class Kind {
        Scene,
        Algorithm,
        Heuristic,
        Techniques,
        MaxLength,
        Seed,
        Exposure,
        Display,
        Pixel,
        Sample,
        Step,
        Grid,
        LightVertices,
        LightVertexColour,
        MergeRadius,
        Reset,
        Pause,
        Resume,
        Resize,
        LoadState,
        SaveState,
        Screenshot,
        Wait,
        WaitSpp,
        Quit
    };
    Kind kind = Kind::Wait;
    std::string text;      // scene, algorithm, heuristic, techniques, display, grid, file names
    uint64_t integer = 0;  // maxLength, seed, sample, frames, spp
    int64_t step = -1;     // step
    float exposure = 0.f;  // exposure (stops)
    int x = 0, y = 0;      // pixel, window size
    bool flag = false;     // lightVertices, mergeRadius

    std::string describe() const;  // "algorithm pt", "pixel 30,20", "reset"
};

const char* actionName(GuiAction::Kind k);  // "algorithm", "maxLength", ...

struct ActionScript {
    std::string file;
    std::vector<GuiAction> actions;
    std::string report;             // --actions-report: per-action latencies as JSON ("" = none)
    double watchdogSeconds = 10.0;  // a frame not shown within this long: stuck, exit 3
};

// Throws std::runtime_error("action N: 'field': problem"), N counted from 1.
std::vector<GuiAction> actionsFromJson(const nlohmann::json& j);
// Throws std::runtime_error("FILE: action N: 'field': problem") or "FILE: not valid JSON (...)".
std::vector<GuiAction> loadActions(const std::string& path);

}  // namespace pl::app
