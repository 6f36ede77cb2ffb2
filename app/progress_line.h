// The progress of a long command (render, reference, converge, stress --long)
// on one line of a terminal: what it is doing (spp, configuration), how far
// it is, elapsed and remaining time, redrawn in place at most 5 times a
// second and erased when done. Nothing at all when stderr is not a terminal
// (a log, a pipe) or with --quiet: those get only the result lines.
#pragma once
#include <chrono>
#include <string>

namespace pl::app {

class ProgressLine {
public:
    // Draws only when `enabled` and stderr is a terminal.
    explicit ProgressLine(bool enabled);
    ~ProgressLine();
    ProgressLine(const ProgressLine&) = delete;
    ProgressLine& operator=(const ProgressLine&) = delete;

    bool drawing() const { return on_; }
    // fraction in [0, 1] of the whole command; remaining = elapsed (1 - f) / f.
    // The first call draws, later ones at most every 200 ms (force: now).
    void show(double fraction, const std::string& what, bool force = false);
    // Erases the line (a result line can follow).
    void finish();

private:
    using Clock = std::chrono::steady_clock;
    bool on_ = false, drawn_ = false;
    Clock::time_point start_, last_;
};

}  // namespace pl::app
