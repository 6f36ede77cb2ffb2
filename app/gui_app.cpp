#include "gui_app.h"
#include <imgui.h>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <functional>
#include "analysis/pixel_samples.h"
#include "analysis/reference_file.h"
#include "gui_pixel_window.h"
#include "gui_layout.h"
#include "scenes/scene_library.h"
#include "viz/error_plot.h"
#include "viz/inspector_table.h"
#include "viz/legend.h"

namespace pl::app {

const char* panelName(Panel p) {
    switch (p) {
    case Panel::Render: return "render";
    case Panel::Scene: return "scene";
    case Panel::Grid: return "grid";
    case Panel::Inspector: return "inspector";
    case Panel::Error: return "error";
    }
    return "?";
}

bool parsePanel(const std::string& name, Panel& out) {
    for (Panel p : {Panel::Render, Panel::Scene, Panel::Grid, Panel::Inspector, Panel::Error})
        if (name == panelName(p)) {
            out = p;
            return true;
        }
    return false;
}

std::string maskToString(const TechniqueMask& mask, int K) {
    std::string off, on;
    int nOff = 0, nOn = 0;
    auto add = [&](const std::string& item, bool enabled) {
        (enabled ? on : off) += (enabled ? "," : ",-") + item;
        ++(enabled ? nOn : nOff);
    };
    for (int k = 1; k <= K; ++k)
        for (int s = 0; s <= k + 1; ++s)
            add("s" + std::to_string(s) + "t" + std::to_string(k + 1 - s), mask.enabled(s, k + 1 - s));
    for (int k = 2; k <= K; ++k) add("m" + std::to_string(k), mask.mergeEnabled(k));  // the merging cells
    if (nOff == 0) return "all";
    if (nOn == 0) return "none";
    return nOff <= nOn ? "all" + off : "none" + on;
}

namespace {
// Whether two technique lists select the same techniques (false when one does not parse).
bool sameTechniques(const std::string& a, const std::string& b, int K) {
    try {
        return maskToString(TechniqueMask::parse(a, K), K) == maskToString(TechniqueMask::parse(b, K), K);
    } catch (const std::exception&) {
        return false;
    }
}
}  // namespace

GuiApp::GuiApp(const GuiState& state, int threads, bool background)
    : session_(std::make_unique<RenderSession>(threads, background)),
      pixelWindow_(std::make_unique<PixelWindow>(threads)),
      canvas_(std::make_unique<viz::Canvas>()) {
    st_.scene.clear();
    std::string err = applyState(state);
    if (!err.empty()) throw std::runtime_error(err);
    sceneField_ = st_.scene;
    if (!statusError_) status("scene " + st_.scene + ": " + (scene_ ? scene_->description : ""));
}

GuiApp::~GuiApp() {
    pixelWindow_.reset();
    session_.reset();
}

void GuiApp::status(const std::string& message, bool error) {
    status_ = message;
    statusError_ = error;
}

std::optional<std::string> GuiApp::takeWindowExport() {
    auto e = windowExport_;
    windowExport_.reset();
    return e;
}

std::shared_ptr<const Scene> GuiApp::readScene(const std::string& name, int width, int height,
                                               const std::string& camera) {
    std::vector<std::string> warnings;
    auto scene = std::make_shared<const Scene>(scenes::loadScene(name, {width, height, camera, &warnings}));
    for (const std::string& w : warnings) status("warning: " + w, true);
    return scene;
}

bool GuiApp::loadScene(const std::string& name, int width, int height) {
    try {
        const std::string camera = name == st_.scene ? st_.camera : "";
        status("");
        auto scene = readScene(name, width, height, camera);
        st_.camera = camera;
        session_->setScene(scene, st_.settings);
        if (!st_.reference.empty()) {  // a reference belongs to its scene
            session_->setReference(nullptr);
            st_.reference.clear();
        }
        scene_ = scene;
        st_.scene = name;
        st_.width = width;
        st_.height = height;
        sceneView_.setScene(scene_);
        orbit_ = viz::defaultOrbit(*scene_);
        record_.reset();
        steps_.clear();
        st_.sample = 0;  // a sample index means nothing in another scene
        st_.step = -1;
        if (st_.pixel && (st_.pixel->x >= scene_->camera.width() || st_.pixel->y >= scene_->camera.height()))
            st_.pixel.reset();
        if (!statusError_) status("scene " + name + (showDescription_ ? ": " + scene_->description : ""));
        return true;
    } catch (const std::exception& e) {
        status(e.what(), true);
        return false;
    }
}

std::string GuiApp::applyState(const GuiState& s) {
    try {
        (void)techniqueMask(s.settings);
    } catch (const std::exception& e) {
        return std::string("techniques: ") + e.what();
    }
    std::shared_ptr<const Scene> scene = scene_;
    if (!scene_ || s.scene != st_.scene || s.width != st_.width || s.height != st_.height || s.camera != st_.camera) {
        try {
            scene = readScene(s.scene, s.width, s.height, s.camera);
        } catch (const std::exception& e) {
            return e.what();
        }
    }
    std::shared_ptr<const ReferenceImages> reference;
    try {
        reference = makeReference(s.reference, *scene, s.scene, s.settings.maxLength);
    } catch (const std::exception& e) {
        return std::string("reference: ") + e.what();
    }
    st_ = s;
    scene_ = scene;
    session_->setPaused(true);  // paused while the state applies: no iteration without its target or reference
    session_->setTarget(st_.targetSpp, st_.targetSeconds);
    session_->setScene(scene_, st_.settings);
    session_->setReference(reference);
    referenceField_ = st_.reference;
    session_->setPaused(st_.paused);
    sceneView_.setScene(scene_);
    orbit_ = st_.orbit ? *st_.orbit : viz::defaultOrbit(*scene_);
    if (st_.pixel && (st_.pixel->x < 0 || st_.pixel->y < 0 || st_.pixel->x >= scene_->camera.width() ||
                      st_.pixel->y >= scene_->camera.height()))
        st_.pixel.reset();
    session_->setErrorHistory(st_.errorCurves);
    techniquesField_ = st_.settings.techniques;
    pathsField_ = st_.settings.paths;
    sceneField_ = st_.scene;
    record_.reset();
    recordSample_ = ~0ull;
    toneMapDirty_ = true;
    applyLayout_ = true;
    lastDisplay_ = {0.f, 0.f};  // followDisplay fits the layout to the display it opens on
    return "";
}

GuiState GuiApp::state() const {
    GuiState s = st_;
    s.orbit = orbit_;
    // The curves on the error plot: the earlier ones and the running one.
    s.errorCurves.clear();
    if (snap_ && snap_->errorHistory) s.errorCurves = *snap_->errorHistory;
    if (snap_ && snap_->errorCurve.points.size() >= 2) s.errorCurves.push_back(snap_->errorCurve);
    if (s.errorCurves.size() > RenderSession::kErrorHistory)
        s.errorCurves.erase(s.errorCurves.begin(), s.errorCurves.end() - std::ptrdiff_t(RenderSession::kErrorHistory));
    return s;
}

void GuiApp::followDisplay() {
    const ImVec2 d = ImGui::GetIO().DisplaySize;
    const glm::vec2 display{d.x, d.y};
    if (display == lastDisplay_) return;
    // A layout made for another display is scaled to this one, then kept on screen.
    fitLayout(st_.layout, lastDisplay_.x > 0 ? lastDisplay_ : st_.layoutDisplay, display);
    st_.layoutDisplay = display;
    lastDisplay_ = display;
    applyLayout_ = true;
}

// Headless panels (no Dear ImGui context) keep their fixed sizes.
static float windowUiScale() {
    return ImGui::GetCurrentContext() && ImGui::GetFontSize() > 0.f ? ImGui::GetFontSize() / 15.f : 0.f;
}

float GuiApp::panelTextScale() const {
    const float ui = windowUiScale();
    return ui > 0.f ? 1.6f * ui : 2.f;
}

std::string GuiApp::loadStateFile(const std::string& path) {
    try {
        GuiState s = loadState(path);
        std::string err = applyState(s);
        if (!err.empty()) {
            status(path + ": " + err + " (state kept)", true);
            return err;
        }
        status("loaded state " + path);
        return "";
    } catch (const std::exception& e) {
        status(std::string(e.what()) + " (state kept)", true);
        return e.what();
    }
}

std::string GuiApp::saveStateFile(const std::string& path) {
    try {
        saveState(path, state());
        status("saved state " + path);
        return "";
    } catch (const std::exception& e) {
        status(e.what(), true);
        return e.what();
    }
}

void GuiApp::applySettings(const RenderSettings& s) {
    try {
        // The closed form depends on K: a new one, after the restart, keeping the earlier curves.
        std::shared_ptr<const ReferenceImages> ref;
        if (st_.reference == "analytic" && s.maxLength != st_.settings.maxLength)
            ref = makeReference("analytic", *scene_, st_.scene, s.maxLength);
        session_->setSettings(s);
        if (ref) session_->setReference(ref, true);
        if (st_.paused) {  // a new setting with 0 spp would stay black: render it
            st_.paused = false;
            session_->setPaused(false);
            status("setting changed while paused: rendering resumed (the previous image stays until new samples)");
        }
        st_.settings = s;
        if (!sameTechniques(techniquesField_, s.techniques, s.maxLength))
            techniquesField_ = s.techniques;  // changed elsewhere (the grid): show the new list
        pathsField_ = s.paths;
        record_.reset();
        recordSample_ = ~0ull;
    } catch (const std::exception& e) {
        status(std::string("settings rejected: ") + e.what(), true);
    }
}

std::shared_ptr<const ReferenceImages> GuiApp::makeReference(const std::string& spec, const Scene& scene,
                                                             const std::string& sceneName, int maxLength) {
    if (spec.empty()) return nullptr;
    std::string warning;
    auto ref =
        std::make_shared<const ReferenceImages>(loadReferenceFor(spec, scene, sceneName, maxLength, false, &warning));
    if (!warning.empty()) status("warning: " + warning, true);
    return ref;
}

std::string GuiApp::loadReference(const std::string& spec) {
    try {
        const std::string before = status_;
        const bool beforeError = statusError_;
        status("");
        std::shared_ptr<const ReferenceImages> ref;
        try {
            ref = makeReference(spec, *scene_, st_.scene, st_.settings.maxLength);
        } catch (...) {
            status(before, beforeError);
            throw;
        }
        session_->setReference(ref);
        if (ref && (st_.reference.empty() || !st_.layout.count("Error vs time") || !st_.layout["Error vs time"].open))
            placeErrorWindow_ = true;
        st_.reference = spec;
        referenceField_ = spec;
        if (!statusError_ || !ref) status(ref ? "reference: " + ref->source : "no reference");
        return "";
    } catch (const std::exception& e) {
        status(std::string(e.what()) + " (reference kept)", true);
        return e.what();
    }
}

TechniquePlan GuiApp::uiPlan() const {
    TechniquePlan plan(*scene_, st_.settings.maxLength, techniqueMask(st_.settings));
    if (usesMerging(st_.settings.algorithm)) plan.addMergeCells();
    return plan;
}

void GuiApp::setTechniques(const TechniqueMask& mask) {
    RenderSettings s = st_.settings;
    s.techniques = maskToString(mask, s.maxLength);
    applySettings(s);
}

// Toggles a set of techniques at once (viz::headerToggle: all off if any is on, else all on).
void GuiApp::toggleTechniques(const std::vector<Technique>& list) {
    setTechniques(
        viz::headerToggle(TechniqueMask::parse(st_.settings.techniques, st_.settings.maxLength), uiPlan(), list));
}

std::string GuiApp::toggleDescription(const std::vector<Technique>& list) const {
    return viz::headerToggleText(TechniqueMask::parse(st_.settings.techniques, st_.settings.maxLength), uiPlan(), list);
}

void GuiApp::selectPixel(glm::ivec2 p) {
    if (!scene_ || p.x < 0 || p.y < 0 || p.x >= scene_->camera.width() || p.y >= scene_->camera.height()) return;
    st_.pixel = p;
    st_.step = -1;
}

// The first sample after the current one where technique (s,t) contributes
// (w f/p != 0) to the inspected pixel: for t <= 1 a splat that lands in it,
// from whichever pixel's sample (the inspector then shows that sample).
void GuiApp::findSample(const Technique& want) {
    if (!st_.pixel) {
        status("click a pixel in the render view first", true);
        return;
    }
    auto scene = session_->scene();
    if (!scene) return;
    const glm::ivec2 p = *st_.pixel;
    const int tries = want.t >= 2 ? 100000 : 4096;
    const auto hit = findContribution(*scene, session_->settings(), p.x, p.y, want, st_.sample + 1, tries, 0.5);
    if (!hit) {
        status("no sample after " + std::to_string(st_.sample) + " where " + techniqueName(want) +
                   " contributes to pixel " + std::to_string(p.x) + "," + std::to_string(p.y) + " (searched 0.5 s)",
               true);
        return;
    }
    st_.pixel = glm::ivec2(hit->sourceX, hit->sourceY);
    st_.sample = hit->sample;
    st_.step = -1;
    status("sample " + std::to_string(hit->sample) + " of pixel " + std::to_string(hit->sourceX) + "," +
           std::to_string(hit->sourceY) + ": " + techniqueName(want) + " lands in " + std::to_string(p.x) + "," +
           std::to_string(p.y));
}

int GuiApp::thumbnailFactor() const {
    if (!scene_) return 1;
    int m = std::max(scene_->camera.width(), scene_->camera.height());
    const float ui = windowUiScale();
    const int size = std::max(8, int(std::lround(float(thumbnailSize_) * (ui > 0.f ? ui : 1.f))));
    return std::max(1, (m + size - 1) / size);
}

void GuiApp::requestTechniqueImages() {
    if (!scene_) return;
    TechniqueImageRequest req;
    req.kind = st_.gridKind;
    req.factor = thumbnailFactor();
    TechniquePlan plan = uiPlan();
    for (const TechniqueInfo& i : plan.all())
        if (i.possible && i.enabled) req.thumbnails.push_back(i.st);
    for (int k = 2; k <= plan.maxLength(); ++k)
        if (plan.mergeSlot(k) >= 0) req.thumbnails.push_back(Technique::mergeCell(k));
    req.large = st_.largeTechnique;
    session_->requestTechniqueImages(req);
}

void GuiApp::update(bool spreadOverFrames) {
    requestTechniqueImages();
    snap_ = session_->snapshot();
    const SessionSnapshot& s = *snap_;
    bool imageShown = false;
    // A restart without samples yet keeps the last image on screen (a black view looks like a crash).
    showingPrevious_ = s.stats.spp == 0 && shownSpp_ != ~0ull && shownSpp_ > 0 &&
                       s.image.width == renderView_.imageWidth() && s.image.height == renderView_.imageHeight() &&
                       s.stats.state != SessionState::Failed;
    if (!showingPrevious_ && (toneMapDirty_ || s.stats.generation != shownGeneration_ || s.stats.spp != shownSpp_)) {
        renderView_.update(s.image, st_.toneMap);
        ++imageVersion_;
        shownGeneration_ = s.stats.generation;
        shownSpp_ = s.stats.spp;
        imageShown = true;
    }
    // Technique images change only when the session took new ones (techniqueSpp,
    // request, restart); other snapshots carry the previous ones along. A new
    // image and new thumbnails in the same snapshot are shown one frame apart
    // (software OpenGL: each costs a good part of a frame), a new tone map at once.
    // At most one frame in a row: fast iterations bring a new image every frame.
    const bool deferred = spreadOverFrames && imageShown && !toneMapDirty_ && !deferredLast_;
    deferredLast_ = false;
    const bool techniquesChanged = toneMapDirty_ || s.techniqueSpp != shownTechniqueSpp_ ||
                                   s.stats.generation != shownTechniqueGeneration_ || !(s.request == shownRequest_);
    if (deferred && techniquesChanged) deferredLast_ = true;
    if (!deferred && techniquesChanged) {
        grid_.update(s.thumbnails, st_.toneMap);
        if (s.large) {
            if (s.large->kind == Film::TechniqueImage::Weight)
                largeView_.show(viz::weightColours(s.large->image));
            else
                largeView_.update(s.large->image, st_.toneMap);
        }
        ++techniqueVersion_;
        shownTechniqueSpp_ = s.techniqueSpp;
        shownThumbnailSpp_ = s.thumbnails.empty() ? s.techniqueSpp : s.thumbnails.front().spp;
        shownTechniqueGeneration_ = s.stats.generation;
        shownRequest_ = s.request;
    }
    toneMapDirty_ = false;
    // The inspected sample, replayed with the session's scene and settings.
    if (st_.pixel &&
        (*st_.pixel != recordPixel_ || st_.sample != recordSample_ || s.stats.generation != recordGeneration_)) {
        PathRecord rec;
        if (session_->inspect(st_.pixel->x, st_.pixel->y, st_.sample, rec)) {
            record_ = std::move(rec);
            steps_ = viz::pathSteps(*record_);
            if (st_.step >= int(steps_.size())) st_.step = -1;
        } else {
            record_.reset();
            steps_.clear();
        }
        recordPixel_ = *st_.pixel;
        recordSample_ = st_.sample;
        recordGeneration_ = s.stats.generation;
    }
    if (!st_.pixel) {
        record_.reset();
        steps_.clear();
        recordPixel_ = {-1, -1};
    }
    requestMergingViews(s);
}

void GuiApp::drawSceneInto(viz::Canvas& c, const viz::Rect& area, int fbHeight, bool labels) {
    viz::PathReveal reveal;
    viz::PathOverlay overlay;
    if (record_) {
        reveal = viz::revealSteps(*record_, steps_, st_.step);
        overlay.record = &*record_;
        overlay.reveal = &reveal;
    }
    overlay.highlight = hovered_;
    overlay.labels = labels;
    if (record_) overlay.lobe = lobePicker_.overlay();
    mergeOverlay_.labels = labels;
    if (mergeOverlay_.merges) overlay.merge = &mergeOverlay_;
    viz::SceneViewOptions opt;
    opt.cutaway = st_.cutaway;
    projected_ = sceneView_.draw(c, area, fbHeight, orbit_, opt, overlay);
}

namespace {
std::string mega(double v) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.3f M", v * 1e-6);
    return buf;
}
std::vector<std::string> renderInfo(const SessionSnapshot& s, const std::string& scene) {
    const SessionStats& st = s.stats;
    char line[256];
    std::snprintf(line, sizeof line, "%s  %s %s  k<=%d%s%s", scene.c_str(), algorithmName(s.settings.algorithm),
                  heuristicName(s.settings.heuristic), s.settings.maxLength, s.settings.russianRoulette ? "  RR" : "",
                  s.settings.connectionRoulette > 0.0 ? "  connection RR" : "");
    std::vector<std::string> out{line};
    std::snprintf(line, sizeof line, "%llu spp  %.2f s  %s samples/s  %s rays/s  (%s)", (unsigned long long)st.spp,
                  st.seconds, mega(st.samplesPerSecond).c_str(), mega(st.raysPerSecond).c_str(),
                  sessionStateName(st.state));
    out.push_back(line);
    return out;
}
}  // namespace

