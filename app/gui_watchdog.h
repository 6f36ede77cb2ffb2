// A thread that ends the process when the window stops answering: beat() each
// time a frame is shown (or an action applied), naming what is pending; no
// beat for `seconds` while something is pending: one line on stderr naming it
// and exit code 3 (a deadlock or a hang, never a slow but living window).
#pragma once
#include <chrono>
#include <condition_variable>
#include <mutex>
#include <string>
#include <thread>

namespace pl::app {

class Watchdog {
public:
    explicit Watchdog(double seconds);
    ~Watchdog();
    Watchdog(const Watchdog&) = delete;
    Watchdog& operator=(const Watchdog&) = delete;

    void beat(const std::string& pending);  // "": nothing pending (the watchdog sleeps)

private:
    void run();

    using Clock = std::chrono::steady_clock;
    const double seconds_;
    std::mutex mutex_;
    std::condition_variable wake_;
    Clock::time_point last_ = Clock::now();
    std::string pending_;
    bool stop_ = false;
    std::thread thread_;  // last: started once the members above exist
};

}  // namespace pl::app
