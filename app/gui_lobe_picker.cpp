#include "gui_lobe_picker.h"
#include <imgui.h>
#include <cmath>

namespace pl::app {

namespace {
const VertexRecord* vertexAt(const PathRecord& rec, int i, bool& lightSide, int& index) {
    lightSide = i < int(rec.light.size());
    index = lightSide ? i : i - int(rec.light.size());
    const auto& path = lightSide ? rec.light : rec.eye;
    return i >= 0 && index < int(path.size()) ? &path[size_t(index)] : nullptr;
}
}  // namespace

void LobePicker::controls(const PathRecord& rec, const Scene& scene) {
    bool changed = rec.sampleIndex != sample_ || rec.pixelX != pixelX_ || rec.pixelY != pixelY_;
    if (changed) exponent_ = -1.f;
    bool lightSide;
    int index;
    const VertexRecord* v = vertexAt(rec, vertex_, lightSide, index);
    ImGui::SetNextItemWidth(90);
    if (ImGui::BeginCombo("lobe at", v ? v->name.c_str() : "none")) {
        if (ImGui::Selectable("none", !v)) vertex_ = -1, changed = true;
        for (int i = 0; i < int(rec.light.size() + rec.eye.size()); ++i) {
            const VertexRecord* c = vertexAt(rec, i, lightSide, index);
            if (c && ImGui::Selectable(c->name.c_str(), i == vertex_)) vertex_ = i, exponent_ = -1.f, changed = true;
        }
        ImGui::EndCombo();
    }
    if (ImGui::IsItemHovered())
        ImGui::SetTooltip(
            "draws at the vertex: f cos (yellow) and the sampling density p_w (cyan) from the renderer's\n"
            "BSDF, Le cos at y0, We/p(z0) at z0; the sampled direction (magenta), connections (green)");
    v = vertexAt(rec, vertex_, lightSide, index);
    const Material* m = v && v->material >= 0 && size_t(v->material) < scene.materials.size()
                            ? &scene.materials[size_t(v->material)]
                            : nullptr;
    if (m && m->type == MaterialType::Diffuse && !isBlack(m->phong)) {
        ImGui::SameLine();
        float n = exponent_ < 0.f ? m->phongExponent : exponent_;
        ImGui::SetNextItemWidth(160);
        if (ImGui::SliderFloat("Phong n", &n, 1.f, 10000.f, "%.0f", ImGuiSliderFlags_Logarithmic)) {
            exponent_ = n;
            changed = true;
        }
    }
    ImGui::SameLine();
    changed |= ImGui::Checkbox("density", &density_);
    if (changed) rebuild(rec, scene);
}

void LobePicker::rebuild(const PathRecord& rec, const Scene& scene) {
    sample_ = rec.sampleIndex;
    pixelX_ = rec.pixelX;
    pixelY_ = rec.pixelY;
    ++version_;
    bool lightSide;
    int index;
    const VertexRecord* v = vertexAt(rec, vertex_, lightSide, index);
    active_ = v != nullptr && !v->infinite;
    if (!active_) return;
    lobe_ = recordedVertexLobe(scene, rec, lightSide, index, exponent_);
    overlay_ = {};
    overlay_.at = v->p;
    overlay_.lobe = &lobe_;
    overlay_.size = 0.12f * scene.bounds().radius;
    overlay_.density = density_;
    const auto& path = lightSide ? rec.light : rec.eye;
    if (size_t(index) + 1 < path.size()) overlay_.sampled.push_back(glm::normalize(path[size_t(index) + 1].p - v->p));
    for (const TechniqueRecord& t : rec.techniques) {
        if (!t.evaluated || !t.hasSegment || t.from == t.to) continue;
        if (t.from == v->p) overlay_.connections.push_back(glm::normalize(t.to - t.from));
        if (t.to == v->p) overlay_.connections.push_back(glm::normalize(t.from - t.to));
    }
}

}  // namespace pl::app
