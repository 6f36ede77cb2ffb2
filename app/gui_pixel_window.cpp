#include "gui_pixel_window.h"
#include <imgui.h>
#include <algorithm>
#include <cstdio>
#include <functional>
#include "viz/pixel_histogram_view.h"
#include "viz/technique_breakdown_view.h"

namespace pl::app {

namespace {
const ImVec4 kDim(0.6f, 0.6f, 0.6f, 1.f);

ImTextureID textureId(GLuint t) { return reinterpret_cast<ImTextureID>(static_cast<intptr_t>(t)); }

// Draws `fb` as an ImGui image; returns the mouse position inside it when clicked.
std::optional<glm::vec2> clickableImage(const viz::Framebuffer& fb) {
    ImGui::Image(textureId(fb.texture()), ImVec2(float(fb.width()), float(fb.height())), ImVec2(0, 1), ImVec2(1, 0));
    if (!ImGui::IsItemClicked(ImGuiMouseButton_Left)) return std::nullopt;
    const ImVec2 m = ImGui::GetMousePos(), o = ImGui::GetItemRectMin();
    return glm::vec2(m.x - o.x, m.y - o.y);
}

template <class Draw>
void redraw(viz::Framebuffer& fb, std::string& shown, const std::string& key, viz::Canvas& c, int w, int h,
            Draw&& draw) {
    if (key == shown && fb.width() == w && fb.height() == h) return;
    fb.resize(w, h);
    fb.bind();
    c.begin(w, h);
    draw(c, viz::Rect{0, 0, float(w), float(h)});
    c.end();
    shown = key;
}
}  // namespace

PixelWindow::PixelWindow(int threads) : job_(threads, true) {}

void PixelWindow::start(const RenderSession& session, glm::ivec2 pixel) {
    auto scene = session.scene();
    if (!scene) return;
    PixelStudyRequest q;
    q.settings = session.settings();
    q.region = {pixel.x, pixel.y, 1, 1};
    q.iterations = samples_;
    q.compareHeuristics = compare_;
    target_ = pixel;
    job_.start(scene, q);
}

bool PixelWindow::runAndWait(const RenderSession& session, glm::ivec2 pixel, int samples, bool compare,
                             double timeout) {
    samples_ = samples;
    compare_ = compare;
    start(session, pixel);
    return job_.wait(timeout) && job_.status().error.empty();
}

bool inspectContribution(GuiState& st, const PixelStudy& s, int index) {
    if (index < 0 || size_t(index) >= s.samples.contributions.size()) return false;
    const RegionContribution& r = s.samples.contributions[size_t(index)];
    st.pixel = glm::ivec2(r.sourceX, r.sourceY);  // t <= 1: the pixel whose light subpath made the splat
    st.sample = r.sample;
    st.step = -1;
    return true;
}

bool PixelWindow::replay(GuiState& st, int index) const {
    auto s = study();
    return s && inspectContribution(st, *s, index);
}

void PixelWindow::frame(GuiState& st, bool* open, const RenderSession& session, viz::Canvas& canvas,
                        const std::function<void(const std::string&, bool)>& status) {
    // A click in the render view (any change of st.pixel outside this window)
    // picks the pixel to study; this window's own replays, which move st.pixel
    // to a source pixel, are absorbed by lastClicked_ at the end of the frame.
    if (st.pixel != lastClicked_ && st.pixel) target_ = st.pixel;
    if (!*open) {
        lastClicked_ = st.pixel;
        return;
    }
    ImVec2 d = ImGui::GetIO().DisplaySize;
    ImGui::SetNextWindowPos(ImVec2(d.x * 0.2f, d.y * 0.6f), ImGuiCond_FirstUseEver);  // over the technique grid
    ImGui::SetNextWindowSize(ImVec2(d.x * 0.5f, d.y * 0.4f), ImGuiCond_FirstUseEver);
    if (ImGui::Begin("Pixel", open)) {
        controls(st, session, status);
        panels(st, canvas, status);
    }
    ImGui::End();
    lastClicked_ = st.pixel;
}

void PixelWindow::controls(GuiState& st, const RenderSession& session,
                           const std::function<void(const std::string&, bool)>& status) {
    if (target_)
        ImGui::Text("pixel %d,%d", target_->x, target_->y);
    else
        ImGui::TextColored(kDim, "click a pixel in the render view");
    ImGui::SameLine();
    ImGui::SetNextItemWidth(120);
    ImGui::InputInt("N samples", &samples_, 64, 1024);
    samples_ = std::clamp(samples_, 64, 65536);
    ImGui::SameLine();
    ImGui::Checkbox("balance/power/uniform (3x)", &compare_);
    const PixelJobStatus js = job_.status();
    // N iterations of the whole image, at the render's own speed (times 3 with the comparison).
    const SessionStats& ss = session.snapshot()->stats;
    if (ss.samplesPerSecond > 0) {
        const double seconds = double(samples_) * ss.width * ss.height * (compare_ ? 3 : 1) / ss.samplesPerSecond;
        ImGui::SameLine();
        ImGui::TextColored(kDim, "~%.0f s", seconds);
    }
    ImGui::SameLine();
    if (ImGui::Button("compute") && target_) start(session, *target_);
    ImGui::SameLine();
    if (ImGui::Button("go to brightest") && target_) {
        auto s = study();
        const bool current = s && s->request.region.x == target_->x && s->request.region.y == target_->y;
        if (current && !s->statistics.largest.empty())
            replay(st, s->statistics.largest[0]);
        else {
            start(session, *target_);
            goToBrightest_ = true;
        }
    }
    if (js.running) {
        ImGui::SameLine();
        ImGui::ProgressBar(js.total ? float(js.done) / float(js.total) : 0.f, ImVec2(160, 0));
        ImGui::SameLine();
        if (ImGui::Button("stop")) job_.cancel();
    }
    if (!js.error.empty()) status(js.error, true);
    if (goToBrightest_ && !js.running) {
        goToBrightest_ = false;
        auto s = study();
        if (s && !s->statistics.largest.empty()) replay(st, s->statistics.largest[0]);
    }
    if (auto s = study())
        ImGui::TextColored(kDim,
                           "%d samples of the whole image in %.2f s (%s); total (%.5g %.5g %.5g) = the render's pixel",
                           s->statistics.iterations, s->seconds, heuristicName(s->request.settings.heuristic),
                           s->statistics.total.x, s->statistics.total.y, s->statistics.total.z);
}

void PixelWindow::panels(GuiState& st, viz::Canvas& canvas,
                         const std::function<void(const std::string&, bool)>& status) {
    auto s = study();
    if (!s) return;
    const ImVec2 avail = ImGui::GetContentRegionAvail();
    const int w = std::max(64, int(avail.x)), h = std::max(64, int(avail.y / 2) - 4);
    const std::string k = std::to_string(job_.status().generation);
    redraw(histogramFb_, histogramKey_, k, canvas, w, h,
           [&](viz::Canvas& c, const viz::Rect& a) { viz::drawPixelHistogram(c, a, *s, 1); });
    auto pick = [&](int index) {
        if (!replay(st, index)) return;
        const RegionContribution& r = s->samples.contributions[size_t(index)];
        status("inspecting sample " + std::to_string(r.sample) + " of pixel " + std::to_string(r.sourceX) + "," +
                   std::to_string(r.sourceY) + ": " + techniqueLabel(r.c.technique()) + " lands in " +
                   std::to_string(r.c.x) + "," + std::to_string(r.c.y),
               false);
    };
    if (auto m = clickableImage(histogramFb_)) {
        const viz::HistogramHit hit =
            viz::histogramHit(viz::histogramLayout({0, 0, float(w), float(h)}, *s, 1), *s, *m);
        if (hit.contribution >= 0) pick(hit.contribution);
    }
    redraw(breakdownFb_, breakdownKey_, k, canvas, w, h,
           [&](viz::Canvas& c, const viz::Rect& a) { viz::drawTechniqueBreakdown(c, a, s->breakdown, 1); });
    if (auto m = clickableImage(breakdownFb_)) {
        const int row = viz::breakdownHit(viz::breakdownLayout({0, 0, float(w), float(h)}, s->breakdown, 1), *m);
        if (row >= 0)  // the technique's largest contribution
            for (const TechniqueStatistics& t : s->statistics.techniques)
                if (t.st == s->breakdown.rows[size_t(row)].st && t.maxIndex >= 0) pick(t.maxIndex);
    }
}

}  // namespace pl::app
