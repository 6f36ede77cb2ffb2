// GuiApp::perform: a scripted action (gui_actions.h) does what the widget or
// shortcut for it does (gui_windows.cpp, gui_shortcuts.cpp), through the same
// state-change functions: loadScene, applySettings, selectPixel, loadStateFile, ...
#include "gui_actions.h"
#include "gui_app.h"
#include "parse_values.h"
#include "viz/technique_grid.h"

namespace pl::app {

namespace {

Algorithm algorithmFrom(const std::string& s) { return algorithmNames().at(s); }

MisHeuristic heuristicFrom(const std::string& s) {
    return s == "balance" ? MisHeuristic::Balance : s == "power" ? MisHeuristic::Power : MisHeuristic::Uniform;
}

}  // namespace

std::string GuiApp::perform(const GuiAction& a) {
    using Kind = GuiAction::Kind;
    // The status line as the action leaves it: a message it set, or the one before.
    const std::string before = status_;
    const bool beforeError = statusError_;
    status("");
    std::string note;
    RenderSettings s = st_.settings;
    switch (a.kind) {
    case Kind::Scene:  // the scene combo / the file field's "load"
        sceneField_ = a.text;
        loadScene(sceneField_, st_.width, st_.height);
        break;
    case Kind::Algorithm:  // the radio buttons
        s.algorithm = algorithmFrom(a.text);
        applySettings(s);
        break;
    case Kind::Heuristic:
        s.heuristic = heuristicFrom(a.text);
        applySettings(s);
        break;
    case Kind::Techniques:  // the text field, on Enter
        techniquesField_ = a.text;
        try {
            (void)TechniqueMask::parse(techniquesField_, s.maxLength);
            s.techniques = techniquesField_;
            applySettings(s);
        } catch (const std::exception& e) {
            status(std::string("techniques: ") + e.what(), true);
        }
        break;
    case Kind::MaxLength:  // the slider, on release
        s.maxLength = int(a.integer);
        applySettings(s);
        break;
    case Kind::Seed:
        s.seed = a.integer;
        applySettings(s);
        break;
    case Kind::Exposure:
        st_.toneMap.exposure = a.exposure;
        toneMapDirty_ = true;
        break;
    case Kind::Display:
        (void)viz::parseDisplayMode(a.text, st_.toneMap.mode);
        toneMapDirty_ = true;
        break;
    case Kind::Pixel:  // a click in the render view (ignored outside the image)
        selectPixel({a.x, a.y});
        if (!st_.pixel || *st_.pixel != glm::ivec2(a.x, a.y)) note = "pixel outside the image (ignored)";
        break;
    case Kind::Sample:  // the inspector's sample field
        st_.sample = a.integer;
        st_.step = -1;
        break;
    case Kind::Step: st_.step = int(a.step); break;  // the step buttons (the inspector clamps it)
    case Kind::Grid: (void)viz::parseTechniqueImage(a.text, st_.gridKind); break;
    case Kind::LightVertices: st_.lightVertices = a.flag; break;  // the scene window's checkboxes and combo
    case Kind::LightVertexColour: (void)viz::parseLightVertexColouring(a.text, st_.lightVertexColour); break;
    case Kind::MergeRadius: st_.mergeRadius = a.flag; break;
    case Kind::Reset: session_->reset(); break;
    case Kind::Pause:
    case Kind::Resume:
        st_.paused = a.kind == Kind::Pause;
        session_->setPaused(st_.paused);
        break;
    case Kind::LoadState:  // the state file field, then "load"
        stateField_ = a.text;
        loadStateFile(stateField_);
        break;
    case Kind::SaveState:
        stateField_ = a.text;
        saveStateFile(stateField_);
        break;
    case Kind::Screenshot: windowExport_ = a.text; break;  // as F12, to the file given
    case Kind::Resize:
    case Kind::Wait:
    case Kind::WaitSpp:
    case Kind::Quit: break;  // the window's, not the contents'
    }
    if (statusError_) return status_;
    if (status_.empty()) status(before, beforeError);
    return note;
}

}  // namespace pl::app
