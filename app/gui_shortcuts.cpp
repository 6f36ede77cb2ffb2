#include "gui_shortcuts.h"
#include "gui_app.h"
#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>
#include <imgui.h>

namespace pl::app {

const std::vector<Shortcut>& shortcutList() {
    static const std::vector<Shortcut> list = {
        {"Space", "pause / resume rendering"},
        {"R", "reset the accumulation"},
        {"1 / 2 / 3", "algorithm PT / LT / BPT"},
        {"M", "next MIS heuristic (balance, power, uniform)"},
        {"+ / -", "exposure up / down half a stop"},
        {"0", "exposure 0"},
        {"F", "false colour on / off"},
        {"Shift+F", "freeze the image (and the technique opened large) for the Compare window"},
        {"Z", "render view: fit / 1:1"},
        {"G", "technique grid: weighted / unweighted / MIS weight"},
        {"C", "scene view: cutaway on / off"},
        {"N", "path inspector: next sample"},
        {"Left / Right", "path inspector: step back / forward"},
        {"Home / End", "path inspector: first step / whole path"},
        {"Ctrl+S / Ctrl+O", "save / load the state file"},
        {"Ctrl+E", "export the focused panel as PNG"},
        {"F12", "export the whole window as PNG"},
        {"F1 or H", "this help"},
        {"T", "the Tour window (open, step through, author, save a tour)"},
        {"F5", "present the tour (presentation mode)"},
        {"Page Down / Page Up", "presentation: next / previous step (presenter remotes)"},
        {"B", "presentation: blank the screen"},
        {"A", "presentation: reveal / hide the answer"},
        {"Esc", "presentation: back to the full window"},
        {"Ctrl+Q", "quit"},
    };
    return list;
}

void GuiApp::shortcuts() {
    ImGuiIO& io = ImGui::GetIO();
    if (io.WantTextInput) return;
    auto pressed = [](int key) { return ImGui::IsKeyPressed(key, false); };
    const bool ctrl = io.KeyCtrl;
    if (ctrl) {
        if (pressed(GLFW_KEY_S)) saveStateFile(stateField_);
        if (pressed(GLFW_KEY_O)) loadStateFile(stateField_);
        if (pressed(GLFW_KEY_E)) exportPanel(focusedPanel_);
        if (pressed(GLFW_KEY_Q)) quit_ = true;
        return;
    }
    RenderSettings s = st_.settings;
    if (pressed(GLFW_KEY_SPACE)) {
        st_.paused = !st_.paused;
        session_->setPaused(st_.paused);
    }
    if (pressed(GLFW_KEY_R)) session_->reset();
    if (pressed(GLFW_KEY_T)) showTour_ = !showTour_;
    if (pressed(GLFW_KEY_F5)) setPresenting(true);
    if (pressed(GLFW_KEY_1) && s.algorithm != Algorithm::PT) {
        s.algorithm = Algorithm::PT;
        applySettings(s);
    }
    if (pressed(GLFW_KEY_2) && s.algorithm != Algorithm::LT) {
        s.algorithm = Algorithm::LT;
        applySettings(s);
    }
    if (pressed(GLFW_KEY_3) && s.algorithm != Algorithm::BPT) {
        s.algorithm = Algorithm::BPT;
        applySettings(s);
    }
    if (pressed(GLFW_KEY_M)) {
        s.heuristic = MisHeuristic((int(s.heuristic) + 1) % 3);
        applySettings(s);
    }
    if (pressed(GLFW_KEY_EQUAL) || pressed(GLFW_KEY_KP_ADD)) {
        st_.toneMap.exposure += 0.5f;
        toneMapDirty_ = true;
    }
    if (pressed(GLFW_KEY_MINUS) || pressed(GLFW_KEY_KP_SUBTRACT)) {
        st_.toneMap.exposure -= 0.5f;
        toneMapDirty_ = true;
    }
    if (pressed(GLFW_KEY_0)) {
        st_.toneMap.exposure = 0.f;
        toneMapDirty_ = true;
    }
    if (pressed(GLFW_KEY_F) && io.KeyShift) {
        freezeForComparison();
    } else if (pressed(GLFW_KEY_F)) {
        st_.toneMap.mode =
            st_.toneMap.mode == viz::DisplayMode::FalseColour ? viz::DisplayMode::Srgb : viz::DisplayMode::FalseColour;
        toneMapDirty_ = true;
    }
    if (pressed(GLFW_KEY_Z)) {
        if (st_.viewport.zoom == 1.f)
            st_.viewport = {};
        else
            st_.viewport.zoom = 1.f;
    }
    if (pressed(GLFW_KEY_G)) st_.gridKind = Film::TechniqueImage((int(st_.gridKind) + 1) % 3);
    if (pressed(GLFW_KEY_C)) st_.cutaway = !st_.cutaway;
    if (pressed(GLFW_KEY_N) && st_.pixel) {
        ++st_.sample;
        st_.step = -1;
    }
    const int n = int(steps_.size());
    if (n > 0) {
        int cur = st_.step < 0 ? n - 1 : st_.step;
        if (ImGui::IsKeyPressed(GLFW_KEY_LEFT)) cur = std::max(0, cur - 1);
        if (ImGui::IsKeyPressed(GLFW_KEY_RIGHT)) cur = std::min(n - 1, cur + 1);
        if (pressed(GLFW_KEY_HOME)) cur = 0;
        if (pressed(GLFW_KEY_END)) cur = n - 1;
        st_.step = cur >= n - 1 ? -1 : cur;
    }
    if (pressed(GLFW_KEY_F1) || pressed(GLFW_KEY_H)) showHelp_ = !showHelp_;
    if (pressed(GLFW_KEY_ESCAPE)) showHelp_ = false;
    if (pressed(GLFW_KEY_F12)) windowExport_ = exportDir_ + "/window.png";
}

}  // namespace pl::app
