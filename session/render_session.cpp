#include "render_session.h"
#include <chrono>
#include <stdexcept>
#include <tbb/parallel_for.h>
#include "renderer/sample_replay.h"

namespace pl {

bool TechniqueImageRequest::operator==(const TechniqueImageRequest& o) const {
    return kind == o.kind && thumbnails == o.thumbnails && factor == o.factor && large == o.large &&
           fullResolution == o.fullResolution;
}

TechniqueResolution techniqueResolution(const TechniqueImageRequest& request, const TechniquePlan& plan) {
    TechniqueResolution r;
    r.thumbnailFactor = std::max(1, request.factor);
    r.full.assign(size_t(plan.slotCount()), false);
    auto full = [&](const Technique& t) {
        if (const int slot = plan.slotOf(t); slot >= 0) r.full[size_t(slot)] = true;  // (s,t) or a merging cell
    };
    if (request.large) full(*request.large);
    for (const Technique& t : request.fullResolution) full(t);
    if (r.thumbnailFactor == 1)
        for (const Technique& t : request.thumbnails) full(t);
    return r;
}

const char* sessionStateName(SessionState s) {
    switch (s) {
    case SessionState::NoScene: return "no scene";
    case SessionState::Rendering: return "rendering";
    case SessionState::Paused: return "paused";
    case SessionState::Done: return "done";
    case SessionState::Failed: return "failed";
    }
    return "?";
}

RenderSession::RenderSession(int threads, bool background) : threads_(threads), background_(background) {
    snapshot_ = std::make_shared<SessionSnapshot>();
    thread_ = std::thread([this] { run(); });
}

RenderSession::~RenderSession() {
    {
        std::lock_guard lk(mutex_);
        quit_ = true;
        cancelLocked();
    }
    wake_.notify_all();
    thread_.join();
}

// The iteration in progress is abandoned (ProgressiveRenderer::cancel); the
// render thread then applies the command. ProgressiveRenderer clears its
// cancel flag when an iteration starts, so a cancel that races with the start
// is repeated by snapshot() (called by the UI every frame) until applied.
void RenderSession::cancelLocked() {
    if (renderer_) renderer_->cancel();
}

void RenderSession::setScene(std::shared_ptr<const Scene> scene, const RenderSettings& settings) {
    if (!scene) throw std::invalid_argument("no scene");
    (void)techniqueMask(settings);  // throws std::invalid_argument on a bad technique list
    {
        std::lock_guard lk(mutex_);
        pendingScene_ = std::move(scene);
        pendingSettings_ = settings;
        restart_ = true;
        cancelLocked();
        ++commands_;
    }
    wake_.notify_all();
}

void RenderSession::setSettings(const RenderSettings& settings) {
    (void)techniqueMask(settings);
    {
        std::lock_guard lk(mutex_);
        if (!pendingScene_) pendingScene_ = scene_;
        if (!pendingScene_) throw std::invalid_argument("no scene");
        pendingSettings_ = settings;
        restart_ = true;
        cancelLocked();
        ++commands_;
    }
    wake_.notify_all();
}

void RenderSession::setPaused(bool paused) {
    {
        std::lock_guard lk(mutex_);
        paused_ = paused;  // the iteration in progress completes (a cancel would lose its samples)
        ++commands_;
    }
    wake_.notify_all();
}

void RenderSession::reset() {
    {
        std::lock_guard lk(mutex_);
        resetRequested_ = true;
        ++commands_;
        cancelLocked();
    }
    wake_.notify_all();
}

void RenderSession::setTarget(int spp, double seconds) {
    {
        std::lock_guard lk(mutex_);
        targetSpp_ = std::max(0, spp);
        targetSeconds_ = std::max(0.0, seconds);
        ++commands_;
    }
    wake_.notify_all();
}

void RenderSession::requestTechniqueImages(const TechniqueImageRequest& request) {
    {
        std::lock_guard lk(mutex_);
        if (request == request_) return;
        request_ = request;
        request_.factor = std::max(1, request_.factor);
        requestChanged_ = true;
        ++commands_;
    }
    wake_.notify_all();
}

void RenderSession::setReference(std::shared_ptr<const ReferenceImages> reference, bool keepHistory) {
    {
        std::lock_guard lk(mutex_);
        const Scene* scene = pendingScene_ ? pendingScene_.get() : scene_.get();
        if (reference && scene &&
            (reference->image.width != scene->camera.width() || reference->image.height != scene->camera.height()))
            throw std::invalid_argument(
                reference->source + ": the reference is " + std::to_string(reference->image.width) + "x" +
                std::to_string(reference->image.height) + " but the render is " +
                std::to_string(scene->camera.width()) + "x" + std::to_string(scene->camera.height()));
        reference_ = std::move(reference);
        keepHistory_ =
            referenceChanged_ ? keepHistory_ && keepHistory : keepHistory;  // two changes in a row: both must keep
        referenceChanged_ = true;
        ++commands_;
    }
    wake_.notify_all();
}

void RenderSession::clearErrorHistory() {
    {
        std::lock_guard lk(mutex_);
        clearHistory_ = true;
        ++commands_;
    }
    wake_.notify_all();
}

void RenderSession::setErrorHistory(std::vector<ErrorCurve> curves) {
    {
        std::lock_guard lk(mutex_);
        restoredHistory_ = std::make_shared<std::vector<ErrorCurve>>(std::move(curves));
        ++commands_;
    }
    wake_.notify_all();
}

void RenderSession::requestLightVertices(size_t budget) {
    {
        std::lock_guard lk(mutex_);
        if (budget == lightVertexBudget_) return;
        lightVertexBudget_ = budget;
        ++commands_;
    }
    wake_.notify_all();
}

void RenderSession::requestMergeQuery(std::optional<MergeQuery> q) {
    {
        std::lock_guard lk(mutex_);
        if (q == mergeQuery_) return;
        mergeQuery_ = std::move(q);
        ++commands_;
    }
    wake_.notify_all();
}

std::shared_ptr<const SessionSnapshot> RenderSession::snapshot() const {
    std::lock_guard lk(mutex_);
    if ((restart_ || resetRequested_ || quit_) && renderer_) renderer_->cancel();
    return snapshot_;
}

// The pending scene and settings are the last ones commanded: what the render
// thread renders now or is about to (while it rebuilds, scene_ still lags).
std::shared_ptr<const Scene> RenderSession::scene() const {
    std::lock_guard lk(mutex_);
    return pendingScene_;
}

RenderSettings RenderSession::settings() const {
    std::lock_guard lk(mutex_);
    return pendingSettings_;
}

bool RenderSession::idleLocked() const {
    if (!renderer_) return true;
    if (paused_) return true;
    const Film& f = renderer_->film();
    if (targetSpp_ > 0 && f.iterations() >= uint64_t(targetSpp_)) return true;
    if (targetSeconds_ > 0 && renderer_->seconds() >= targetSeconds_) return true;
    return false;
}

bool RenderSession::waitUntilIdle(double timeoutSeconds) const {
    std::unique_lock lk(mutex_);
    auto done = [&] {
        if (restart_ || resetRequested_ || requestChanged_ || snapshot_->commands != commands_) return false;
        SessionState s = snapshot_->stats.state;
        if (s == SessionState::Rendering) return false;
        if (renderer_ && snapshot_->techniqueSpp != snapshot_->stats.spp) return false;
        return snapshot_->stats.generation == generation_;
    };
    return changed_.wait_for(lk, std::chrono::duration<double>(timeoutSeconds), done);
}

bool RenderSession::inspect(int x, int y, uint64_t sample, PathRecord& record) const {
    std::shared_ptr<const Scene> scene;
    RenderSettings settings;
    {
        std::lock_guard lk(mutex_);
        scene = pendingScene_;
        settings = pendingSettings_;
    }
    if (!scene || x < 0 || y < 0 || x >= scene->camera.width() || y >= scene->camera.height()) return false;
    SampleReplay replay(*scene, settings);  // PPM, BPM, VCM: the sample's iteration of light vertices too
    replay.record(x, y, sample, record);
    return true;
}

Image RenderSession::downsample(const Image& img, int factor) {
    if (factor <= 1) return img;
    const int w = (img.width + factor - 1) / factor, h = (img.height + factor - 1) / factor;
    Image out(w, h);
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            Rgb sum(0.f);
            int n = 0;
            for (int j = y * factor; j < std::min(img.height, (y + 1) * factor); ++j)
                for (int i = x * factor; i < std::min(img.width, (x + 1) * factor); ++i, ++n) sum += img.at(i, j);
            out.set(x, y, sum / float(n));
        }
    return out;
}