void GuiApp::layoutGrid() {
    const int f = thumbnailFactor();
    const int tw = (scene_->camera.width() + f - 1) / f, th = (scene_->camera.height() + f - 1) / f;
    gridLayout_ = viz::gridLayout(st_.settings.maxLength, tw, th, st_.gridKind == Film::TechniqueImage::Weight,
                                  panelTextScale(), usesMerging(st_.settings.algorithm));
}

void GuiApp::drawGridInto(viz::Canvas& c) {
    // The spp of the thumbnails shown (they may lag the snapshot by a frame).
    // A new thumbnail size starts its thumbnails afresh: their own count.
    const uint64_t spp = shownTechniqueSpp_ == ~0ull ? snap_->techniqueSpp : shownThumbnailSpp_;
    std::string title = std::string("techniques (s,t): ") + viz::techniqueImageName(st_.gridKind) + " images, " +
                        std::to_string(spp) + " spp";
    grid_.draw(c, gridLayout_, uiPlan(), st_.gridKind, title, hovered_);
}

viz::Rgba8Image GuiApp::drawOffscreen(int width, int height, const std::function<void(viz::Canvas&)>& draw) {
    viz::Canvas& c = *canvas_;
    exportFb_.resize(width, height);
    exportFb_.bind();
    c.begin(width, height);
    draw(c);
    c.end();
    return exportFb_.read();
}

