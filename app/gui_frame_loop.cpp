#include "gui_frame_loop.h"
#include <imgui.h>
#include <chrono>
#include <cstdio>
#include <optional>
#include <thread>
#include "gui_action_runner.h"
#include "gui_frame_stats.h"
#include "gui_presenter.h"
#include "gui_window_export.h"

namespace pl::app {

namespace {

using Clock = std::chrono::steady_clock;
constexpr double kFrameMs = 16.0;

double ms(Clock::time_point a, Clock::time_point b) { return std::chrono::duration<double, std::milli>(b - a).count(); }

class FrameLoop {
public:
    FrameLoop(GuiWindow& window, GuiApp& app, const GuiOptions& o) : window_(window), app_(app), o_(o) {
        if (!o.actions.actions.empty()) actions_.emplace(o.actions, app, window);
    }
    int run();

private:
    struct Frame {
        bool last = false;      // --frames N reached
        bool exported = false;  // the window was written as PNG (not a UI frame)
    };
    void waitForEvents();
    void newFrame();
    Frame drawFrame();
    void swap(Clock::time_point t0, Clock::time_point t1, Clock::time_point t2, double fraction, bool exported);
    void pace(bool exported);
    void finish();

    GuiWindow& window_;
    GuiApp& app_;
    const GuiOptions& o_;
    FramePresenter presenter_;
    FrameStats stats_;
    Clock::time_point last_ = Clock::now(), lastInput_ = Clock::now();
    int frames_ = 0;
    int code_ = 0;
    std::optional<ActionRunner> actions_;  // --actions
};

int FrameLoop::run() {
    while (!window_.shouldClose() && !app_.wantsQuit()) {
        waitForEvents();
        if (actions_) actions_->beforeFrame();
        newFrame();
        const Frame f = drawFrame();
        if (actions_) actions_->afterFrame();
        pace(f.exported);
        if (f.last || (actions_ && actions_->quit())) break;
    }
    finish();
    return code_;
}

// A frame every 16 ms while the user interacts or the renderer runs;
// otherwise sleep until an event (at most 100 ms).
void FrameLoop::waitForEvents() {
    const SessionState state = app_.session().snapshot()->stats.state;
    const bool busy = Clock::now() - lastInput_ < std::chrono::seconds(1) || state == SessionState::Rendering ||
                      o_.frames > 0 || (actions_ && actions_->busy());
    if (busy)
        window_.pollEvents();
    else
        window_.waitEvents(0.1);
}

void FrameLoop::newFrame() {
    window_.newFrame();
    ImGuiIO& io = ImGui::GetIO();
    if (io.MouseDelta.x != 0.f || io.MouseDelta.y != 0.f || io.MouseWheel != 0.f || ImGui::IsAnyMouseDown() ||
        io.InputQueueCharacters.Size > 0 || ImGui::IsAnyItemActive())
        lastInput_ = Clock::now();
    for (bool down : io.KeysDown)
        if (down) lastInput_ = Clock::now();
}

// The panels, then only what changed drawn again (software OpenGL spends most
// of a frame rasterising the window), an export if one is due, the swap.
FrameLoop::Frame FrameLoop::drawFrame() {
    const auto t0 = Clock::now();
    app_.frame();
    const auto t1 = Clock::now();
    ImGui::Render();
    ++frames_;
    Frame f;
    f.last = o_.frames > 0 && frames_ >= o_.frames;
    std::optional<std::string> exportPath = app_.takeWindowExport();
    if (f.last && !o_.screenshot.empty()) exportPath = o_.screenshot;
    f.exported = exportPath.has_value();
    ImDrawData& draw = *ImGui::GetDrawData();
    const FramePresenter::Result shown = presenter_.present(
        draw, [&](ImTextureID t) { return app_.textureVersion(unsigned(reinterpret_cast<uintptr_t>(t))); },
        window_.exposed() || f.exported);  // an export reads the whole back buffer
    const auto t2 = Clock::now();
    if (shown.drawn && o_.checkDrawing) stats_.addCheck(presenter_.verify(draw));
    if (exportPath) {
        const std::optional<std::string> error = exportWindow(app_, *exportPath, window_.framebufferSize());
        if (error && f.last) {
            std::fprintf(stderr, "pathlab: %s\n", error->c_str());
            code_ = 2;
        }
    }
    if (shown.drawn) swap(t0, t1, t2, shown.fraction, f.exported);
    return f;
}

void FrameLoop::swap(Clock::time_point t0, Clock::time_point t1, Clock::time_point t2, double fraction, bool exported) {
    const auto t3 = Clock::now();
    window_.swapBuffers();
    const auto t4 = Clock::now();
    stats_.addDrawn(frames_ > FrameStats::kWarmUp && !exported, ms(t0, t1), ms(t1, t2), ms(t3, t4), fraction);
    window_.clearExposed();
}

// At most 60 frames per second (an unchanged frame costs well under a millisecond).
void FrameLoop::pace(bool exported) {
    auto now = Clock::now();
    if (ms(last_, now) < kFrameMs) {
        std::this_thread::sleep_for(std::chrono::duration<double, std::milli>(kFrameMs - ms(last_, now)));
        now = Clock::now();
    }
    // Exports and checks are not UI frames.
    if (frames_ > FrameStats::kWarmUp && !exported && !o_.checkDrawing)
        stats_.addInterval(ms(last_, now), now - lastInput_ < std::chrono::milliseconds(200));
    last_ = now;
}

void FrameLoop::finish() {
    if (!o_.saveState.empty() && !saveStateOnQuit(app_, o_.saveState)) code_ = 2;
    if (actions_ && !actions_->finish()) code_ = 2;
    if (o_.frames <= 0 && !actions_) return;
    stats_.print(frames_, app_.session().snapshot()->stats, o_.checkDrawing, presenter_.direct());
    if (!o_.screenshot.empty() && code_ == 0) std::printf("screenshot: %s\n", o_.screenshot.c_str());
}

}  // namespace

int runFrameLoop(GuiWindow& window, GuiApp& app, const GuiOptions& o) { return FrameLoop(window, app, o).run(); }

}  // namespace pl::app
