#include "gui_action_runner.h"
#include <unistd.h>
#include <nlohmann/json.hpp>
#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>

namespace pl::app {

using Kind = GuiAction::Kind;

double residentMegabytes() {
    std::ifstream f("/proc/self/statm");
    long pages = 0, resident = 0;
    if (!(f >> pages >> resident)) return 0.0;
    return double(resident) * double(sysconf(_SC_PAGESIZE)) / (1024.0 * 1024.0);
}

ActionRunner::ActionRunner(const ActionScript& script, GuiApp& app, GuiWindow& window)
    : script_(script), app_(app), window_(window), watchdog_(script.watchdogSeconds) {}

namespace {
std::string pendingText(size_t index, size_t count, const GuiAction& a) {
    return "action " + std::to_string(index + 1) + "/" + std::to_string(count) + " (" + a.describe() + ")";
}
}  // namespace

// The first action once the window has shown its first frame (start-up: shaders, fonts).
void ActionRunner::beforeFrame() {
    if (!started_ || current_ || quit_ || next_ >= script_.actions.size()) return;
    const GuiAction& a = script_.actions[next_];
    current_ = next_++;
    start_ = Clock::now();
    watchdog_.beat(pendingText(*current_, script_.actions.size(), a));
    note_.clear();
    switch (a.kind) {
    case Kind::Resize: window_.resize(a.x, a.y); break;
    case Kind::Wait: framesLeft_ = a.integer; break;
    case Kind::WaitSpp:
    case Kind::Quit: break;
    default: note_ = app_.perform(a);
    }
}

// Whether the frame just shown answers the current action.
bool ActionRunner::answered(const GuiAction& a) {
    if (a.kind == Kind::Wait) return --framesLeft_ == 0;
    if (a.kind == Kind::WaitSpp) {
        const SessionStats& s = app_.session().snapshot()->stats;
        if (s.spp >= a.integer) return true;
        if (s.state == SessionState::Rendering) return false;
        note_ = std::string("the session is ") + sessionStateName(s.state) + " at " + std::to_string(s.spp) + " spp";
        return true;
    }
    if (a.kind == Kind::Screenshot && !std::filesystem::exists(a.text)) note_ = a.text + ": not written";
    return true;
}

void ActionRunner::afterFrame() {
    started_ = true;
    if (!current_) return;
    const GuiAction& a = script_.actions[*current_];
    watchdog_.beat(pendingText(*current_, script_.actions.size(), a));
    if (!answered(a)) return;
    record(a);
    if (a.kind == Kind::Quit) quit_ = true;
    current_.reset();
    if (next_ >= script_.actions.size()) watchdog_.beat("");  // the script is over: the window is the user's
}

void ActionRunner::record(const GuiAction& a) {
    Result r;
    r.action = a.describe();
    r.note = note_;
    r.ms = std::chrono::duration<double, std::milli>(Clock::now() - start_).count();
    r.residentMb = residentMegabytes();
    std::printf("action %zu/%zu %s: %.1f ms%s%s\n", *current_ + 1, script_.actions.size(), r.action.c_str(), r.ms,
                r.note.empty() ? "" : "  status: ", r.note.c_str());
    std::fflush(stdout);
    results_.push_back(std::move(r));
}

bool ActionRunner::finish() const {
    if (results_.empty()) return true;
    std::vector<double> ms;
    size_t worst = 0;
    for (size_t i = 0; i < results_.size(); ++i) {
        ms.push_back(results_[i].ms);
        if (results_[i].ms > results_[worst].ms) worst = i;
    }
    std::nth_element(ms.begin(), ms.begin() + ms.size() / 2, ms.end());
    const double median = ms[ms.size() / 2];
    std::printf(
        "actions: %zu of %zu answered, latency median %.1f ms, max %.1f ms (action %zu: %s), resident %.1f MB\n",
        results_.size(), script_.actions.size(), median, results_[worst].ms, worst + 1, results_[worst].action.c_str(),
        residentMegabytes());
    if (script_.report.empty()) return true;
    nlohmann::json j = {{"file", script_.file},
                        {"medianMs", median},
                        {"maxMs", results_[worst].ms},
                        {"actions", nlohmann::json::array()}};
    for (size_t i = 0; i < results_.size(); ++i)
        j["actions"].push_back({{"index", i + 1},
                                {"action", results_[i].action},
                                {"ms", results_[i].ms},
                                {"residentMB", results_[i].residentMb},
                                {"status", results_[i].note}});
    std::ofstream f(script_.report);
    f << j.dump(1) << "\n";
    if (f) return true;
    std::fprintf(stderr, "pathlab: %s: cannot write the action report\n", script_.report.c_str());
    return false;
}

}  // namespace pl::app