viz::Rgba8Image GuiApp::drawPanel(Panel p, int width, int height) {
    switch (p) {
    case Panel::Render: {
        std::vector<std::string> info = renderInfo(*snap_, st_.scene);
        viz::RenderPanelLayout l =
            viz::renderPanelLayout(renderView_.imageWidth(), renderView_.imageHeight(), info, st_.toneMap);
        return drawOffscreen(l.width, l.height, [&](viz::Canvas& c) {
            viz::ImageViewport vp;  // 1:1, whole image
            vp.zoom = 1.f;
            viz::drawRenderPanel(c, l, renderView_, vp, st_.toneMap, info, st_.pixel);
        });
    }
    case Panel::Scene: {
        const int w = width > 0 ? width : 960, h = height > 0 ? height : 720;
        return drawOffscreen(w, h, [&](viz::Canvas& c) { drawSceneInto(c, {0, 0, float(w), float(h)}, h, true); });
    }
    case Panel::Grid:
        layoutGrid();
        return drawOffscreen(gridLayout_.width, gridLayout_.height, [&](viz::Canvas& c) { drawGridInto(c); });
    case Panel::Error: {
        const int w = width > 0 ? width : 960, h = height > 0 ? height : 600;
        return drawOffscreen(w, h, [&](viz::Canvas& c) { drawErrorPlotInto(c, {0, 0, float(w), float(h)}, 1.5f); });
    }
    case Panel::Inspector: return drawInspectorPanel();
    }
    return {};
}