Image RenderSession::upsample(const Image& img, int factor, int width, int height) {
    Image out(width, height);
    for (int y = 0; y < height; ++y)
        for (int x = 0; x < width; ++x)
            out.set(x, y, img.at(std::min(img.width - 1, x / factor), std::min(img.height - 1, y / factor)));
    return out;
}

// Called on the render thread with the mutex NOT held: only the render thread
// touches the film, so the copies need no lock; the swap of the pointer does.
void RenderSession::publish(bool withTechniques) {
    auto snap = std::make_shared<SessionSnapshot>();
    TechniqueImageRequest request;
    std::shared_ptr<const SessionSnapshot> previous;
    std::shared_ptr<const ReferenceImages> reference;
    size_t budget = 0;
    std::optional<MergeQuery> query;
    {
        std::lock_guard lk(mutex_);
        reference = reference_;
        // A restart or reset still to come archives the running curve first
        // (run()): the curves' commands wait for the publish after it.
        if (!restart_ && !resetRequested_) {
            if ((referenceChanged_ && !keepHistory_) ||
                clearHistory_)  // a new reference: the old curves measured something else
                history_ = std::make_shared<std::vector<ErrorCurve>>();
            if (referenceChanged_) curve_ = {};  // its points so far were against the old reference
            referenceChanged_ = keepHistory_ = clearHistory_ = false;
            if (restoredHistory_) history_ = std::move(restoredHistory_);
        }
        request = request_;
        requestChanged_ = false;
        budget = lightVertexBudget_;
        query = mergeQuery_;
        snap->commands = commands_;
        previous = snapshot_;
        snap->stats.generation = generation_;
        snap->stats.error = error_;
        snap->stats.targetSpp = targetSpp_;
        snap->stats.targetSeconds = targetSeconds_;
        snap->stats.state = !error_.empty() ? SessionState::Failed
                            : !renderer_    ? SessionState::NoScene
                            : paused_       ? SessionState::Paused
                            : idleLocked()  ? SessionState::Done
                                            : SessionState::Rendering;
    }
    snap->scene = scene_;
    snap->settings = settings_;
    snap->plan = plan_;
    if (renderer_) {
        renderer_->setTechniqueResolution(techniqueResolution(request, *plan_));  // between iterations
        const Film& film = renderer_->film();
        SessionStats& st = snap->stats;
        st.spp = film.iterations();
        st.seconds = renderer_->seconds();
        st.rays = renderer_->rays();
        st.width = film.width();
        st.height = film.height();
        if (st.seconds > 0) {
            st.samplesPerSecond = double(st.spp) * st.width * st.height / st.seconds;
            st.raysPerSecond = double(st.rays) / st.seconds;
        }
        st.total = film.counters(-1);
        for (int slot = 0; slot < plan_->slotCount(); ++slot)
            st.perTechnique.push_back({plan_->slotTechnique(slot), film.counters(slot)});
        st.techniqueBytes = film.techniqueBytes();
        snap->image = film.image();
        bool sameGeneration = previous->stats.generation == st.generation;
        if (withTechniques || !sameGeneration) {
            snap->request = request;
            snap->techniqueSpp = st.spp;
            auto take = [&](const Technique& t, int factor) -> std::optional<TechniqueSnapshot> {
                if (plan_->slotOf(t) < 0) return std::nullopt;  // not active (or no such merging cell)
                TechniqueSnapshot ts;
                ts.st = t;
                ts.slot = plan_->slotOf(t);
                ts.kind = request.kind;
                ts.factor = factor;
                ts.spp = film.techniqueIterations(ts.slot, factor);
                ts.image = film.techniqueImage(ts.slot, request.kind, factor);
                if (factor == 1 && ts.spp == 0 && request.factor > 1) {  // not yet at full resolution
                    ts.factor = request.factor;
                    ts.spp = film.techniqueIterations(ts.slot, ts.factor);
                    ts.image = upsample(film.techniqueImage(ts.slot, request.kind, ts.factor), ts.factor, film.width(),
                                        film.height());
                }
                return ts;
            };
            // Each thumbnail reads its technique's whole buffer: in parallel.
            std::vector<std::optional<TechniqueSnapshot>> taken(request.thumbnails.size());
            tbb::parallel_for(size_t(0), taken.size(),
                              [&](size_t i) { taken[i] = take(request.thumbnails[i], request.factor); });
            for (auto& ts : taken)
                if (ts) snap->thumbnails.push_back(std::move(*ts));
            if (request.large) snap->large = take(*request.large, 1);
        } else {  // keep the previous technique images (taken at techniqueSpp)
            snap->request = previous->request;
            snap->techniqueSpp = previous->techniqueSpp;
            snap->thumbnails = previous->thumbnails;
            snap->large = previous->large;
        }
        measureError(*snap, reference);
        takeMergingViews(*snap, *previous, budget, query);
    }
    snap->errorHistory = history_;
    {
        std::lock_guard lk(mutex_);
        snapshot_ = std::move(snap);
    }
    changed_.notify_all();
}

