#include "progress_line.h"
#include <algorithm>
#include <cstdio>
#include <unistd.h>

namespace pl::app {

namespace {
std::string duration(double s) {
    char text[32];
    if (s < 60)
        std::snprintf(text, sizeof text, "%.1f s", s);
    else
        std::snprintf(text, sizeof text, "%d min %02d s", int(s) / 60, int(s) % 60);
    return text;
}
}  // namespace

ProgressLine::ProgressLine(bool enabled) : on_(enabled && isatty(fileno(stderr))), start_(Clock::now()) {}

ProgressLine::~ProgressLine() { finish(); }

void ProgressLine::show(double fraction, const std::string& what, bool force) {
    if (!on_) return;
    const Clock::time_point now = Clock::now();
    if (drawn_ && !force && now - last_ < std::chrono::milliseconds(200)) return;
    last_ = now;
    drawn_ = true;
    const double f = std::clamp(fraction, 0.0, 1.0);
    const double elapsed = std::chrono::duration<double>(now - start_).count();
    const int width = 20, filled = int(f * width);
    const std::string remaining = f > 0 ? duration(elapsed * (1 - f) / f) : "?";
    // \r: back to the start of the line; ESC [K: erase the rest of it.
    std::fprintf(stderr, "\r%s [%s%s] %3d%%  elapsed %s  remaining %s\33[K", what.c_str(),
                 std::string(size_t(filled), '#').c_str(), std::string(size_t(width - filled), '.').c_str(),
                 int(f * 100), duration(elapsed).c_str(), remaining.c_str());
    std::fflush(stderr);
}

void ProgressLine::finish() {
    if (!on_ || !drawn_) return;
    std::fprintf(stderr, "\r\33[K");
    std::fflush(stderr);
    drawn_ = false;
}

}  // namespace pl::app
