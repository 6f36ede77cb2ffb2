// The one interface between the progressive render loop and a user interface:
// a background thread runs ProgressiveRenderer iterations; the UI sends
// commands (new scene or settings - accumulation restarts -, pause, resume,
// reset, a target spp or time) and reads immutable snapshots (the current
// image, technique images of the techniques it asks for, statistics). Every
// number in a snapshot is the renderer's own (Film, ProgressiveRenderer).
// All member functions are thread-safe.
#pragma once
#include <condition_variable>
#include <memory>
#include <mutex>
#include <optional>
#include <thread>
#include <vector>
#include "analysis/convergence.h"
#include "analysis/error_curve.h"
#include "background_priority.h"
#include "light_vertex_view.h"
#include "renderer/film.h"
#include "renderer/progressive_renderer.h"

namespace pl {

// Which technique images the UI wants in its snapshots. The film keeps at
// full resolution only `large`, `fullResolution` and, with factor 1, the
// thumbnails; with factor > 1 every technique at thumbnail resolution (sums
// over factor x factor blocks). A technique that gains full resolution
// during a render accumulates there from then on, with its own sample count
// (TechniqueSnapshot::spp); one that loses it drops that buffer.
struct TechniqueImageRequest {
    Film::TechniqueImage kind = Film::TechniqueImage::Weighted;
    std::vector<Technique> thumbnails;      // these (s,t), reduced by `factor`
    int factor = 1;                         // a thumbnail pixel is the mean of factor x factor film pixels
    std::optional<Technique> large;         // one technique at full resolution
    std::vector<Technique> fullResolution;  // also accumulated at full resolution (not in the snapshots)
    bool operator==(const TechniqueImageRequest& o) const;
};
// The film's resolutions for `request` under `plan`'s slots.
TechniqueResolution techniqueResolution(const TechniqueImageRequest& request, const TechniquePlan& plan);

struct TechniqueSnapshot {
    Technique st;
    int slot = -1;
    Film::TechniqueImage kind = Film::TechniqueImage::Weighted;
    int factor = 1;    // the resolution the film kept it at: 1 full, else thumbnail blocks
    uint64_t spp = 0;  // the iterations `image` averages (fewer than the render's if it gained this resolution late)
    Image image;       // for `large` before its first full-resolution iteration: the thumbnail, each pixel repeated
};

enum class SessionState { NoScene, Rendering, Paused, Done, Failed };
const char* sessionStateName(SessionState s);

struct SessionStats {
    SessionState state = SessionState::NoScene;
    std::string error;        // SessionState::Failed: why
    uint64_t generation = 0;  // +1 at every restart (scene, settings, reset)
    uint64_t spp = 0;         // completed iterations = samples per pixel
    double seconds = 0;       // time spent in completed iterations
    uint64_t rays = 0;
    double samplesPerSecond = 0, raysPerSecond = 0;
    int width = 0, height = 0;
    SampleCounters total;                                            // NaN/Inf/negative samples dropped
    std::vector<std::pair<Technique, SampleCounters>> perTechnique;  // by slot
    size_t techniqueBytes = 0;                                       // memory of the technique buffers
    int targetSpp = 0;
    double targetSeconds = 0;
};

struct SessionSnapshot {
    SessionStats stats;
    std::shared_ptr<const Scene> scene;
    RenderSettings settings;
    std::shared_ptr<const TechniquePlan> plan;  // the plan the slots refer to
    Image image;                                // mean over spp iterations
    TechniqueImageRequest request;              // what the technique images below answer
    uint64_t techniqueSpp = 0;                  // spp when the technique images were taken
    std::vector<TechniqueSnapshot> thumbnails;  // of the requested techniques that are active
    std::optional<TechniqueSnapshot> large;
    uint64_t commands = 0;  // how many commands this snapshot reflects
    // Error against the reference (error_curve.h), when one is set.
    std::shared_ptr<const ReferenceImages> reference;
    std::string referenceNote;                                    // why no error is measured, or a caveat
    ErrorCurve errorCurve;                                        // the running configuration (this generation)
    std::shared_ptr<const std::vector<ErrorCurve>> errorHistory;  // earlier configurations, oldest first
    // Vertex merging (PPM, BPM, VCM) when asked for (requestLightVertices,
    // requestMergeQuery); null otherwise, for the other algorithms and before
    // the first iteration (the cloud).
    std::shared_ptr<const LightVertexCloud> lightVertices;  // the last finished iteration's store
    std::shared_ptr<const MergeQueryResult> merges;         // the store's answer to the merge query
};

class RenderSession {
public:
    // `background`: the render threads yield to the UI's (nice 19,
    // background_priority.h), so that its frames do not wait for them.
    explicit RenderSession(int threads = 0, bool background = false);
    ~RenderSession();
    RenderSession(const RenderSession&) = delete;
    RenderSession& operator=(const RenderSession&) = delete;