namespace {

// The inspector panel: the 3D view with the path on the left, the steps on the right, the tables below.
struct InspectorLayout {
    static constexpr int kViewWidth = 900, kViewHeight = 640, kScale = 2;
    viz::TextTable vertices, techniques, merges;
    float lineHeight = 0, top = 0;  // top: where the tables start
    int width = 0, height = 0;
};

float tableWidth(const viz::TextTable& t, int scale) {
    std::vector<float> w(t.header.size(), 0.f);
    for (size_t i = 0; i < t.header.size(); ++i) w[i] = viz::Canvas::textWidth(t.header[i], scale);
    for (auto& r : t.rows)
        for (size_t i = 0; i < std::min(r.size(), w.size()); ++i)
            w[i] = std::max(w[i], viz::Canvas::textWidth(r[i], scale));
    float sum = 0;
    for (float x : w) sum += x + 6.f * scale;
    return sum;
}

InspectorLayout inspectorLayout(const PathRecord* record, const std::vector<viz::PathStep>& steps) {
    InspectorLayout l;
    const int scale = InspectorLayout::kScale;
    if (record) {
        l.vertices = viz::vertexTable(*record);
        l.techniques = viz::techniqueTable(*record);
        l.merges = viz::mergeTable(*record);
    }
    l.lineHeight = viz::Canvas::textHeight(scale) + 3.f * scale;
    float stepsW = 0;
    for (auto& s : steps) stepsW = std::max(stepsW, viz::Canvas::textWidth("> 00 " + s.title, scale));
    l.width =
        int(std::max({float(InspectorLayout::kViewWidth) + 20.f + stepsW + 20.f, tableWidth(l.vertices, scale) + 20.f,
                      tableWidth(l.techniques, scale) + 20.f, tableWidth(l.merges, scale) + 20.f, 1200.f}));
    const float stepsH = 40.f + l.lineHeight * float(steps.size() + 3);
    l.top = std::max(float(InspectorLayout::kViewHeight), stepsH) + 10.f;
    l.height = int(l.top + 3 * l.lineHeight +
                   l.lineHeight * float(l.vertices.rows.size() + l.techniques.rows.size() + 2) + 16.f);
    if (record) l.height += int(l.lineHeight * float(record->techniques.size() + 2));
    if (record && !record->merges.empty())  // title, table with header, title, densities
        l.height += int(l.lineHeight * float(2 * record->merges.size() + 5));
    return l;
}

// The steps up to the current one, and the current one's detail, right of the 3D view.
void drawInspectorSteps(viz::Canvas& c, const InspectorLayout& l, const PathRecord& record,
                        const std::vector<viz::PathStep>& steps, const viz::PathReveal& rv, Algorithm algorithm) {
    const int scale = InspectorLayout::kScale;
    const viz::Colour text(0.92f, 0.92f, 0.92f, 1.f);
    float x = float(InspectorLayout::kViewWidth) + 20.f, y = 10.f;
    char head[160];
    std::snprintf(head, sizeof head, "pixel %d,%d  sample %llu  (%s)", record.pixelX, record.pixelY,
                  (unsigned long long)record.sampleIndex, algorithmName(algorithm));
    c.text(x, y, head, scale, text);
    y += l.lineHeight * 1.5f;
    for (size_t i = 0; i < steps.size(); ++i) {
        bool shown = int(i) <= rv.current;
        std::string line = (int(i) == rv.current ? "> " : "  ") + std::to_string(i) + " " + steps[i].title;
        c.text(x, y, line, scale, shown ? text : viz::Colour(0.5f, 0.5f, 0.5f, 1.f));
        y += l.lineHeight;
    }
    if (rv.current >= 0) {
        y += l.lineHeight * 0.5f;
        c.text(x, y, steps[size_t(rv.current)].detail, scale, viz::Colour(1.f, 0.9f, 0.5f, 1.f));
    }
}

// The vertex and technique tables and every technique's competing densities, below the 3D view.
void drawInspectorTables(viz::Canvas& c, const InspectorLayout& l, const PathRecord& record,
                         const viz::PathReveal& rv) {
    const int scale = InspectorLayout::kScale;
    const viz::Colour text(0.92f, 0.92f, 0.92f, 1.f);
    const float lineH = l.lineHeight;
    float y = l.top;
    c.text(10.f, y, "vertices (pdfs in area measure)", scale, text);
    y += lineH;
    y += viz::drawTable(c, 10.f, y, l.vertices, scale) + lineH * 0.5f;
    c.text(10.f, y, "techniques (the renderer's numbers)", scale, text);
    y += lineH;
    int hi = -1;
    if (rv.currentTechnique >= 0) hi = rv.currentTechnique;
    y += viz::drawTable(c, 10.f, y, l.techniques, scale, hi) + lineH * 0.5f;
    c.text(10.f, y, "competing techniques' densities p_j (j = number of light vertices)", scale, text);
    y += lineH;
    for (const TechniqueRecord& t : record.techniques) {
        c.text(10.f, y, "(" + std::to_string(t.st.s) + "," + std::to_string(t.st.t) + ")  " + viz::densityList(t),
               scale, text);
        y += lineH;
    }
    if (record.merges.empty()) return;
    char title[160];
    std::snprintf(title, sizeof title, "merges at the eye vertices (r = %.5g), sum w f/p = (%.5g %.5g %.5g)",
                  record.mergeRadius, record.mergeSum.x, record.mergeSum.y, record.mergeSum.z);
    y += lineH * 0.5f;
    c.text(10.f, y, title, scale, text);
    y += lineH;
    y += viz::drawTable(c, 10.f, y, l.merges, scale, rv.currentMerge) + lineH * 0.5f;
    c.text(10.f, y, "merged paths' densities (connections p_j, merges p_merge(j))", scale, text);
    y += lineH;
    for (const MergeRecord& m : record.merges) {
        c.text(10.f, y, "y" + std::to_string(m.s - 1) + "~" + m.eyeVertex + "  " + viz::mergeDensityList(m), scale,
               text);
        y += lineH;
    }
}

}  // namespace