// Render thread, between iterations: the store holds the light subpaths of
// iteration spp - 1 (prepare() replaced it when that iteration began; a
// cancelled one is followed by a reset, spp = 0). What the previous snapshot
// took from the same store is carried along.
void RenderSession::takeMergingViews(SessionSnapshot& snap, const SessionSnapshot& previous, size_t budget,
                                     const std::optional<MergeQuery>& query) {
    const VertexMerging* m = renderer_->merging();
    if (!m) return;
    const uint64_t spp = snap.stats.spp, generation = snap.stats.generation;
    if (budget > 0 && spp > 0) {
        const auto& old = previous.lightVertices;
        if (old && old->generation == generation && old->iteration == spp - 1 && old->budget == budget) {
            snap.lightVertices = old;
        } else {
            auto cloud =
                std::make_shared<LightVertexCloud>(takeLightVertexCloud(m->store(), spp - 1, m->radius(), budget));
            cloud->generation = generation;
            snap.lightVertices = std::move(cloud);
        }
    }
    if (!query) return;
    if (previous.merges && previous.merges->generation == generation && previous.merges->query == *query) {
        snap.merges = previous.merges;
        return;
    }
    std::shared_ptr<MergeQueryResult> result;
    if (spp > 0 && query->sample == spp - 1) {
        result = std::make_shared<MergeQueryResult>(answerMergeQuery(m->store(), m->radius(), *query));
        result->live = true;
    } else {  // another iteration: its light subpaths traced again (the same numbers, keyed by sample)
        VertexMerging replay(*scene_, settings_, renderer_->integrator().plan(),
                             double(scene_->camera.width()) * scene_->camera.height());
        replay.prepare(query->sample, renderer_->arena());
        result = std::make_shared<MergeQueryResult>(answerMergeQuery(replay.store(), replay.radius(), *query));
    }
    result->generation = generation;
    snap.merges = std::move(result);
}

