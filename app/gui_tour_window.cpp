// Tours in the window: the Tour window (open, step, author, save) and
// presentation mode (gui_presentation.h).
#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>
#include <imgui.h>
#include <imgui_stdlib.h>
#include <algorithm>
#include <cfloat>
#include <cstdio>
#include <filesystem>
#include "gui_app.h"
#include "tour_json.h"
#include "tour_library.h"

namespace pl::app {

namespace {
// Every step's resolved state must be a valid window state.
void checkWindowState(const nlohmann::json& state) { (void)stateFromJson(state); }

// The state a step records: everything but the window's layout and the measured curves.
nlohmann::json viewState(const GuiState& s) {
    nlohmann::json j = stateToJson(s);
    for (const char* k : {"layout", "layoutDisplay", "errorCurves", "version"}) j.erase(k);
    return j;
}

ImFont* captionFont() {
    ImGuiIO& io = ImGui::GetIO();
    return io.Fonts->Fonts.Size > 1 ? io.Fonts->Fonts[1] : ImGui::GetFont();
}
}  // namespace

std::string GuiApp::openTour(const std::string& nameOrFile) {
    try {
        Tour t = findTour(nameOrFile, checkWindowState);
        if (t.steps.empty()) throw std::runtime_error(nameOrFile + ": the tour has no steps");
        tour_.tour = std::move(t);
        tour_.loaded = true;
        tour_.file = tour_.tour.source.empty() ? "tour.json" : tour_.tour.source;
        tourField_ = nameOrFile;
        goToStep(0);
        status("tour " + tour_.tour.title + ": " + std::to_string(tour_.tour.steps.size()) + " steps");
        return "";
    } catch (const std::exception& e) {
        status(std::string(e.what()) + (tour_.loaded ? " (the current tour kept)" : ""), true);
        return e.what();
    }
}

void GuiApp::goToStep(size_t i) {
    if (!tour_.loaded || tour_.tour.steps.empty()) return;
    i = std::min(i, tour_.tour.steps.size() - 1);
    nlohmann::json state = resolvedState(tour_.tour, i);
    GuiState s;
    try {
        s = stateFromJson(state);
    } catch (const std::exception& e) {
        status("step " + std::to_string(i + 1) + ": " + e.what(), true);
        return;
    }
    s.layout = st_.layout;  // the window's layout is the window's, not the step's
    s.layoutDisplay = st_.layoutDisplay;
    const std::string err = applyState(s);
    if (!err.empty()) {
        status("step " + std::to_string(i + 1) + ": " + err + " (state kept)", true);
        return;
    }
    lastDisplay_ = st_.layoutDisplay;  // the layout stays where it was
    tour_.step = i;
    tour_.state = state;
    tour_.revealed = false;
    tour_.actionsDone.assign(tour_.tour.steps[i].actions.size(), false);
    st_.largeTechnique.reset();
    if (auto it = state.find("grid"); it != state.end() && it->contains("large")) st_.largeTechnique = s.largeTechnique;
}

void GuiApp::setPresenting(bool on) {
    if (on == tour_.presenting || (on && !tour_.loaded)) return;
    if (on) savedLayout_ = st_.layout;
    tour_.presenting = on;
    tour_.blank = false;
    if (!on) {
        st_.layout = savedLayout_;
        applyLayout_ = true;
    }
}

bool GuiApp::panelShown(const char* title) const {
    if (!tour_.presenting) return true;
    auto it = st_.layout.find(title);
    return it != st_.layout.end() && it->second.open;
}

void GuiApp::presentationBegin() {
    if (!tour_.loaded) return;
    timedActions();
    if (!tour_.presenting) return;
    presentationKeys();
    if (!tour_.presenting) return;
    // Every frame: the step's panels placed for this display, the others hidden.
    const ImVec2 d = ImGui::GetIO().DisplaySize;
    const TourStep& step = tour_.tour.steps[tour_.step];
    // The band's height: the caption wrapped at the window's width, the title and the question.
    ImFont* font = captionFont();
    const float line = font->FontSize, wrap = d.x - 2.f * ImGui::GetStyle().WindowPadding.x;
    auto height = [&](const std::string& text) {
        return text.empty() ? 0.f : font->CalcTextSizeA(font->FontSize, FLT_MAX, wrap, text.c_str()).y;
    };
    float text = line + height(step.caption) + height(step.question.empty() ? "" : "Q: " + step.question);
    if (tour_.revealed) text += height(step.answer.empty() ? "" : "A: " + step.answer);
    const float band = std::min(d.y * 0.45f, text + line * 0.8f + 2.f * ImGui::GetStyle().WindowPadding.y);
    st_.layout = presentationLayout(resolvedPanels(tour_.tour, tour_.step), resolvedFocus(tour_.tour, tour_.step),
                                    {d.x, d.y}, band);
    applyLayout_ = true;
}

// Page Down / Page Up (presenter remotes), B blank, A answer, Esc leave.
void GuiApp::presentationKeys() {
    auto pressed = [](int key) { return ImGui::IsKeyPressed(key, false); };
    const size_t n = tour_.tour.steps.size();
    if ((pressed(GLFW_KEY_PAGE_DOWN) || pressed(GLFW_KEY_RIGHT)) && tour_.step + 1 < n) goToStep(tour_.step + 1);
    if ((pressed(GLFW_KEY_PAGE_UP) || pressed(GLFW_KEY_LEFT)) && tour_.step > 0) goToStep(tour_.step - 1);
    if (pressed(GLFW_KEY_B) || pressed(GLFW_KEY_PERIOD)) tour_.blank = !tour_.blank;
    if (pressed(GLFW_KEY_A)) tour_.revealed = !tour_.revealed;
    if (pressed(GLFW_KEY_ESCAPE)) setPresenting(false);
    if (ImGui::GetIO().KeyCtrl && pressed(GLFW_KEY_Q)) quit_ = true;
    if (pressed(GLFW_KEY_F12)) {  // the window as PNG, and the step's state beside it (handouts, tests)
        char name[32];
        std::snprintf(name, sizeof name, "tour-step-%02zu", tour_.step + 1);
        windowExport_ = exportDir_ + "/" + name + ".png";
        try {
            std::filesystem::create_directories(exportDir_);
            GuiState s = state();
            s.layout.clear();
            s.errorCurves.clear();
            s.layoutDisplay = {};
            saveState(exportDir_ + "/" + name + ".json", s);
        } catch (const std::exception& e) {
            status(e.what(), true);
        }
    }
}

// A step's timed actions: once its render reached afterSpp / afterSeconds.
void GuiApp::timedActions() {
    const TourStep& step = tour_.tour.steps[tour_.step];
    const SessionStats& stats = session_->snapshot()->stats;
    for (size_t i = 0; i < step.actions.size() && i < tour_.actionsDone.size(); ++i) {
        const TimedAction& a = step.actions[i];
        if (tour_.actionsDone[i]) continue;
        const bool due = (a.afterSpp > 0 && stats.spp >= uint64_t(a.afterSpp)) ||
                         (a.afterSeconds > 0 && stats.seconds >= a.afterSeconds) ||
                         (a.afterSpp <= 0 && a.afterSeconds <= 0);
        if (!due) continue;
        tour_.actionsDone[i] = true;
        if (!a.state.empty()) {
            tour_.state.merge_patch(a.state);
            try {
                GuiState s = stateFromJson(tour_.state);
                s.layout = st_.layout;
                s.layoutDisplay = st_.layoutDisplay;
                applyState(s);
                lastDisplay_ = st_.layoutDisplay;
            } catch (const std::exception& e) {
                status("timed action: " + std::string(e.what()), true);
            }
        }
        if (a.inspectorSteps != 0) {
            const int n = std::max(1, int(steps_.size()));
            st_.step = std::clamp((st_.step < 0 ? n - 1 : st_.step) + a.inspectorSteps, 0, n - 1);
        }
    }
}

// The caption band: title, caption, question (and its answer once revealed), the step counter.
void GuiApp::captionBand() {
    if (!tour_.presenting) return;
    const ImVec2 d = ImGui::GetIO().DisplaySize;
    const TourStep& step = tour_.tour.steps[tour_.step];
    float bandTop = 0.f;
    for (const auto& [name, w] : st_.layout) bandTop = std::max(bandTop, w.pos.y + w.size.y);
    ImGui::SetNextWindowPos(ImVec2(0, bandTop), ImGuiCond_Always);
    ImGui::SetNextWindowSize(ImVec2(d.x, d.y - bandTop), ImGuiCond_Always);
    ImGui::PushStyleColor(ImGuiCol_WindowBg, ImVec4(0.04f, 0.04f, 0.05f, 1.f));
    ImGui::Begin("##caption", nullptr,
                 ImGuiWindowFlags_NoDecoration | ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoSavedSettings |
                     ImGuiWindowFlags_NoFocusOnAppearing | ImGuiWindowFlags_NoBringToFrontOnFocus);
    ImGui::PushFont(captionFont());
    const std::string counter = std::to_string(tour_.step + 1) + " / " + std::to_string(tour_.tour.steps.size());
    ImGui::PushStyleColor(ImGuiCol_Text, ImVec4(1.f, 0.85f, 0.45f, 1.f));
    ImGui::TextUnformatted(step.title.c_str());
    ImGui::PopStyleColor();
    ImGui::SameLine(d.x - ImGui::CalcTextSize(counter.c_str()).x - ImGui::GetStyle().WindowPadding.x * 2.f);
    ImGui::TextColored(ImVec4(0.6f, 0.6f, 0.6f, 1.f), "%s", counter.c_str());
    ImGui::PushTextWrapPos(d.x - ImGui::GetStyle().WindowPadding.x);
    ImGui::TextUnformatted(step.caption.c_str());
    if (!step.question.empty()) {
        ImGui::TextColored(ImVec4(0.55f, 0.8f, 1.f, 1.f), "Q: %s", step.question.c_str());
        if (tour_.revealed && !step.answer.empty())
            ImGui::TextColored(ImVec4(0.6f, 1.f, 0.6f, 1.f), "A: %s", step.answer.c_str());
    }
    ImGui::PopTextWrapPos();
    ImGui::PopFont();
    ImGui::End();
    ImGui::PopStyleColor();
    if (tour_.blank) ImGui::GetForegroundDrawList()->AddRectFilled(ImVec2(0, 0), d, IM_COL32(0, 0, 0, 255));
}

// Open a tour, step through it, present it; author steps and save.
void GuiApp::tourWindow() {
    if (!showTour_) return;
    const ImVec2 d = ImGui::GetIO().DisplaySize;
    ImGui::SetNextWindowPos(ImVec2(d.x * 0.3f, d.y * 0.15f), ImGuiCond_Appearing);
    ImGui::SetNextWindowSize(ImVec2(std::min(d.x * 0.45f, 40.f * ImGui::GetFontSize()), d.y * 0.6f),
                             ImGuiCond_Appearing);
    if (!ImGui::Begin("Tour", &showTour_)) {
        ImGui::End();
        return;
    }
    ImGui::SetNextItemWidth(-ImGui::GetFontSize() * 4.f);
    const bool enter = ImGui::InputText("##tour", &tourField_, ImGuiInputTextFlags_EnterReturnsTrue);
    ImGui::SameLine();
    if (ImGui::Button("open") || enter) openTour(tourField_);
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("a built-in tour's name or a tour .json file");
    std::string builtIn;
    for (const TourEntry& e : builtinTours()) builtIn += (builtIn.empty() ? "" : ", ") + e.name;
    ImGui::TextColored(ImVec4(0.6f, 0.6f, 0.6f, 1.f), "built in: %s", builtIn.c_str());
    if (tour_.loaded) tourSteps();
    ImGui::Separator();
    tourAuthoring();
    ImGui::End();
}

void GuiApp::tourSteps() {
    ImGui::Text("%s (%zu steps)", tour_.tour.title.c_str(), tour_.tour.steps.size());
    if (ImGui::Button("present (F5)")) setPresenting(true);
    if (ImGui::IsItemHovered())
        ImGui::SetTooltip("Page Down / Page Up: next / previous step, B: blank, A: answer, Esc: leave");
    ImGui::SameLine();
    if (ImGui::Button("< previous") && tour_.step > 0) goToStep(tour_.step - 1);
    ImGui::SameLine();
    if (ImGui::Button("next >") && tour_.step + 1 < tour_.tour.steps.size()) goToStep(tour_.step + 1);
    const float h = ImGui::GetTextLineHeightWithSpacing() * 8.f;
    if (ImGui::BeginChild("steps", ImVec2(0, h), true)) {
        for (size_t i = 0; i < tour_.tour.steps.size(); ++i) {
            const std::string label = std::to_string(i + 1) + ". " + tour_.tour.steps[i].title;
            if (ImGui::Selectable(label.c_str(), i == tour_.step)) goToStep(i);
        }
    }
    ImGui::EndChild();
    const TourStep& step = tour_.tour.steps[tour_.step];
    ImGui::TextWrapped("%s", step.caption.c_str());
    if (!step.question.empty()) {
        ImGui::TextWrapped("Q: %s", step.question.c_str());
        if (ImGui::SmallButton(tour_.revealed ? "hide the answer" : "reveal the answer (A)"))
            tour_.revealed = !tour_.revealed;
        if (tour_.revealed) ImGui::TextWrapped("A: %s", step.answer.c_str());
    }
}

// "Add the current view as a step" and "save tour".
void GuiApp::tourAuthoring() {
    ImGui::TextUnformatted("Authoring");
    ImGui::InputText("step title", &newStepTitle_);
    ImGui::InputTextMultiline("caption", &newStepCaption_, ImVec2(0, ImGui::GetTextLineHeight() * 4.f));
    if (ImGui::Button("add the current view as a step")) addViewAsStep();
    ImGui::InputText("tour file", &tour_.file);
    if (ImGui::Button("save tour") && tour_.loaded) {
        try {
            saveTour(tour_.file, tour_.tour);
            status("saved tour " + tour_.file);
        } catch (const std::exception& e) {
            status(e.what(), true);
        }
    }
}

// The step records what differs from the previous step's state (a merge patch),
// the windows open now and the focused one.
void GuiApp::addViewAsStep() {
    if (!tour_.loaded) {
        tour_.tour = Tour{};
        tour_.tour.title = "New tour";
        tour_.loaded = true;
    }
    TourStep step;
    step.title = newStepTitle_.empty() ? "Step " + std::to_string(tour_.tour.steps.size() + 1) : newStepTitle_;
    step.caption = newStepCaption_;
    const nlohmann::json now = viewState(state());
    const nlohmann::json before =
        tour_.tour.steps.empty() ? nlohmann::json::object() : resolvedState(tour_.tour, tour_.tour.steps.size() - 1);
    step.state = statePatch(before, now);
    std::vector<std::string> panels;
    for (const std::string& p : tourPanelNames()) {
        auto it = st_.layout.find(panelWindowTitle(p));
        if (it != st_.layout.end() && it->second.open) panels.push_back(p);
    }
    step.panels = panels;
    step.focus = std::vector<std::string>{panelName(focusedPanel_)};
    tour_.tour.steps.push_back(std::move(step));
    tour_.step = tour_.tour.steps.size() - 1;
    tour_.state = resolvedState(tour_.tour, tour_.step);
    tour_.actionsDone.clear();
    status("added step " + std::to_string(tour_.tour.steps.size()) + ": " + tour_.tour.steps.back().title);
    newStepTitle_.clear();
    newStepCaption_.clear();
}

}  // namespace pl::app