viz::Rgba8Image GuiApp::drawInspectorPanel() {
    const InspectorLayout l = inspectorLayout(record(), steps_);
    return drawOffscreen(l.width, l.height, [&](viz::Canvas& c) {
        glClearColor(0.10f, 0.10f, 0.11f, 1.f);
        glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
        drawSceneInto(c, {0, 0, float(InspectorLayout::kViewWidth), float(InspectorLayout::kViewHeight)}, l.height,
                      true);
        if (!record_) {
            c.text(float(InspectorLayout::kViewWidth) + 20.f, 10.f,
                   st_.pixel ? "pixel outside the image" : "no pixel selected (--pixel X,Y)", InspectorLayout::kScale,
                   viz::Colour(0.92f, 0.92f, 0.92f, 1.f));
            return;
        }
        const viz::PathReveal rv = viz::revealSteps(*record_, steps_, st_.step);
        drawInspectorSteps(c, l, *record_, steps_, rv, st_.settings.algorithm);
        drawInspectorTables(c, l, *record_, rv);
    });
}

// The live error plot, or why there is none.
void GuiApp::drawErrorPlotInto(viz::Canvas& c, const viz::Rect& area, float textScale) {
    const SessionSnapshot& s = *snap_;
    if (!s.reference) {
        c.rect(area, viz::Colour(0.10f, 0.10f, 0.11f, 1.f));
        c.text(area.x0 + 10.f, area.y0 + 10.f, "no reference loaded (--reference analytic | REF.exr)", textScale,
               viz::Colour(0.92f, 0.92f, 0.92f, 1.f));
        return;
    }
    const std::vector<ErrorCurve> none;
    viz::LogLogPlot plot =
        viz::liveErrorPlot(s.errorHistory ? *s.errorHistory : none, s.errorCurve, s.reference->relMseFloor);
    viz::drawLogLogPlot(c, area, plot, textScale);
}

uint64_t GuiApp::textureVersion(unsigned texture) const {
    const std::pair<const viz::Framebuffer*, const std::string*> panels[] = {{&renderFb_, &renderKey_},
                                                                             {&sceneFb_, &sceneKey_},
                                                                             {&gridFb_, &gridKey_},
                                                                             {&largeFb_, &largeKey_},
                                                                             {&errorFb_, &errorKey_}};
    for (const auto& [fb, k] : panels)
        if (fb->texture() == texture && texture != 0) return std::hash<std::string>{}(*k) | 1;
    return 0;
}

void GuiApp::exportPanel(Panel p) {
    try {
        std::filesystem::create_directories(exportDir_);
        std::string path = exportDir_ + "/panel-" + panelName(p) + ".png";
        viz::writePng(path, drawPanel(p));
        status("exported " + path);
    } catch (const std::exception& e) {
        status(e.what(), true);
    }
}

}  // namespace pl::app
