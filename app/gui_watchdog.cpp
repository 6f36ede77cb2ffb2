#include "gui_watchdog.h"
#include <cstdio>
#include <cstdlib>

namespace pl::app {

Watchdog::Watchdog(double seconds) : seconds_(seconds), thread_([this] { run(); }) {}

Watchdog::~Watchdog() {
    {
        std::lock_guard<std::mutex> lock(mutex_);
        stop_ = true;
    }
    wake_.notify_all();
    thread_.join();
}

void Watchdog::beat(const std::string& pending) {
    std::lock_guard<std::mutex> lock(mutex_);
    last_ = Clock::now();
    pending_ = pending;
}

void Watchdog::run() {
    std::unique_lock<std::mutex> lock(mutex_);
    while (!stop_) {
        wake_.wait_for(lock, std::chrono::milliseconds(50));
        const double quiet = std::chrono::duration<double>(Clock::now() - last_).count();
        if (!stop_ && !pending_.empty() && quiet > seconds_) {
            std::fprintf(stderr, "pathlab: %s: not answered within %.1f s (the window is stuck)\n", pending_.c_str(),
                         seconds_);
            std::fflush(stderr);
            std::_Exit(3);
        }
    }
}

}  // namespace pl::app
