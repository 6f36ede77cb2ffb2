#include "gui_compare.h"
#include <imgui.h>
#include <algorithm>
#include "viz/difference_view.h"

namespace pl::app {

void Comparison::freeze(const std::string& label, const Image& image, bool technique) {
    if (image.width == 0) return;
    Frozen f{label, image, technique, std::make_unique<viz::Texture>()};
    frozen_.push_back(std::move(f));
    if (frozen_.size() > kMaxFrozen) frozen_.erase(frozen_.begin());
    selected_ = frozen_.size() - 1;
}

void Comparison::image(const viz::Texture& t, float width, const char* caption) {
    ImGui::BeginGroup();
    ImGui::TextUnformatted(caption);
    const float h = t.width() > 0 ? width * float(t.height()) / float(t.width()) : 0.f;
    ImGui::Image(reinterpret_cast<ImTextureID>(static_cast<intptr_t>(t.id())), ImVec2(width, h));
    ImGui::EndGroup();
}

void Comparison::window(bool* open, const Live& render, const Live& technique, const viz::ToneMap& tm) {
    if (!*open) return;
    const ImVec2 d = ImGui::GetIO().DisplaySize;
    ImGui::SetNextWindowPos(ImVec2(d.x * 0.2f, d.y * 0.1f), ImGuiCond_Appearing);
    ImGui::SetNextWindowSize(ImVec2(d.x * 0.75f, d.y * 0.6f), ImGuiCond_Appearing);
    if (!ImGui::Begin("Compare", open)) {
        ImGui::End();
        return;
    }
    if (frozen_.empty()) {
        ImGui::TextWrapped(
            "No frozen image yet: 'freeze' (F) in the Render window keeps the current image "
            "(or the technique opened large) to compare later configurations with.");
        ImGui::End();
        return;
    }
    for (size_t i = 0; i < frozen_.size(); ++i) {
        if (i) ImGui::SameLine();
        if (ImGui::RadioButton((frozen_[i].label + "##f" + std::to_string(i)).c_str(), selected_ == i)) selected_ = i;
    }
    ImGui::Checkbox("difference", &difference_);
    ImGui::SameLine();
    ImGui::SetNextItemWidth(ImGui::GetFontSize() * 8.f);
    ImGui::SliderFloat("difference exposure", &diffExposure_, -10.f, 10.f, "%.1f stops");
    Frozen& f = frozen_[std::min(selected_, frozen_.size() - 1)];
    const Live& source = f.technique ? technique : render;
    if (!source.image) {
        ImGui::TextWrapped("open a technique large (click a grid cell) to compare with this frozen technique image");
        ImGui::End();
        return;
    }
    const Image& live = *source.image;
    const std::string& liveLabel = source.label;
    // Uploaded every frame the window is open: a handful of small images.
    f.texture->upload(viz::toneMap(f.image, tm), true);
    live_.upload(viz::toneMap(live, tm), true);
    const bool sameSize = f.image.width == live.width && f.image.height == live.height;
    const int panes = difference_ && sameSize ? 3 : 2;
    const float gap = ImGui::GetStyle().ItemSpacing.x;
    const float w = std::max(32.f, (ImGui::GetContentRegionAvail().x - gap * float(panes - 1)) / float(panes));
    image(*f.texture, w, ("frozen: " + f.label).c_str());
    ImGui::SameLine();
    image(live_, w, ("live: " + liveLabel).c_str());
    if (panes == 3) {
        viz::DifferenceStats ds;
        diff_.upload(viz::differenceImage(live, f.image, diffExposure_, &ds), true);
        ImGui::SameLine();
        char caption[160];
        std::snprintf(caption, sizeof caption, "live - frozen (red: live brighter), mean |d| %.3g", ds.meanAbs);
        image(diff_, w, caption);
    } else if (!sameSize) {
        ImGui::TextColored(ImVec4(1.f, 0.75f, 0.3f, 1.f), "no difference view: the images differ in size");
    }
    ImGui::End();
}

}  // namespace pl::app