    // Restart with a new scene and settings. Throws std::invalid_argument for
    // settings the renderer would reject (a bad technique list); the session
    // then keeps what it had.
    void setScene(std::shared_ptr<const Scene> scene, const RenderSettings& settings);
    void setSettings(const RenderSettings& settings);
    void setPaused(bool paused);
    void reset();
    void setTarget(int spp, double seconds);  // 0 = no limit; rendering stops when one is reached
    void requestTechniqueImages(const TechniqueImageRequest& request);
    // Measure the error of every published image against this reference
    // (nullptr: stop). Starts a new set of curves, unless `keepHistory` (the
    // same reference for another max length); the running curve starts
    // again either way. Throws std::invalid_argument when its size differs
    // from the scene's image.
    void setReference(std::shared_ptr<const ReferenceImages> reference, bool keepHistory = false);
    // Forget the curves of earlier configurations (the running one goes on).
    void clearErrorHistory();
    // Replace the earlier configurations' curves (e.g. from a saved state);
    // applied after the commands given before it.
    void setErrorHistory(std::vector<ErrorCurve> curves);
    // Curves of this many earlier configurations are kept (the oldest goes first).
    static constexpr size_t kErrorHistory = 8;

    // Snapshots carry the mergeable light vertices of the last finished
    // iteration, at most `budget` of them (0: none), taken between iterations.
    void requestLightVertices(size_t budget);
    // Snapshots carry the answer of iteration q.sample's light vertex store
    // (the render's own after that iteration, else the same store traced
    // again) to radius queries at q.at; nullopt: none.
    void requestMergeQuery(std::optional<MergeQuery> q);

    std::shared_ptr<const SessionSnapshot> snapshot() const;
    // Blocks until the session is idle (target reached, paused, no scene or
    // failed) with every command applied and the technique images up to date.
    // Returns false on timeout.
    bool waitUntilIdle(double timeoutSeconds) const;

    // The last scene and settings commanded (rendering now or after the restart).
    std::shared_ptr<const Scene> scene() const;
    RenderSettings settings() const;
    // Replays sample `sample` of pixel (x, y) with the session's scene and
    // settings (the same numbers the render used for iteration `sample`).
    // Returns false when there is no scene or the pixel is outside the image.
    bool inspect(int x, int y, uint64_t sample, PathRecord& record) const;

    // Box filter: each output pixel is the mean of factor x factor input
    // pixels (partial blocks at the right/bottom edge average what they cover).
    static Image downsample(const Image& img, int factor);
    // Each pixel of `img` repeated factor x factor times, cut to width x height.
    static Image upsample(const Image& img, int factor, int width, int height);

private:
    void run();
    bool idleLocked() const;
    void publish(bool withTechniques);
    void cancelLocked();
    void archiveCurve(bool sceneChanged, bool clearFirst);
    void measureError(SessionSnapshot& snap, const std::shared_ptr<const ReferenceImages>& ref);
    void takeMergingViews(SessionSnapshot& snap, const SessionSnapshot& previous, size_t budget,
                          const std::optional<MergeQuery>& query);

    const int threads_;
    const bool background_;
    mutable std::mutex mutex_;
    std::condition_variable wake_;             // commands for the render thread
    mutable std::condition_variable changed_;  // a new snapshot was published
    // Commands (guarded by mutex_).
    bool quit_ = false, restart_ = false, resetRequested_ = false, paused_ = false, requestChanged_ = false;
    uint64_t commands_ = 0;  // +1 per command; snapshots say which they reflect
    std::shared_ptr<const Scene> pendingScene_;
    RenderSettings pendingSettings_;
    int targetSpp_ = 0;
    double targetSeconds_ = 0;
    TechniqueImageRequest request_;
    size_t lightVertexBudget_ = 0;
    std::optional<MergeQuery> mergeQuery_;
    std::shared_ptr<const ReferenceImages> reference_;
    bool referenceChanged_ = false, keepHistory_ = false, clearHistory_ = false;
    // Render-thread state; the pointers change only under mutex_.
    std::shared_ptr<const Scene> scene_;
    RenderSettings settings_;
    std::unique_ptr<ProgressiveRenderer> renderer_;
    // With `background`: observes renderer_'s arena. Declared after it, so
    // destroyed first; replaced together with it.
    std::unique_ptr<BackgroundPriority> priority_;
    std::shared_ptr<const TechniquePlan> plan_;
    uint64_t generation_ = 0;
    std::string error_;
    std::shared_ptr<const SessionSnapshot> snapshot_;
    // Render-thread only: the error curves.
    ErrorCurve curve_;
    std::shared_ptr<const std::vector<ErrorCurve>> history_ = std::make_shared<std::vector<ErrorCurve>>();
    std::shared_ptr<const std::vector<ErrorCurve>> restoredHistory_;  // setErrorHistory, for the next publish
    std::thread thread_;
};

}  // namespace pl
