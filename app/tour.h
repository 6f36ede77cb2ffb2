// A tour: a prepared sequence of live demonstrations for a lecture, each step
// a state of the tool (the GUI state file's schema, app/gui_state.h, given
// only where it changes), the panels to show, a caption, an optional question
// with its answer, timed actions and claims the tool can measure
// (tour_claims.h). Read and written as JSON (tour_json.cpp, README "Tours").
// The model knows no GUI: the window, `pathlab tour` and the tests share it.
#pragma once
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

namespace pl::app {

// A rectangle of the image in relative coordinates: x0, y0 (top left) to
// x1, y1 (bottom right), each in [0, 1]; the whole image by default.
struct Region {
    double x0 = 0, y0 = 0, x1 = 1, y1 = 1;
};

// Which image a claim measures: the render, or one technique's image.
struct ClaimImage {
    std::optional<std::pair<int, int>> technique;  // (s, t); none: the render
    std::string kind = "weighted";                 // technique images: weighted, unweighted, weight
};

// One configuration of an error comparison: a state patch over the step's
// state (e.g. {"render": {"algorithm": "pt"}}), its samples per pixel and a
// label for the printed line.
struct ErrorConfig {
    std::string label;
    nlohmann::json state = nlohmann::json::object();
    int spp = 16;
};

// A measurable statement about the step's rendered result. `kind`:
//  regionMean   mean luminance of `image` over `region`, against `below` / `above`
//  contributes  the technique's share of the image (its weighted image's sum over
//               the image's sum): `expect` false: exactly 0; true: above `above` (0)
//  weightedSum  max over pixels |sum of weighted technique images - image| / (|image| + 1e-3),
//               below `below` (1e-4)
//  coverage     path length `length` (or the Heckbert path class `pathClass`, e.g.
//               "L S D S E") is sampled by some active technique: `expect` true/false
//  lowerError   relMSE of `a` is lower than relMSE of `b` against `reference`:
//               their ratio below `below` (1)
//  error        relMSE of the step's render against `reference` over `region`, below `below`
struct Claim {
    std::string kind;
    std::string text;  // the statement as a sentence; generated from the fields when empty
    Region region;
    ClaimImage image;
    std::optional<double> below, above;
    std::pair<int, int> technique{0, 0};
    bool expect = false;
    int length = 0;
    std::string pathClass;
    // lowerError
    ErrorConfig a, b;
    std::string reference = "analytic";  // "analytic" or "converged" (BPT with power MIS at referenceSpp)
    int referenceSpp = 1024;
};

// After the step's render reached `afterSpp` samples per pixel (or
// `afterSeconds`), apply `state` (a patch) and/or step the inspector by
// `inspectorSteps` (+1: the next step of the sample).
struct TimedAction {
    int afterSpp = 0;
    double afterSeconds = 0;
    nlohmann::json state = nlohmann::json::object();
    int inspectorSteps = 0;
};

// Headless checking: the size and samples per pixel the claims render at.
struct CheckSettings {
    int width = 64, height = 64;
    int spp = 16;
};

// The panels a step can show (the window's, as `pathlab screenshot` names them).
const std::vector<std::string>& tourPanelNames();  // render, controls, scene, grid, inspector, error

struct TourStep {
    std::string title;
    std::string caption;                              // plain text, lines separated by '\n'
    nlohmann::json state = nlohmann::json::object();  // a patch over the previous step's state
    bool inherit = true;                              // false: the patch applies to the default state
    std::optional<std::vector<std::string>> panels;   // visible panels; none: the previous step's
    std::optional<std::vector<std::string>> focus;    // enlarged panels; none: the previous step's
    std::vector<TimedAction> actions;
    std::string question, answer;
    std::vector<Claim> claims;
    std::optional<CheckSettings> check;  // none: the tour's
};

struct Tour {
    std::string title, description;
    CheckSettings check;  // default for every step
    std::vector<TourStep> steps;
    std::string source;  // the file it was read from (for messages), "" when built in memory
};

// The full state of step i (a GUI state JSON object): the patches of the steps
// 0..i applied in order (RFC 7386 merge patch: objects merge, null removes a
// key), restarting at the last step with inherit = false.
nlohmann::json resolvedState(const Tour& tour, size_t i);
// The panels and focus of step i, inherited as above; default: render, controls,
// grid, inspector visible; render enlarged.
std::vector<std::string> resolvedPanels(const Tour& tour, size_t i);
std::vector<std::string> resolvedFocus(const Tour& tour, size_t i);
CheckSettings checkSettings(const Tour& tour, size_t i);
// The merge patch that turns state `from` into `to` (for "add the current view as a step").
nlohmann::json statePatch(const nlohmann::json& from, const nlohmann::json& to);

// The claim's text, or one generated from its fields.
std::string claimText(const Claim& c);

}  // namespace pl::app
