// The GUI's "Pixel" window: why does this pixel look like that? For the
// pixel clicked in the render view it runs the per-pixel sample explorer
// (analysis/pixel_study.h) in the background (session/pixel_study_job.h)
// with the session's scene and settings for N samples, and shows the
// histogram of the contributions and the technique breakdown
// (viz/pixel_histogram_view.h, viz/technique_breakdown_view.h). Clicking a
// bar or a listed sample replays that sample in the path inspector (for a
// splat: the source pixel's sample); "go to brightest" replays the largest.
#pragma once
#include <functional>
#include <glm/vec2.hpp>
#include <memory>
#include <optional>
#include <string>
#include "gui_state.h"
#include "session/pixel_study_job.h"
#include "session/render_session.h"
#include "viz/canvas.h"
#include "viz/gl_resources.h"

namespace pl::app {

// Points the inspector (st.pixel, st.sample) at contribution `index` of the
// study: the sample that made it, for a splat in its source pixel.
bool inspectContribution(GuiState& st, const PixelStudy& study, int index);

class PixelWindow {
public:
    explicit PixelWindow(int threads);
    // One frame of the window (between ImGui::NewFrame and Render). A replay
    // sets st.pixel and st.sample for the inspector; `status` reports.
    // Closed (*open false) it only follows the clicks; its close button clears *open.
    void frame(GuiState& st, bool* open, const RenderSession& session, viz::Canvas& canvas,
               const std::function<void(const std::string&, bool)>& status);
    // Headless use (tests, screenshots): start for `pixel` and wait.
    bool runAndWait(const RenderSession& session, glm::ivec2 pixel, int samples, bool compare, double timeout);
    std::shared_ptr<const PixelStudy> study() const { return job_.status().result; }
    // Replays contribution `index` of the current study into st; false when there is none.
    bool replay(GuiState& st, int index) const;

private:
    void start(const RenderSession& session, glm::ivec2 pixel);
    void controls(GuiState& st, const RenderSession& session,
                  const std::function<void(const std::string&, bool)>& status);
    void panels(GuiState& st, viz::Canvas& canvas, const std::function<void(const std::string&, bool)>& status);

    PixelStudyJob job_;
    std::optional<glm::ivec2> target_;       // the pixel studied (the render view's click)
    std::optional<glm::ivec2> lastClicked_;  // st.pixel as last seen (a replay moves it to a source pixel)
    int samples_ = 256;
    bool compare_ = true, goToBrightest_ = false;
    viz::Framebuffer histogramFb_, breakdownFb_;
    std::string histogramKey_, breakdownKey_;
};

}  // namespace pl::app
