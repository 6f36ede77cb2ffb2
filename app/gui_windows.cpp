// The Dear ImGui windows of the PathLab GUI (see gui_app.h).
#include <imgui.h>
#include <imgui_stdlib.h>
#include <algorithm>
#include <cmath>
#include "gui_app.h"
#include "gui_pixel_window.h"
#include "gui_layout.h"
#include "gui_path_field.h"
#include "gui_shortcuts.h"
#include "scenes/scene_library.h"
#include "viz/inspector_table.h"

namespace pl::app {

namespace {
const ImVec4 kErrorColour(1.f, 0.45f, 0.4f, 1.f);
const ImVec4 kWarnColour(1.f, 0.75f, 0.3f, 1.f);
const ImVec4 kDimColour(0.6f, 0.6f, 0.6f, 1.f);
// Windows whose content is mostly a panel's framebuffer draw no background of
// their own (the window's clear colour shows instead): with software OpenGL
// every pixel drawn twice costs frame time.
constexpr ImGuiWindowFlags kImageWindow = ImGuiWindowFlags_NoBackground;

ImTextureID textureId(GLuint t) { return reinterpret_cast<ImTextureID>(static_cast<intptr_t>(t)); }

// Draws a framebuffer's texture as an ImGui image (GL rows are bottom-up).
void framebufferImage(const viz::Framebuffer& fb) {
    ImGui::Image(textureId(fb.texture()), ImVec2(float(fb.width()), float(fb.height())), ImVec2(0, 1), ImVec2(1, 0));
}

glm::vec2 mouseInItem() {
    ImVec2 m = ImGui::GetMousePos(), o = ImGui::GetItemRectMin();
    return {m.x - o.x, m.y - o.y};
}

// A text key of everything a panel's picture depends on.
template <class... A>
std::string key(const char* fmt, A... a) {
    char buf[512];
    std::snprintf(buf, sizeof buf, fmt, a...);
    return buf;
}

std::string counterText(const SampleCounters& c) {
    return "NaN " + std::to_string(c.nan) + "  Inf " + std::to_string(c.inf) + "  negative " +
           std::to_string(c.negative);
}
}  // namespace

// Places a window: from the loaded layout (fitted to the display), else the default (defaultLayout).
static bool beginPanel(GuiState& st, bool apply, const char* name, bool* open = nullptr, ImGuiWindowFlags flags = 0) {
    ImVec2 d = ImGui::GetIO().DisplaySize;
    if (apply) {
        auto it = st.layout.find(name);
        WindowLayout w;
        if (it != st.layout.end() && it->second.size.x > 0) {
            w = it->second;
            if (open) *open = it->second.open;
        } else {
            w = defaultLayout(name, {d.x, d.y}, ImGui::GetFontSize(), !st.reference.empty());
        }
        w = fitInside(w, {d.x, d.y});
        ImGui::SetNextWindowPos(ImVec2(w.pos.x, w.pos.y), ImGuiCond_Always);
        ImGui::SetNextWindowSize(ImVec2(w.size.x, w.size.y), ImGuiCond_Always);
    }
    if (open && !*open) {
        st.layout[name].open = false;
        return false;
    }
    bool visible = ImGui::Begin(name, open, flags);
    ImVec2 p = ImGui::GetWindowPos(), s = ImGui::GetWindowSize();
    st.layout[name] = {{p.x, p.y}, {s.x, s.y}, open ? *open : true};
    return visible;
}

void GuiApp::frame() {
    followDisplay();
    presentationBegin();
    update(true);
    nextHovered_.reset();
    if (panelShown("Controls")) controlsWindow();
    if (panelShown("Render")) renderWindow();
    if (panelShown("Scene")) sceneWindow();
    if (panelShown("Techniques")) gridWindow();
    if (panelShown("Path inspector")) inspectorWindow();
    if (!tour_.presenting)
        pixelWindow_->frame(st_, &showPixel_, *session_, *canvas_,
                            [this](const std::string& m, bool e) { status(m, e); });
    if (panelShown("Error vs time")) errorWindow();
    if (!tour_.presenting) {
        largeTechniqueWindow();
        compareWindow();
        helpWindow();
        tourWindow();
        shortcuts();
    }
    captionBand();
    hovered_ = nextHovered_;
    applyLayout_ = false;
    placeErrorWindow_ = false;
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
}

void GuiApp::controlsWindow() {
    if (!beginPanel(st_, applyLayout_, "Controls")) {
        ImGui::End();
        return;
    }
    ImGui::PushItemWidth(-ImGui::GetFontSize() * 7.5f);  // room for the labels
    sceneControls();
    ImGui::Separator();
    renderControls();
    ImGui::Separator();
    runControls();
    ImGui::Separator();
    displayControls();
    ImGui::Separator();
    referenceControls();
    ImGui::Separator();
    stateControls();
    ImGui::Separator();
    if (ImGui::CollapsingHeader("Statistics", ImGuiTreeNodeFlags_DefaultOpen)) statsWindow();
    ImGui::PopItemWidth();
    ImGui::Separator();
    if (!status_.empty()) {
        ImGui::PushStyleColor(ImGuiCol_Text, statusError_ ? kErrorColour : ImVec4(0.8f, 0.9f, 0.8f, 1.f));
        ImGui::TextWrapped("%s", status_.c_str());
        ImGui::PopStyleColor();
    }
    ImGui::End();
}

// A built-in scene, or a file.
void GuiApp::sceneControls() {
    ImGui::TextUnformatted("Scene");
    if (ImGui::BeginCombo("built-in", st_.scene.c_str())) {
        for (const auto& e : scenes::builtinScenes())
            if (ImGui::Selectable(e.name.c_str(), e.name == st_.scene)) {
                if (loadScene(e.name, st_.width, st_.height)) sceneField_ = e.name;
            } else if (showDescription_ && ImGui::IsItemHovered()) {
                ImGui::BeginTooltip();
                ImGui::PushTextWrapPos(ImGui::GetFontSize() * 32.f);
                ImGui::TextUnformatted(e.summary.c_str());
                ImGui::PopTextWrapPos();
                ImGui::EndTooltip();
            }
        ImGui::EndCombo();
    }
    ImGui::SetNextItemWidth(-ImGui::GetFontSize() * 3.5f);
    const bool enter = ImGui::InputText("##file", &sceneField_, ImGuiInputTextFlags_EnterReturnsTrue);
    ImGui::SameLine();
    if (ImGui::Button("load") || enter) loadScene(sceneField_, st_.width, st_.height);
    if (scene_ && ImGui::IsItemHovered()) ImGui::SetTooltip("a built-in name (with :params) or a .gltf/.glb file");
    ImGui::Checkbox("show the scene's description", &showDescription_);
    if (showDescription_ && scene_) {
        ImGui::PushStyleColor(ImGuiCol_Text, kDimColour);
        ImGui::TextWrapped("%s", scene_->description.c_str());
        ImGui::PopStyleColor();
    }
}

// Vertex merging: the initial radius r_0 (0 = the scene's default) and alpha
// of the schedule r_i = r_0 i^((alpha - 1) / 2) (renderer/merge_radius.h).
bool GuiApp::renderMergeControls(RenderSettings& s) {
    bool changed = false;
    ImGui::InputDouble("merge radius r0", &s.mergeRadius, 0.0, 0.0, "%.5f");
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("0: 0.003 x the scene's bounding radius");
    if (ImGui::IsItemDeactivatedAfterEdit()) changed = true;
    float alpha = float(s.mergeAlpha);
    if (ImGui::SliderFloat("alpha", &alpha, 0.01f, 1.0f, "%.2f")) s.mergeAlpha = std::clamp(double(alpha), 0.01, 1.0);
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("r_i = r_0 i^((alpha - 1) / 2); 1 keeps the radius fixed (biased)");
    if (ImGui::IsItemDeactivatedAfterEdit()) changed = true;
    s.mergeRadius = std::max(0.0, s.mergeRadius);
    return changed;
}

// Render settings: every change restarts the accumulation.
void GuiApp::renderControls() {
    ImGui::TextUnformatted("Render");
    RenderSettings s = st_.settings;
    bool changed = false;
    int algo = int(s.algorithm);
    changed |= ImGui::RadioButton("PT", &algo, int(Algorithm::PT));
    ImGui::SameLine();
    changed |= ImGui::RadioButton("LT", &algo, int(Algorithm::LT));
    ImGui::SameLine();
    changed |= ImGui::RadioButton("BPT", &algo, int(Algorithm::BPT));
    changed |= ImGui::RadioButton("PPM", &algo, int(Algorithm::PPM));
    ImGui::SameLine();
    changed |= ImGui::RadioButton("BPM", &algo, int(Algorithm::BPM));
    ImGui::SameLine();
    changed |= ImGui::RadioButton("VCM", &algo, int(Algorithm::VCM));
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("vertex connection and merging: BPT plus photon-mapping merges");
    s.algorithm = Algorithm(algo);
    if (usesMerging(s.algorithm)) changed |= renderMergeControls(s);
    int mis = int(s.heuristic);
    changed |= ImGui::RadioButton("balance", &mis, int(MisHeuristic::Balance));
    ImGui::SameLine();
    changed |= ImGui::RadioButton("power", &mis, int(MisHeuristic::Power));
    ImGui::SameLine();
    changed |= ImGui::RadioButton("uniform", &mis, int(MisHeuristic::Uniform));
    s.heuristic = MisHeuristic(mis);
    if (!ImGui::IsAnyItemActive()) maxLengthField_ = s.maxLength;
    ImGui::SliderInt("max length k", &maxLengthField_, 1, 20);
    if (ImGui::IsItemDeactivatedAfterEdit()) {  // restart once, on release
        s.maxLength = maxLengthField_;
        changed = true;
    }
    changed |= ImGui::Checkbox("Russian roulette", &s.russianRoulette);
    constexpr double kRouletteFraction = 0.1;  // F when the box is ticked (--connection-rr F sets another)
    bool connectionRoulette = s.connectionRoulette > 0.0;
    changed |= ImGui::Checkbox("connection roulette", &connectionRoulette);
    if (ImGui::IsItemHovered())
        ImGui::SetTooltip(
            "a shadow ray whose contribution v is below tau = F x the mean pixel value (F = %g, or "
            "--connection-rr F) is traced with probability v / tau",
            kRouletteFraction);
    if (!connectionRoulette)
        s.connectionRoulette = 0.0;
    else if (!(s.connectionRoulette > 0.0))
        s.connectionRoulette = kRouletteFraction;
    changed |= ImGui::Checkbox("explicit MIS weights", &s.explicitMis);
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("weights from the definition instead of the recursive dVCM/dVC");
    bool sobol = s.sampler == SamplerKind::Sobol;
    changed |= ImGui::Checkbox("Sobol sampler", &sobol);
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("Owen-scrambled Sobol points instead of independent random numbers");
    s.sampler = sobol ? SamplerKind::Sobol : SamplerKind::Independent;
    ImGui::InputScalar("seed", ImGuiDataType_U64, &s.seed);
    if (ImGui::IsItemDeactivatedAfterEdit()) changed = true;
    ImGui::InputText("techniques", &techniquesField_);
    if (ImGui::IsItemDeactivatedAfterEdit()) {
        try {
            (void)TechniqueMask::parse(techniquesField_, s.maxLength);
            s.techniques = techniquesField_;
            changed = true;
        } catch (const std::exception& e) {
            status(std::string("techniques: ") + e.what(), true);
        }
    }
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("all, none, sN, tN, kN, sNtM, -item (e.g. all,-s0t3)");
    if (std::string error; pathExpressionField(pathsField_, s, error))
        changed = true;
    else if (!error.empty())
        status(error, true);
    if (changed) applySettings(s);
    if (scene_) {
        std::string warn = viz::uncoveredWarning(uiPlan());
        if (!warn.empty()) {
            ImGui::PushStyleColor(ImGuiCol_Text, kErrorColour);
            ImGui::TextWrapped("%s", warn.c_str());
            ImGui::PopStyleColor();
        }
    }
}

// Pause, reset, and a target spp or time.
void GuiApp::runControls() {
    if (ImGui::Button(st_.paused ? "resume (space)" : "pause (space)")) {
        st_.paused = !st_.paused;
        session_->setPaused(st_.paused);
    }
    ImGui::SameLine();
    if (ImGui::Button("reset (R)")) session_->reset();
    int spp = st_.targetSpp;
    ImGui::SetNextItemWidth(ImGui::GetFontSize() * 6.f);
    if (ImGui::InputInt("target spp", &spp, 0, 0)) {
        st_.targetSpp = std::max(0, spp);
        session_->setTarget(st_.targetSpp, st_.targetSeconds);
    }
    double secs = st_.targetSeconds;
    ImGui::SetNextItemWidth(ImGui::GetFontSize() * 6.f);
    if (ImGui::InputDouble("target s", &secs, 0, 0, "%.1f")) {
        st_.targetSeconds = std::max(0.0, secs);
        session_->setTarget(st_.targetSpp, st_.targetSeconds);
    }
}

// Exposure, display mode and zoom.
void GuiApp::displayControls() {
    ImGui::TextUnformatted("Display");
    if (ImGui::SliderFloat("exposure", &st_.toneMap.exposure, -12.f, 12.f, "%.1f stops")) toneMapDirty_ = true;
    int mode = int(st_.toneMap.mode);
    const char* modes[] = {"sRGB", "gamma 2.2", "linear", "false colour"};
    if (ImGui::Combo("mode", &mode, modes, 4)) {
        st_.toneMap.mode = viz::DisplayMode(mode);
        toneMapDirty_ = true;
    }
    if (st_.toneMap.mode == viz::DisplayMode::FalseColour) {
        float range[2] = {st_.toneMap.falseMin, st_.toneMap.falseMax};
        if (ImGui::DragFloat2("log10 range", range, 0.05f, -20.f, 20.f, "%.1f") && range[1] > range[0]) {
            st_.toneMap.falseMin = range[0];
            st_.toneMap.falseMax = range[1];
            toneMapDirty_ = true;
        }
    }
    if (ImGui::Button("fit")) st_.viewport = {};
    ImGui::SameLine();
    if (ImGui::Button("1:1")) st_.viewport.zoom = 1.f;
}

// The reference of the error-against-time plot.
void GuiApp::referenceControls() {
    ImGui::TextUnformatted("Reference (error against time)");
    ImGui::SetNextItemWidth(-ImGui::GetFontSize() * 3.5f);
    ImGui::InputText("##reference", &referenceField_);
    if (ImGui::IsItemHovered())
        ImGui::SetTooltip("REF.exr from 'pathlab reference', or 'analytic' for the closed form");
    ImGui::SameLine();
    if (ImGui::Button("load##ref")) loadReference(referenceField_);
    if (ImGui::SmallButton("closed form")) loadReference("analytic");
    ImGui::SameLine();
    if (ImGui::SmallButton("none")) loadReference("");
    ImGui::SameLine();
    if (ImGui::SmallButton("clear curves")) session_->clearErrorHistory();
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("forget the earlier configurations' error curves");
}

// State file and PNG exports.
void GuiApp::stateControls() {
    ImGui::TextUnformatted("State and export");
    ImGui::InputText("state file", &stateField_);
    if (ImGui::Button("save (Ctrl+S)")) saveStateFile(stateField_);
    ImGui::SameLine();
    if (ImGui::Button("load (Ctrl+O)")) loadStateFile(stateField_);
    ImGui::InputText("export dir", &exportDir_);
    ImGui::TextUnformatted("export PNG:");
    for (Panel p : {Panel::Render, Panel::Scene, Panel::Grid, Panel::Inspector, Panel::Error}) {
        ImGui::SameLine();
        if (ImGui::SmallButton(panelName(p))) exportPanel(p);
    }
    if (ImGui::SmallButton("the whole window (F12)")) windowExport_ = exportDir_ + "/window.png";
    if (ImGui::Button("help (F1)")) showHelp_ = !showHelp_;
    ImGui::SameLine();
    if (ImGui::Button("tour (T)")) showTour_ = !showTour_;
}

void GuiApp::statsWindow() {
    const SessionStats& st = snap_->stats;
    ImGui::Text("%s, generation %llu", sessionStateName(st.state), (unsigned long long)st.generation);
    if (!st.error.empty()) ImGui::TextColored(kErrorColour, "%s", st.error.c_str());
    ImGui::Text("%llu spp at %dx%d in %.2f s", (unsigned long long)st.spp, st.width, st.height, st.seconds);
    ImGui::Text("%.3f M samples/s, %.2f M rays/s", st.samplesPerSecond * 1e-6, st.raysPerSecond * 1e-6);
    ImGui::Text("%llu rays", (unsigned long long)st.rays);
    ImGui::Text("technique buffers: %.1f MB (%zu techniques)", double(st.techniqueBytes) / (1024.0 * 1024.0),
                st.perTechnique.size());
    ImGui::Text("dropped samples: %s", counterText(st.total).c_str());
    if (ImGui::TreeNode("per technique")) {
        if (ImGui::BeginTable("counters", 4,
                              ImGuiTableFlags_RowBg | ImGuiTableFlags_ScrollY | ImGuiTableFlags_SizingFixedFit,
                              ImVec2(0, 180))) {
            ImGui::TableSetupColumn("(s,t)");
            ImGui::TableSetupColumn("NaN");
            ImGui::TableSetupColumn("Inf");
            ImGui::TableSetupColumn("negative");
            ImGui::TableHeadersRow();
            for (const auto& [t, c] : st.perTechnique) {
                ImGui::TableNextRow();
                ImGui::TableNextColumn();
                ImGui::Text("(%d,%d)", t.s, t.t);
                ImGui::TableNextColumn();
                ImGui::Text("%llu", (unsigned long long)c.nan);
                ImGui::TableNextColumn();
                ImGui::Text("%llu", (unsigned long long)c.inf);
                ImGui::TableNextColumn();
                ImGui::Text("%llu", (unsigned long long)c.negative);
            }
            ImGui::EndTable();
        }
        ImGui::TreePop();
    }
}

void GuiApp::renderWindow() {
    if (!beginPanel(st_, applyLayout_, "Render", nullptr,
                    ImGuiWindowFlags_NoScrollbar | ImGuiWindowFlags_NoScrollWithMouse | kImageWindow)) {
        ImGui::End();
        return;
    }
    if (ImGui::IsWindowFocused(ImGuiFocusedFlags_RootAndChildWindows)) focusedPanel_ = Panel::Render;
    if (ImGui::SmallButton("freeze (Shift+F)")) freezeForComparison();
    if (ImGui::IsItemHovered())
        ImGui::SetTooltip("keep this image (and the technique opened large) to compare later configurations with");
    ImGui::SameLine();
    if (ImGui::SmallButton("compare")) showCompare_ = !showCompare_;
    ImGui::SameLine();
    for (const std::string& line : [&] {
             const SessionStats& st = snap_->stats;
             char buf[200];
             std::snprintf(buf, sizeof buf, "%llu spp  %.1f s  %.3f M samples/s  %s%s", (unsigned long long)st.spp,
                           st.seconds, st.samplesPerSecond * 1e-6,
                           st.generation == 0 ? "starting" : sessionStateName(st.state),
                           showingPrevious_ ? "  (showing the previous image until the new one has samples)" : "");
             return std::vector<std::string>{buf};
         }())
        ImGui::TextUnformatted(line.c_str());
    ImVec2 avail = ImGui::GetContentRegionAvail();
    int w = std::max(16, int(avail.x)), h = std::max(16, int(avail.y));
    viz::Rect area{0, 0, float(w), float(h)};
    std::string k =
        key("%llu %g %g %g %d %d %d %d", (unsigned long long)imageVersion_, st_.viewport.zoom, st_.viewport.centre.x,
            st_.viewport.centre.y, st_.pixel ? st_.pixel->x : -1, st_.pixel ? st_.pixel->y : -1, w, h);
    if (k != renderKey_) {
        renderFb_.resize(w, h);
        renderFb_.bind();
        viz::Canvas& c = *canvas_;
        c.begin(w, h);
        renderView_.draw(c, area, st_.viewport, st_.pixel);
        c.end();
        renderKey_ = k;
    }
    framebufferImage(renderFb_);
    if (ImGui::IsItemHovered()) {
        ImGuiIO& io = ImGui::GetIO();
        glm::vec2 m = mouseInItem();
        float z = renderView_.effectiveZoom(area, st_.viewport);
        viz::Rect r = renderView_.imageRect(area, st_.viewport);
        glm::vec2 centre = {(area.x0 + area.x1) * 0.5f, (area.y0 + area.y1) * 0.5f};
        glm::vec2 imgPt = {(m.x - r.x0) / z, (m.y - r.y0) / z};
        if (io.MouseWheel != 0.f) {  // zoom about the mouse
            float nz = std::clamp(z * std::pow(1.25f, io.MouseWheel), 0.05f, 64.f);
            st_.viewport.zoom = nz;
            st_.viewport.centre = imgPt - (m - centre) / nz;
        }
        if (ImGui::IsMouseDragging(ImGuiMouseButton_Right) || ImGui::IsMouseDragging(ImGuiMouseButton_Middle)) {
            if (st_.viewport.centre.x < 0)
                st_.viewport.centre = {renderView_.imageWidth() * 0.5f, renderView_.imageHeight() * 0.5f};
            st_.viewport.zoom = z;
            st_.viewport.centre -= glm::vec2(io.MouseDelta.x, io.MouseDelta.y) / z;
        }
        int px, py;
        if (renderView_.toPixel(area, st_.viewport, m, px, py)) {
            if (px < snap_->image.width && py < snap_->image.height) {
                Rgb v = snap_->image.at(px, py);
                ImGui::SetTooltip(
                    "pixel %d,%d\nmean over %llu spp: (%.5g %.5g %.5g)\nluminance %.5g\nclick: inspect this pixel", px,
                    py, (unsigned long long)snap_->stats.spp, v.x, v.y, v.z, luminance(v));
            }
            if (ImGui::IsMouseClicked(ImGuiMouseButton_Left)) selectPixel({px, py});
        }
    }
    ImGui::End();
}

void GuiApp::sceneWindow() {
    const bool withPlot = !st_.reference.empty();
    if (placeErrorWindow_) st_.layout.erase("Scene");
    (void)withPlot;
    if (!beginPanel(st_, applyLayout_ || placeErrorWindow_, "Scene", nullptr,
                    ImGuiWindowFlags_NoScrollbar | ImGuiWindowFlags_NoScrollWithMouse | kImageWindow)) {
        ImGui::End();
        return;
    }
    if (ImGui::IsWindowFocused(ImGuiFocusedFlags_RootAndChildWindows)) focusedPanel_ = Panel::Scene;
    if (ImGui::Button("reset view")) orbit_ = viz::defaultOrbit(*scene_);
    ImGui::SameLine();
    ImGui::Checkbox("cutaway (C)", &st_.cutaway);
    ImGui::SameLine();
    mergingViewControls();
    ImGui::TextColored(kDimColour, "drag: orbit, right-drag: pan, wheel: zoom");
    ImVec2 avail = ImGui::GetContentRegionAvail();
    int w = std::max(16, int(avail.x)), h = std::max(16, int(avail.y));
    std::string k =
        key("%p %g %g %g %g %g %g %g %d %d %llu %llu %d %d %d %d %d %d", (const void*)scene_.get(), orbit_.target.x,
            orbit_.target.y, orbit_.target.z, orbit_.yaw, orbit_.pitch, orbit_.distance, orbit_.fovY, recordPixel_.x,
            recordPixel_.y, (unsigned long long)recordSample_, (unsigned long long)recordGeneration_,
            record_ ? st_.step : -2, hovered_ ? hovered_->s : -1, hovered_ ? hovered_->t : -1, int(st_.cutaway), w, h);
    k += " lobe " + std::to_string(lobePicker_.version());
    k += key(" merging %p %p %d", (const void*)sceneView_.lightVertices(), (const void*)mergeOverlay_.merges,
             int(st_.lightVertexColour));
    if (k != sceneKey_) {
        sceneFb_.resize(w, h);
        sceneFb_.bind();
        viz::Canvas& c = *canvas_;
        c.begin(w, h);
        drawSceneInto(c, {0, 0, float(w), float(h)}, h, true);
        c.end();
        sceneKey_ = k;
    }
    framebufferImage(sceneFb_);
    if (ImGui::IsItemHovered()) {
        ImGuiIO& io = ImGui::GetIO();
        if (io.MouseWheel != 0.f) orbit_.zoom(io.MouseWheel);
        if (ImGui::IsMouseDragging(ImGuiMouseButton_Left)) orbit_.orbit(io.MouseDelta.x, io.MouseDelta.y);
        if (ImGui::IsMouseDragging(ImGuiMouseButton_Right) || ImGui::IsMouseDragging(ImGuiMouseButton_Middle))
            orbit_.pan(io.MouseDelta.x, io.MouseDelta.y, float(h));
        if (record_)
            if (auto j = projected_.techniqueNear(mouseInItem(), 6.f)) {
                const TechniqueRecord& t = record_->techniques[size_t(*j)];
                nextHovered_ = t.st;
                ImGui::SetTooltip("%s\n%s\nw = %.6g, f/p = (%.4g %.4g %.4g)", techniqueName(t.st).c_str(),
                                  t.rouletted ? "not traced (connection roulette)"
                                  : t.visible ? "visible"
                                              : "blocked shadow ray",
                                  t.weight, t.unweighted.x, t.unweighted.y, t.unweighted.z);
            }
    }
    ImGui::End();
}

void GuiApp::gridWindow() {
    if (!beginPanel(st_, applyLayout_, "Techniques", nullptr, ImGuiWindowFlags_HorizontalScrollbar | kImageWindow)) {
        ImGui::End();
        return;
    }
    if (ImGui::IsWindowFocused(ImGuiFocusedFlags_RootAndChildWindows)) focusedPanel_ = Panel::Grid;
    gridToolbar();
    gridImage();
    if (ImGui::IsItemHovered()) gridHover();
    ImGui::End();
}

// The image kind, the thumbnail size, and switches for whole diagonals
// t = const (e.g. t = 1: the light-tracing part) and all/none.
void GuiApp::gridToolbar() {
    int kind = int(st_.gridKind);
    bool kindChanged = ImGui::RadioButton("weighted", &kind, int(Film::TechniqueImage::Weighted));
    ImGui::SameLine();
    kindChanged |= ImGui::RadioButton("unweighted", &kind, int(Film::TechniqueImage::Unweighted));
    ImGui::SameLine();
    kindChanged |= ImGui::RadioButton("MIS weight (G)", &kind, int(Film::TechniqueImage::Weight));
    if (kindChanged) st_.gridKind = Film::TechniqueImage(kind);
    ImGui::SameLine();
    ImGui::SetNextItemWidth(ImGui::GetFontSize() * 7.f);
    ImGui::SliderInt("thumbnail", &thumbnailSize_, 24, 160, "%d px");
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("at UI scale 1 (the grid scales with the window)");
    const int K = st_.settings.maxLength;
    ImGui::TextUnformatted("toggle:");
    for (int t = 0; t <= K + 1; ++t) {
        ImGui::SameLine();
        std::string label = "t=" + std::to_string(t);
        std::vector<Technique> list;
        for (int k = std::max(1, t - 1); k <= K; ++k)
            if (k + 1 - t >= 0) list.push_back({k + 1 - t, t});
        if (ImGui::SmallButton(label.c_str())) toggleTechniques(list);
        if (ImGui::IsItemHovered()) ImGui::SetTooltip("t=%d: %s", t, toggleDescription(list).c_str());
    }
    ImGui::SameLine();
    if (ImGui::SmallButton("all")) setTechniques(TechniqueMask::all(K));
    ImGui::SameLine();
    if (ImGui::SmallButton("none")) setTechniques(TechniqueMask::parse("none", K));
    ImGui::TextColored(
        kDimColour, "click a box: on/off, a cell: open large, k=/s= headers: the row/column off if any is on, else on");
}

// The grid scrolls inside the window: only its visible part is drawn
// (software OpenGL), the item keeps the grid's full size for scrolling and hit tests.
void GuiApp::gridImage() {
    const int K = st_.settings.maxLength;
    layoutGrid();
    const ImVec2 origin = ImGui::GetCursorScreenPos();
    ImGui::Dummy(ImVec2(float(gridLayout_.width), float(gridLayout_.height)));
    const ImVec2 clipMin = ImGui::GetWindowDrawList()->GetClipRectMin(),
                 clipMax = ImGui::GetWindowDrawList()->GetClipRectMax();
    const int vx0 = std::clamp(int(std::floor(clipMin.x - origin.x)), 0, gridLayout_.width);
    const int vy0 = std::clamp(int(std::floor(clipMin.y - origin.y)), 0, gridLayout_.height);
    const int vx1 = std::clamp(int(std::ceil(clipMax.x - origin.x)), vx0, gridLayout_.width);
    const int vy1 = std::clamp(int(std::ceil(clipMax.y - origin.y)), vy0, gridLayout_.height);
    std::string k = key("%p %llu %s %d %d %d %d %d %d %llu %d %d %d %d", (const void*)scene_.get(),
                        (unsigned long long)techniqueVersion_, st_.settings.techniques.c_str(),
                        int(st_.settings.algorithm), K, int(st_.gridKind), hovered_ ? hovered_->s : -1,
                        hovered_ ? hovered_->t : -1, gridLayout_.width * 100000 + gridLayout_.height,
                        (unsigned long long)shownTechniqueSpp_, vx0, vy0, vx1, vy1);
    if (vx1 > vx0 && vy1 > vy0) {
        if (k != gridKey_) {
            gridFb_.resize(vx1 - vx0, vy1 - vy0);
            gridFb_.bind();
            canvas_->begin(vx1 - vx0, vy1 - vy0, {float(vx0), float(vy0)});
            drawGridInto(*canvas_);
            canvas_->end();
            gridKey_ = k;
        }
        // GL rows are bottom-up.
        ImGui::GetWindowDrawList()->AddImage(textureId(gridFb_.texture()), ImVec2(origin.x + vx0, origin.y + vy0),
                                             ImVec2(origin.x + vx1, origin.y + vy1), ImVec2(0, 1), ImVec2(1, 0));
    }
}

// A k= / s= header toggles its row / column; a cell or its box: gridCellHover.
void GuiApp::gridHover() {
    const int K = st_.settings.maxLength;
    viz::GridHit hit = viz::gridHit(gridLayout_, mouseInItem());
    if (hit.kind == viz::GridHit::Cell || hit.kind == viz::GridHit::Checkbox) {
        gridCellHover(hit);
    } else if (hit.kind == viz::GridHit::Row) {
        std::vector<Technique> list;
        for (int s = 0; s <= hit.k + 1; ++s) list.push_back({s, hit.k + 1 - s});
        if (usesMerging(st_.settings.algorithm) && hit.k >= 2) list.push_back(Technique::mergeCell(hit.k));  // as kN
        ImGui::SetTooltip("k=%d: %s\n(a header switches its techniques off when any is on, else on)", hit.k,
                          toggleDescription(list).c_str());
        if (ImGui::IsMouseClicked(ImGuiMouseButton_Left)) toggleTechniques(list);
    } else if (hit.kind == viz::GridHit::Column) {
        std::vector<Technique> list;
        for (int k = std::max(1, hit.s - 1); k <= K; ++k) list.push_back({hit.s, k + 1 - hit.s});
        ImGui::SetTooltip("s=%d: %s\n(a header switches its techniques off when any is on, else on)", hit.s,
                          toggleDescription(list).c_str());
        if (ImGui::IsMouseClicked(ImGuiMouseButton_Left)) toggleTechniques(list);
    }
}

// A cell: its technique highlighted everywhere, a tooltip on its state; a
// click on the box switches it on/off, elsewhere opens it large.
void GuiApp::gridCellHover(const viz::GridHit& hit) {
    const int K = st_.settings.maxLength;
    TechniquePlan plan = uiPlan();
    if (hit.merge) return mergeCellHover(plan, hit.k, hit.kind == viz::GridHit::Checkbox);
    Technique t{hit.s, hit.t};
    const TechniqueInfo& info = plan.info(t.s, t.t);
    nextHovered_ = t;
    std::string tip = techniqueName(t);
    if (!info.possible)
        tip += "\nimpossible: " + info.reason;
    else if (!info.enabled) {
        TechniqueMask user = TechniqueMask::parse(st_.settings.techniques, K);
        tip += user.enabled(t.s, t.t)
                   ? std::string("\noff: not a technique of ") + algorithmName(st_.settings.algorithm) + " (choose BPT)"
                   : "\noff (click the box to switch it on)";
    } else {
        tip += "\non, slot " + std::to_string(info.slot);
        for (const auto& [pt, c] : snap_->stats.perTechnique)
            if (pt == t) tip += "\ndropped: " + counterText(c);
        tip += "\nthumbnail pixel = mean of " + std::to_string(thumbnailFactor()) + "x" +
               std::to_string(thumbnailFactor()) + " pixels";
    }
    ImGui::SetTooltip("%s", tip.c_str());
    if (ImGui::IsMouseClicked(ImGuiMouseButton_Left) && info.possible) {
        if (hit.kind == viz::GridHit::Checkbox) {
            TechniqueMask mask = TechniqueMask::parse(st_.settings.techniques, K);
            mask.set(t.s, t.t, !mask.enabled(t.s, t.t));
            setTechniques(mask);
        } else if (info.enabled) {
            st_.largeTechnique = t;
        }
    }
}

// A merging cell: all merges of length k; a click on the box switches them
// on/off (the techniques string's mK), elsewhere opens the cell large.
void GuiApp::mergeCellHover(const TechniquePlan& plan, int k, bool checkbox) {
    const Technique m = Technique::mergeCell(k);
    nextHovered_ = m;
    std::string tip = techniqueName(m);
    if (!plan.mergePossible()) {
        tip += "\nimpossible: merging needs a non-specular surface";
    } else if (!plan.mergeEnabled(k)) {
        tip += "\noff (click the box to switch it on: m" + std::to_string(k) + ")";
    } else {
        tip += "\nslot " + std::to_string(plan.mergeSlot(k)) +
               ": every merge of an eye vertex with the light vertices within the radius";
        for (const auto& [pt, c] : snap_->stats.perTechnique)
            if (pt == m) tip += "\ndropped: " + counterText(c);
    }
    ImGui::SetTooltip("%s", tip.c_str());
    if (!ImGui::IsMouseClicked(ImGuiMouseButton_Left) || !plan.mergePossible()) return;
    if (checkbox) {
        TechniqueMask mask = TechniqueMask::parse(st_.settings.techniques, st_.settings.maxLength);
        mask.setMerge(k, !mask.mergeEnabled(k));
        setTechniques(mask);
    } else if (plan.mergeSlot(k) >= 0) {
        st_.largeTechnique = m;
    }
}

// Error against time while a reference is loaded: the running configuration's
// curve and the earlier ones (the session measures them on the images it shows).
void GuiApp::errorWindow() {
    if (st_.reference.empty()) return;
    if (placeErrorWindow_) st_.layout.erase("Error vs time");
    bool open = true;
    if (!beginPanel(st_, applyLayout_ || placeErrorWindow_, "Error vs time", &open,
                    ImGuiWindowFlags_NoScrollbar | ImGuiWindowFlags_NoScrollWithMouse | kImageWindow)) {
        ImGui::End();
        if (!open) loadReference("");
        return;
    }
    const SessionSnapshot& s = *snap_;
    if (s.reference) ImGui::TextColored(kDimColour, "reference: %s", s.reference->source.c_str());
    if (!s.referenceNote.empty()) ImGui::TextColored(kWarnColour, "%s", s.referenceNote.c_str());
    if (!s.errorCurve.points.empty()) {
        const ErrorPoint& p = s.errorCurve.points.back();
        ImGui::Text("%llu spp, %.2f s: relMSE %.4g  RMSE %.4g  MAPE %.4g  efficiency 1/(relMSE t) %.4g",
                    (unsigned long long)p.spp, p.seconds, p.error.relMse, p.error.rmse, p.error.mape, p.efficiency());
    }
    ImVec2 avail = ImGui::GetContentRegionAvail();
    int w = std::max(16, int(avail.x)), h = std::max(16, int(avail.y));
    const size_t earlier = s.errorHistory ? s.errorHistory->size() : 0;
    std::string k =
        key("%p %llu %zu %zu %d %d %g", (const void*)s.reference.get(), (unsigned long long)s.errorCurve.generation,
            s.errorCurve.points.size(), earlier, w, h, panelTextScale());
    if (k != errorKey_) {
        errorFb_.resize(w, h);
        errorFb_.bind();
        canvas_->begin(w, h);
        drawErrorPlotInto(*canvas_, {0, 0, float(w), float(h)}, panelTextScale());
        canvas_->end();
        errorKey_ = k;
    }
    framebufferImage(errorFb_);
    if (ImGui::IsItemHovered() && s.errorHistory)
        ImGui::SetTooltip("%zu earlier configuration(s) kept (at most %zu); 'clear earlier curves' in Controls",
                          earlier, RenderSession::kErrorHistory);
    ImGui::End();
}

// A cell opened large accumulates at full resolution from then on: its own
// sample count, and until its first one the thumbnail, blocky.
void GuiApp::largeTechniqueCaption(const Technique& t) {
    const char* kind = viz::techniqueImageName(st_.gridKind);
    const unsigned long long all = snap_->techniqueSpp;
    if (!snap_->large || !(snap_->large->st == t)) {
        ImGui::Text("%s image, %llu spp", kind, all);
    } else if (snap_->large->factor > 1) {
        ImGui::Text("%s image, %llu spp at thumbnail resolution (1/%d)", kind, (unsigned long long)snap_->large->spp,
                    snap_->large->factor);
        ImGui::TextColored(kDimColour, "full resolution from the next sample on (render on, or reset)");
    } else if (snap_->large->spp < all) {
        ImGui::Text("%s image, %llu of %llu spp (full resolution since it was opened)", kind,
                    (unsigned long long)snap_->large->spp, all);
    } else {
        ImGui::Text("%s image, %llu spp", kind, (unsigned long long)snap_->large->spp);
    }
}

void GuiApp::largeTechniqueWindow() {
    if (!st_.largeTechnique) return;
    bool open = true;
    Technique t = *st_.largeTechnique;
    std::string title = "Technique " + techniqueName(t) + "###large";
    ImVec2 d = ImGui::GetIO().DisplaySize;
    ImGui::SetNextWindowPos(ImVec2(d.x * 0.58f, d.y * 0.04f), ImGuiCond_FirstUseEver);
    ImGui::SetNextWindowSize(ImVec2(std::min(560.f, d.x * 0.4f), std::min(600.f, d.y * 0.6f)), ImGuiCond_FirstUseEver);
    if (ImGui::Begin(title.c_str(), &open)) {
        largeTechniqueCaption(t);
        if (!snap_->large || !(snap_->large->st == t)) {
            ImGui::TextColored(kDimColour, "waiting for the renderer...");
        } else {
            ImVec2 avail = ImGui::GetContentRegionAvail();
            int w = std::max(16, int(avail.x)), h = std::max(16, int(avail.y));
            viz::Rect area{0, 0, float(w), float(h)};
            std::string k = key("%llu %d %d %d %d", (unsigned long long)techniqueVersion_, t.s, t.t, w, h);
            if (k != largeKey_) {
                largeFb_.resize(w, h);
                largeFb_.bind();
                canvas_->begin(w, h);
                largeView_.draw(*canvas_, area, {}, std::nullopt);
                canvas_->end();
                largeKey_ = k;
            }
            framebufferImage(largeFb_);
            int px, py;
            if (ImGui::IsItemHovered() && largeView_.toPixel(area, {}, mouseInItem(), px, py) &&
                px < snap_->large->image.width && py < snap_->large->image.height) {
                Rgb v = snap_->large->image.at(px, py);
                ImGui::SetTooltip("pixel %d,%d: (%.5g %.5g %.5g)", px, py, v.x, v.y, v.z);
            }
        }
    }
    ImGui::End();
    if (!open) st_.largeTechnique.reset();
}

void GuiApp::inspectorWindow() {
    if (!beginPanel(st_, applyLayout_, "Path inspector")) {
        ImGui::End();
        return;
    }
    if (ImGui::IsWindowFocused(ImGuiFocusedFlags_RootAndChildWindows)) focusedPanel_ = Panel::Inspector;
    inspectorControls();
    if (!record_) {
        ImGui::TextColored(kDimColour, "click a pixel in the render view");
        ImGui::End();
        return;
    }
    inspectorSteps();
    lobePicker_.controls(*record_, *scene_);
    const viz::PathReveal rv = viz::revealSteps(*record_, steps_, st_.step);
    ImGui::TextUnformatted("vertices (pdfs in area measure)");
    inspectorTable("vertices", viz::vertexTable(*record_), false, rv);
    ImGui::TextUnformatted("techniques (hover (s,t) for the competing densities)");
    inspectorTable("techniques", viz::techniqueTable(*record_), true, rv);
    ImGui::Text("pixel sum (t >= 2): (%.5g %.5g %.5g)", record_->pixelSum.x, record_->pixelSum.y, record_->pixelSum.z);
    if (!record_->merges.empty()) {  // PPM, BPM, VCM: every merge at every eye vertex
        ImGui::Text("merges (r = %.5g; hover a merge for its densities)", record_->mergeRadius);
        mergeTable(rv);
        ImGui::Text("merge sum: (%.5g %.5g %.5g)", record_->mergeSum.x, record_->mergeSum.y, record_->mergeSum.z);
    }
    ImGui::End();
}

// The pixel, the sample, "next", and "find a sample where (s,t) contributes".
void GuiApp::inspectorControls() {
    // Typed values apply on Enter or when the focus leaves the field.
    ImGui::SetNextItemWidth(ImGui::GetFontSize() * 8.f);
    if (!pixelActive_) pixelField_ = {st_.pixel ? st_.pixel->x : -1, st_.pixel ? st_.pixel->y : -1};
    ImGui::InputInt2("pixel", &pixelField_.x);
    pixelActive_ = ImGui::IsItemActive();
    if (ImGui::IsItemDeactivatedAfterEdit()) selectPixel(pixelField_);
    ImGui::SameLine();
    ImGui::SetNextItemWidth(ImGui::GetFontSize() * 6.f);
    if (!sampleActive_) sampleField_ = st_.sample;
    ImGui::InputScalar("sample", ImGuiDataType_U64, &sampleField_);
    sampleActive_ = ImGui::IsItemActive();
    if (ImGui::IsItemDeactivatedAfterEdit()) {
        st_.sample = sampleField_;
        st_.step = -1;
    }
    ImGui::SameLine();
    if (ImGui::Button("next (N)")) {
        ++st_.sample;
        st_.step = -1;
    }
    // "A sample with a non-zero contribution of technique (s,t)", or of a merge of length k (mk).
    TechniquePlan plan = uiPlan();
    ImGui::SetNextItemWidth(ImGui::GetFontSize() * 4.5f);
    if (ImGui::BeginCombo("##find", techniqueLabel(findTechnique_).c_str())) {
        for (int slot = 0; slot < plan.slotCount(); ++slot) {
            const Technique& st = plan.slotTechnique(slot);
            if (ImGui::Selectable(techniqueLabel(st).c_str(), st == findTechnique_)) findTechnique_ = st;
        }
        ImGui::EndCombo();
    }
    ImGui::SameLine();
    if (ImGui::Button("find a sample where it contributes")) findSample(findTechnique_);
    ImGui::SameLine();
    if (ImGui::Button("pixel study")) showPixel_ = !showPixel_;
    if (ImGui::IsItemHovered())
        ImGui::SetTooltip(
            "the Pixel window: N samples of the clicked pixel, their histogram by technique, the breakdown");
}

// Step buttons: reveal the sample in the order it was sampled.
void GuiApp::inspectorSteps() {
    const int n = int(steps_.size());
    int cur = st_.step < 0 ? n - 1 : st_.step;
    if (ImGui::Button("|<")) cur = 0;
    ImGui::SameLine();
    if (ImGui::Button("<")) cur = std::max(0, cur - 1);
    ImGui::SameLine();
    if (ImGui::Button(">")) cur = std::min(n - 1, cur + 1);
    ImGui::SameLine();
    if (ImGui::Button(">|")) cur = n - 1;
    st_.step = cur >= n - 1 ? -1 : cur;
    ImGui::SameLine();
    ImGui::Text("step %d / %d", cur + 1, n);
    if (cur >= 0 && cur < n) {
        ImGui::TextWrapped("%s", steps_[size_t(cur)].title.c_str());
        ImGui::PushStyleColor(ImGuiCol_Text, ImVec4(1.f, 0.9f, 0.55f, 1.f));
        ImGui::TextWrapped("%s", steps_[size_t(cur)].detail.c_str());
        ImGui::PopStyleColor();
    }
}

namespace {
constexpr ImU32 kRowHighlight = IM_COL32(110, 95, 30, 255);

// A scrolling table of the inspector with its header row; false when ImGui skips it.
bool beginInspectorTable(const char* id, const viz::TextTable& t) {
    ImGuiTableFlags flags = ImGuiTableFlags_RowBg | ImGuiTableFlags_Borders | ImGuiTableFlags_SizingFixedFit |
                            ImGuiTableFlags_ScrollX | ImGuiTableFlags_ScrollY;
    float height = std::min(ImGui::GetTextLineHeightWithSpacing() * float(t.rows.size() + 2), 260.f);
    if (!ImGui::BeginTable(id, int(t.header.size()), flags, ImVec2(0, height))) return false;
    ImGui::TableSetupScrollFreeze(1, 1);
    for (auto& h : t.header) ImGui::TableSetupColumn(h.c_str());
    ImGui::TableHeadersRow();
    return true;
}

// One cell in the next column: the renderer's text, dimmed while its step is not yet revealed.
void inspectorCell(const std::string& text, bool shown) {
    ImGui::TableNextColumn();
    if (shown)
        ImGui::TextUnformatted(text.c_str());
    else
        ImGui::TextColored(kDimColour, "%s", text.c_str());
}
}  // namespace

// The rows revealed so far in full, the others dimmed; hovering a technique's
// (s,t) shows its competing densities and highlights it everywhere.
void GuiApp::inspectorTable(const char* id, const viz::TextTable& t, bool techniques, const viz::PathReveal& rv) {
    if (!beginInspectorTable(id, t)) return;
    for (size_t r = 0; r < t.rows.size(); ++r) {
        bool shown = techniques ? rv.technique[r]
                                : (r < record_->light.size() ? rv.light[r] : rv.eye[r - record_->light.size()]);
        ImGui::TableNextRow();
        if (techniques && hovered_ && record_->techniques[r].st == *hovered_)
            ImGui::TableSetBgColor(ImGuiTableBgTarget_RowBg0, kRowHighlight);
        for (size_t c = 0; c < t.rows[r].size(); ++c) {
            inspectorCell(t.rows[r][c], shown);
            if (techniques && c == 0 && ImGui::IsItemHovered()) {
                nextHovered_ = record_->techniques[r].st;
                ImGui::SetTooltip("competing densities p_j:\n%s", viz::densityList(record_->techniques[r]).c_str());
            }
            if (!techniques && (c == 4 || c == 5) && ImGui::IsItemHovered())
                ImGui::SetTooltip("%s", viz::densityMeasures(*record_, r).c_str());
        }
    }
    ImGui::EndTable();
}

// The merges of the inspected sample, those not yet revealed dimmed, the one
// just revealed highlighted; hovering a row shows the merged path's densities.
void GuiApp::mergeTable(const viz::PathReveal& rv) {
    const viz::TextTable t = viz::mergeTable(*record_);
    if (!beginInspectorTable("merges", t)) return;
    for (size_t r = 0; r < t.rows.size(); ++r) {
        const bool shown = r < rv.merge.size() && rv.merge[r];
        ImGui::TableNextRow();
        if (rv.currentMerge == int(r)) ImGui::TableSetBgColor(ImGuiTableBgTarget_RowBg0, kRowHighlight);
        for (size_t c = 0; c < t.rows[r].size(); ++c) {
            inspectorCell(t.rows[r][c], shown);
            if (c == 0 && ImGui::IsItemHovered())
                ImGui::SetTooltip("%s", viz::mergeDensityList(record_->merges[r]).c_str());
        }
    }
    ImGui::EndTable();
}

void GuiApp::helpWindow() {
    if (!showHelp_) return;
    ImGui::SetNextWindowPos(ImVec2(ImGui::GetIO().DisplaySize.x * 0.5f, ImGui::GetIO().DisplaySize.y * 0.5f),
                            ImGuiCond_Appearing, ImVec2(0.5f, 0.5f));
    if (ImGui::Begin("Help: keyboard shortcuts", &showHelp_, ImGuiWindowFlags_AlwaysAutoResize)) {
        if (ImGui::BeginTable("keys", 2, ImGuiTableFlags_RowBg)) {
            for (const Shortcut& s : shortcutList()) {
                ImGui::TableNextRow();
                ImGui::TableNextColumn();
                ImGui::TextUnformatted(s.keys);
                ImGui::TableNextColumn();
                ImGui::TextUnformatted(s.action);
            }
            ImGui::EndTable();
        }
        ImGui::TextColored(kDimColour, "Render view: wheel zoom, right-drag pan, click a pixel to inspect it.");
        ImGui::TextColored(kDimColour, "Scene view: drag orbit, right-drag pan, wheel zoom.");
    }
    ImGui::End();
}

}  // namespace pl::app
