#include "gui_path_field.h"
#include <imgui.h>
#include <imgui_stdlib.h>
#include <stdexcept>
#include "renderer/path_expression.h"

namespace pl::app {

bool pathExpressionField(std::string& field, RenderSettings& s, std::string& error) {
    ImGui::InputTextWithHint("paths", "all (e.g. L S+ D E)", &field);
    const bool released = ImGui::IsItemDeactivatedAfterEdit();
    if (ImGui::IsItemHovered())
        ImGui::SetTooltip(
            "light path expression: only these paths in the image and the technique images\n"
            "L light, D diffuse, G glossy, S specular, E eye; . any vertex; a|b; a* a+ a?; ( ); leading ! = all "
            "others\n"
            "e.g. L S+ D E (caustics), L D S+ E (diffuse seen in a mirror), L .* S D S .* E (SDS)");
    if (!released || field == s.paths) return false;
    try {
        if (field.find_first_not_of(" \t") != std::string::npos) (void)PathExpression::parse(field);
        s.paths = field.find_first_not_of(" \t") == std::string::npos ? std::string() : field;
        return true;
    } catch (const std::invalid_argument& e) {
        error = e.what();
        return false;
    }
}

}  // namespace pl::app
