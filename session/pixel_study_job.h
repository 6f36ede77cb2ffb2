// The per-pixel sample explorer in the background: studyPixel()
// (analysis/pixel_study.h) runs as a oneTBB task in the job's own arena, whose
// threads yield to the user interface (background_priority.h), so that the
// UI never waits for it. A new request cancels the running one; the UI
// polls status() each frame. All member functions are thread-safe.
#pragma once
#include <atomic>
#include <memory>
#include <mutex>
#include <string>
#include "analysis/pixel_study.h"
#include "background_priority.h"

#include <tbb/task_arena.h>
#include <tbb/task_group.h>

namespace pl {

struct PixelJobStatus {
    bool running = false;
    int done = 0, total = 0;                   // iterations over all runs
    std::shared_ptr<const PixelStudy> result;  // the last finished study (null: none yet)
    std::string error;                         // the last request's error, if any
    uint64_t generation = 0;                   // +1 per finished study
};

class PixelStudyJob {
public:
    explicit PixelStudyJob(int threads = 0, bool background = true);
    ~PixelStudyJob();  // cancels and waits
    PixelStudyJob(const PixelStudyJob&) = delete;
    PixelStudyJob& operator=(const PixelStudyJob&) = delete;

    void start(std::shared_ptr<const Scene> scene, const PixelStudyRequest& request);
    void cancel();
    PixelJobStatus status() const;
    bool wait(double timeoutSeconds) const;  // until no study is running; false on timeout

private:
    void run(std::shared_ptr<const Scene> scene, PixelStudyRequest request);

    tbb::task_arena arena_;
    std::unique_ptr<BackgroundPriority> priority_;
    tbb::task_group group_;
    std::atomic<bool> cancel_{false};
    std::atomic<int> done_{0};
    mutable std::mutex mutex_;
    PixelJobStatus status_;
};

}  // namespace pl
