#include "gui_style.h"
#include <imgui.h>
#include <backends/imgui_impl_opengl3.h>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>
#include "viz/font.h"

namespace pl::app {

float effectiveUiScale(float requested, float w, float h) {
    if (!(requested > 0.f)) requested = 1.f;
    if (!(w > 0.f) || !(h > 0.f)) return requested;
    return requested * std::clamp(std::min(w / 1600.f, h / 1000.f), 0.8f, 4.f);
}

void setupImGuiStyle(float scale) {
    if (!(scale > 0.f)) scale = 1.f;
    ImGuiStyle& style = ImGui::GetStyle();
    style = ImGuiStyle();
    ImGui::StyleColorsDark();
    style.WindowRounding = 0.f;
    style.FrameRounding = 2.f;
    style.ScaleAllSizes(scale);
    ImGuiIO& io = ImGui::GetIO();
    // Dragging in a panel orbits, pans or selects; windows move by their title bar only.
    io.ConfigWindowsMoveFromTitleBarOnly = true;
    io.Fonts->Clear();
    std::string font;
    try {
        font = viz::findFontFile();
    } catch (const std::exception& e) {
        std::fprintf(stderr, "pathlab: %s; the window uses Dear ImGui's built-in font\n", e.what());
    }
    // Fonts[0]: the UI; Fonts[1]: presentation captions (2.6 times as large).
    for (float size : {15.f, 39.f}) {
        if (!font.empty() && io.Fonts->AddFontFromFileTTF(font.c_str(), std::round(size * scale))) continue;
        ImFontConfig cfg;
        cfg.SizePixels = std::round(size * 13.f / 15.f * scale);
        io.Fonts->AddFontDefault(&cfg);
    }
}

bool UiScaler::update(float w, float h, bool backendReady) {
    const float s = effectiveUiScale(requested_, w, h);
    if (applied_ > 0.f && std::abs(s / applied_ - 1.f) < 0.03f) return false;
    const bool first = applied_ == 0.f;  // the backend's first NewFrame makes the font texture
    applied_ = s;
    setupImGuiStyle(s);
    if (backendReady && !first) {
        ImGui_ImplOpenGL3_DestroyFontsTexture();
        ImGui_ImplOpenGL3_CreateFontsTexture();
    }
    return true;
}

}  // namespace pl::app