// Error of the published image (the one the user sees) at the checkpoints of
// error_curve.h, and at the last iteration before the render stops.
void RenderSession::measureError(SessionSnapshot& snap, const std::shared_ptr<const ReferenceImages>& ref) {
    snap.reference = ref;
    if (!ref) return;
    const SessionStats& st = snap.stats;
    if (ref->image.width != st.width || ref->image.height != st.height) {
        snap.referenceNote = "the reference is " + std::to_string(ref->image.width) + "x" +
                             std::to_string(ref->image.height) + ", the render " + std::to_string(st.width) + "x" +
                             std::to_string(st.height) + ": no error measured";
        return;
    }
    if (ref->maxLength > 0 && ref->maxLength != snap.settings.maxLength)
        snap.referenceNote = "the reference has lengths k <= " + std::to_string(ref->maxLength) +
                             ", the render k <= " + std::to_string(snap.settings.maxLength) +
                             ": the error levels off at their difference";
    if (curve_.generation != st.generation || curve_.label.empty()) {
        curve_ = {};
        curve_.label = configurationLabel(snap.settings);
        curve_.settings = snap.settings;
        curve_.generation = st.generation;
    }
    const bool stopping = st.state != SessionState::Rendering && st.spp > 0 &&
                          (curve_.points.empty() || curve_.points.back().spp != st.spp);
    if (curve_.due(st.seconds, st.spp) || stopping)
        curve_.points.push_back({st.seconds, st.spp, errorMetrics(snap.image, ref->image)});
    snap.errorCurve = curve_;
}

