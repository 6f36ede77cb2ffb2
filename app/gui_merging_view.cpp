// GuiApp::requestMergingViews: what the scene view shows of vertex merging.
// The session takes the light vertices and answers the merge query on its
// render thread between iterations (render_session.h); the window only asks
// and shows the answer once it is the one for what it asked.
#include <imgui.h>
#include <algorithm>
#include "gui_app.h"

namespace pl::app {

namespace {
// The eye vertices z_{t-1}, t = 2 .. K, a merge starts from (VertexMerging::merge):
// surface, not purely specular; PPM only the first. Their indices z_i into `index`.
void mergePoints(const PathRecord& rec, const RenderSettings& s, MergeQuery& q, std::vector<Vec3>& n,
                 std::vector<int>& index) {
    for (size_t i = 1; i < rec.eye.size() && int(i) < s.maxLength; ++i) {
        const VertexRecord& z = rec.eye[i];
        if (z.kind != "surface" || z.delta || z.infinite) continue;
        q.at.push_back(z.p);
        n.push_back(z.n);
        index.push_back(int(i));
        if (s.algorithm == Algorithm::PPM) break;
    }
}
}  // namespace

void GuiApp::requestMergingViews(const SessionSnapshot& s) {
    const bool merging = usesMerging(st_.settings.algorithm);
    session_->requestLightVertices(st_.lightVertices && merging ? LightVertexCloud::kDefaultBudget : 0);
    sceneView_.setLightVertices(st_.lightVertices ? s.lightVertices : nullptr, st_.lightVertexColour);
    // Every merge point of the sample is asked (stepping through the path
    // does not ask again); the selected eye vertex's disc alone is shown.
    std::optional<MergeQuery> q;
    std::vector<Vec3> normals;
    std::vector<int> index;
    int only = -1;
    if (st_.mergeRadius && merging && record_) {
        q.emplace();
        q->sample = st_.sample;
        mergePoints(*record_, st_.settings, *q, normals, index);
        const viz::PathReveal rv = viz::revealSteps(*record_, steps_, st_.step);
        const int selected = rv.currentMerge >= 0 ? record_->merges[size_t(rv.currentMerge)].t - 1 : rv.currentEye;
        if (selected >= 0) {
            const auto it = std::find(index.begin(), index.end(), selected);
            only = it == index.end() ? int(index.size()) : int(it - index.begin());  // past the end: none
        }
    }
    session_->requestMergeQuery(q);
    mergeQuery_ = q;
    // The answer to this very query, of the configuration shown.
    if (q && s.merges && s.merges->query == *q && s.merges->generation == s.stats.generation) {
        merges_ = s.merges;
        mergeOverlay_.merges = merges_.get();
        mergeOverlay_.normals = normals;
        mergeOverlay_.only = only;
    } else {
        merges_.reset();
        mergeOverlay_.merges = nullptr;
    }
    mergeOverlay_.colouring = st_.lightVertexColour;
}

void GuiApp::mergingViewControls() {
    const bool merging = usesMerging(st_.settings.algorithm);
    ImGui::BeginDisabled(!merging);
    ImGui::Checkbox("light vertices", &st_.lightVertices);
    if (ImGui::IsItemHovered(ImGuiHoveredFlags_AllowWhenDisabled))
        ImGui::SetTooltip(
            "PPM, BPM, VCM: the light vertices the last finished iteration stored for merging\n"
            "(surface, not purely specular; y0 on the light is not stored for merging),\n"
            "at most %zu of them, evenly subsampled; coloured by depth y1 (direct from the light),\n"
            "y2, y3, y4+, or by the hue of their throughput (colour bleeding)",
            LightVertexCloud::kDefaultBudget);
    if (st_.lightVertices) {
        ImGui::SameLine();
        ImGui::SetNextItemWidth(ImGui::CalcTextSize("throughput").x + 40.f);
        int c = int(st_.lightVertexColour);
        if (ImGui::Combo("##colour", &c, "depth\0throughput\0")) st_.lightVertexColour = viz::LightVertexColouring(c);
    }
    ImGui::SameLine();
    ImGui::Checkbox("merge radius", &st_.mergeRadius);
    if (ImGui::IsItemHovered(ImGuiHoveredFlags_AllowWhenDisabled))
        ImGui::SetTooltip(
            "inspector: the merge radius r of the inspected sample's iteration as a disc at its eye vertex\n"
            "(the selected step's, else every non-specular one), and the light vertices the store's\n"
            "query finds within r, ringed in white: the ones the merge there uses");
    ImGui::EndDisabled();
}

}  // namespace pl::app
