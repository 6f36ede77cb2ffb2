#include "gui_style.h"
#include <imgui.h>
#include <filesystem>

namespace pl::app {

void setupImGuiStyle(float scale) {
    if (!(scale > 0.f)) scale = 1.f;
    ImGui::StyleColorsDark();
    ImGuiStyle& style = ImGui::GetStyle();
    style.WindowRounding = 0.f;
    style.FrameRounding = 2.f;
    style.ScaleAllSizes(scale);
    ImGuiIO& io = ImGui::GetIO();
    // Dragging in a panel orbits, pans or selects; windows move by their title bar only.
    io.ConfigWindowsMoveFromTitleBarOnly = true;
    io.Fonts->Clear();
    const char* font = "/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf";
    if (std::filesystem::exists(font) && io.Fonts->AddFontFromFileTTF(font, 15.f * scale)) return;
    ImFontConfig cfg;
    cfg.SizePixels = 13.f * scale;
    io.Fonts->AddFontDefault(&cfg);
}

}  // namespace pl::app