// At a restart: the running configuration's curve joins the earlier ones
// (a new scene starts afresh: its errors are not comparable). `clearFirst`:
// "clear earlier curves" was asked for before the restart.
void RenderSession::archiveCurve(bool sceneChanged, bool clearFirst) {
    auto h =
        std::make_shared<std::vector<ErrorCurve>>(sceneChanged || clearFirst ? std::vector<ErrorCurve>{} : *history_);
    if (!sceneChanged && curve_.points.size() >= 2) h->push_back(curve_);
    if (h->size() > kErrorHistory) h->erase(h->begin(), h->begin() + std::ptrdiff_t(h->size() - kErrorHistory));
    history_ = std::move(h);
    curve_ = {};
}

void RenderSession::run() {
    // Background: this thread and the render's workers yield to the UI.
    if (background_) BackgroundPriority::setForThisThread(true);
    using Clock = std::chrono::steady_clock;
    auto lastTechniques = Clock::now();
    std::unique_lock lk(mutex_);
    while (!quit_) {
        if (restart_) {
            restart_ = false;
            resetRequested_ = false;
            ++generation_;  // now: waitUntilIdle() waits while the new renderer is built unlocked
            auto scene = pendingScene_;
            RenderSettings settings = pendingSettings_;
            auto old = std::move(renderer_);
            auto oldPriority = std::move(priority_);
            const bool sceneChanged = scene != scene_, clear = clearHistory_;
            clearHistory_ = false;
            lk.unlock();
            archiveCurve(sceneChanged, clear);
            oldPriority.reset();  // stops observing the old arena before it goes
            old.reset();          // free the old technique buffers before allocating new ones
            std::unique_ptr<ProgressiveRenderer> r;
            std::unique_ptr<BackgroundPriority> priority;
            std::string error;
            try {
                r = std::make_unique<ProgressiveRenderer>(*scene, settings, true, threads_);
                if (background_) priority = std::make_unique<BackgroundPriority>(r->arena());
            } catch (const std::exception& e) {
                error = e.what();
            }
            lk.lock();
            scene_ = scene;
            settings_ = settings;
            renderer_ = std::move(r);
            priority_ = std::move(priority);
            plan_ = renderer_ ? std::make_shared<TechniquePlan>(renderer_->integrator().plan()) : nullptr;
            error_ = error;
            lk.unlock();
            publish(true);
            lastTechniques = Clock::now();
            lk.lock();
            continue;
        }
        if (resetRequested_) {
            resetRequested_ = false;
            if (renderer_) renderer_->reset();
            ++generation_;
            const bool clear = clearHistory_;
            clearHistory_ = false;
            lk.unlock();
            archiveCurve(false, clear);
            publish(true);
            lk.lock();
            continue;
        }
        if (idleLocked()) {
            // Idle: answer new technique requests, and make sure the last
            // snapshot has technique images of the final state.
            bool stale = requestChanged_ || (renderer_ && snapshot_->techniqueSpp != renderer_->film().iterations()) ||
                         snapshot_->stats.state == SessionState::Rendering || snapshot_->commands != commands_;
            if (stale) {
                lk.unlock();
                publish(true);
                lk.lock();
                continue;
            }
            wake_.wait(lk);
            continue;
        }
        ProgressiveRenderer* r = renderer_.get();
        lk.unlock();
        const uint64_t before = r->film().iterations();
        r->renderIteration();
        const bool completed = r->film().iterations() > before;
        lk.lock();
        if (!completed) {  // cancelled: the partial iteration is in the film's current buffer
            if (!restart_) resetRequested_ = true;
            continue;
        }
        if (restart_ || resetRequested_) continue;
        lk.unlock();
        // Technique images cost a pass over every requested buffer: at most twice a second.
        bool techniques = Clock::now() - lastTechniques > std::chrono::milliseconds(500);
        publish(techniques);
        if (techniques) lastTechniques = Clock::now();
        lk.lock();
    }
}

}  // namespace pl
