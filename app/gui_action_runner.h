// Runs an action script (gui_actions.h) in the window's frame loop: before a
// frame the next action is applied, once the previous one is answered; an
// action is answered by the first frame shown after it (a wait by its last
// frame, waitSpp by the frame showing that many samples per pixel). Its
// latency, from applying it to the end of that frame, is printed as one line
// per action; --actions-report writes them, with the process's resident
// memory after each action, as JSON. A Watchdog (gui_watchdog.h) ends the
// process when no frame is shown for the script's watchdogSeconds.
#pragma once
#include <chrono>
#include <optional>
#include <string>
#include <vector>
#include "gui_actions.h"
#include "gui_app.h"
#include "gui_watchdog.h"
#include "gui_window.h"

namespace pl::app {

class ActionRunner {
public:
    ActionRunner(const ActionScript& script, GuiApp& app, GuiWindow& window);

    void beforeFrame();
    void afterFrame();
    bool busy() const { return current_ || next_ < script_.actions.size(); }  // frames without idle waiting
    bool quit() const { return quit_; }                                       // the "quit" action was answered
    // The summary line and the report; false (after a line on stderr) when the report cannot be written.
    bool finish() const;

private:
    using Clock = std::chrono::steady_clock;
    struct Result {
        std::string action, note;
        double ms = 0, residentMb = 0;
    };
    bool answered(const GuiAction& a);
    void record(const GuiAction& a);

    const ActionScript& script_;
    GuiApp& app_;
    GuiWindow& window_;
    size_t next_ = 0;
    std::optional<size_t> current_;
    Clock::time_point start_;
    uint64_t framesLeft_ = 0;
    std::string note_;
    std::vector<Result> results_;
    bool quit_ = false;
    bool started_ = false;  // the window has shown a frame
    Watchdog watchdog_;
};

// The process's resident set size (/proc/self/statm), in MB; 0 where unknown.
double residentMegabytes();

}  // namespace pl::app
