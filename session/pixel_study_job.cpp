#include "pixel_study_job.h"
#include <chrono>
#include <thread>

namespace pl {

PixelStudyJob::PixelStudyJob(int threads, bool background)
    // One slot is kept for a thread that enters the arena (none does: the
    // study runs on the arena's workers, so `threads` of them are asked for).
    : arena_(threads > 0 ? threads + 1 : int(tbb::task_arena::automatic), 1) {
    arena_.initialize();
    if (background) priority_ = std::make_unique<BackgroundPriority>(arena_);
}

PixelStudyJob::~PixelStudyJob() {
    cancel_ = true;
    arena_.execute([&] { group_.wait(); });
}

void PixelStudyJob::cancel() {
    cancel_ = true;
    arena_.execute([&] { group_.wait(); });
    std::lock_guard<std::mutex> lock(mutex_);
    status_.running = false;
}

void PixelStudyJob::start(std::shared_ptr<const Scene> scene, const PixelStudyRequest& request) {
    cancel();
    cancel_ = false;
    done_ = 0;
    {
        std::lock_guard<std::mutex> lock(mutex_);
        status_.running = true;
        status_.error.clear();
        status_.total = request.iterations * (request.compareHeuristics ? 3 : 1);
    }
    arena_.execute([&] { group_.run([this, scene, request] { run(scene, request); }); });
}

void PixelStudyJob::run(std::shared_ptr<const Scene> scene, PixelStudyRequest request) {
    PixelSampleRun r;
    r.arena = &arena_;
    r.cancel = &cancel_;
    r.progress = [this](int n) { done_ = n; };
    std::shared_ptr<const PixelStudy> result;
    std::string error;
    try {
        auto study = std::make_shared<PixelStudy>(studyPixel(*scene, request, r));
        if (study->complete) result = study;
    } catch (const std::exception& e) {
        error = e.what();
    }
    std::lock_guard<std::mutex> lock(mutex_);
    status_.running = false;
    status_.error = error;
    if (result) {
        status_.result = result;
        ++status_.generation;
    }
}

PixelJobStatus PixelStudyJob::status() const {
    std::lock_guard<std::mutex> lock(mutex_);
    PixelJobStatus s = status_;
    s.done = done_;
    return s;
}

bool PixelStudyJob::wait(double timeoutSeconds) const {
    const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeoutSeconds);
    while (status().running) {
        if (std::chrono::steady_clock::now() > end) return false;
        std::this_thread::sleep_for(std::chrono::milliseconds(5));
    }
    return true;
}

}  // namespace pl
