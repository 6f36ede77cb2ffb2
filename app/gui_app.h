// The PathLab window's contents, independent of GLFW: Dear ImGui windows
// around the viz/ panels (render view, scene view, technique grid, path
// inspector), the controls and the statistics, all talking to one
// RenderSession. The window's frame loop (gui_frame_loop.cpp) and the headless
// screenshot (screenshot_command.cpp) both drive it: call frame() between
// ImGui::NewFrame() and ImGui::Render() with an OpenGL 3.3 context current.
#pragma once
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>
#include "gui_compare.h"
#include "gui_presentation.h"
#include "gui_lobe_picker.h"
#include "gui_state.h"
#include "session/render_session.h"
#include "viz/canvas.h"
#include "viz/gl_resources.h"
#include "viz/inspector_table.h"
#include "viz/path_steps.h"
#include "viz/render_view.h"
#include "viz/scene_view.h"
#include "viz/technique_grid.h"

namespace pl::app {

class PixelWindow;  // gui_pixel_window.h
struct GuiAction;

enum class Panel { Render, Scene, Grid, Inspector, Error };
const char* panelName(Panel p);  // "render", "scene", "grid", "inspector", "error"
bool parsePanel(const std::string& name, Panel& out);

class GuiApp {
public:
    // Loads the state's scene; throws std::runtime_error when it cannot.
    // `background`: render at a lower OS priority than the UI (the window).
    GuiApp(const GuiState& state, int threads, bool background = false);
    ~GuiApp();

    void frame();  // one UI frame (Dear ImGui windows + shortcuts)
    bool wantsQuit() const { return quit_; }

    // Applies a state (scene, settings, views). On failure returns the
    // message and keeps the current state.
    std::string applyState(const GuiState& s);
    GuiState state() const;
    std::string loadStateFile(const std::string& path);  // "" or the error (state kept)
    std::string saveStateFile(const std::string& path);
    // Error against time: "analytic" (the scene's closed form), a REF.exr, or
    // "" (none). Returns "" or the error (the previous reference kept).
    std::string loadReference(const std::string& spec);

    RenderSession& session() { return *session_; }
    PixelWindow& pixelWindow() { return *pixelWindow_; }
    const Scene& scene() const { return *scene_; }
    // Pulls the latest snapshot and, when the inspected pixel or sample changed,
    // replays the sample. frame() calls it (spreading a new image and new
    // thumbnails over two frames); headless code calls it directly.
    void update(bool spreadOverFrames = false);
    // A panel drawn offscreen at its natural size (or width x height where that applies).
    viz::Rgba8Image drawPanel(Panel p, int width = 0, int height = 0);
    const PathRecord* record() const { return record_ ? &*record_ : nullptr; }
    const viz::OrbitCamera& orbit() const { return orbit_; }
    // Grid thumbnails: each is the mean of factor x factor pixels.
    int thumbnailFactor() const;

    // What a panel framebuffer's texture shows now (a hash of its key; 0 for
    // other textures): new contents behind the same texture are damage to the
    // window loop's incremental drawing (gui_presenter.h).
    uint64_t textureVersion(unsigned texture) const;
    // Set by shortcuts/buttons; the window loop writes the PNG after drawing.
    std::optional<std::string> takeWindowExport();
    void status(const std::string& message, bool error = false);
    // A scripted action (gui_actions.h) through the functions the widgets and
    // shortcuts call (gui_action_apply.cpp); "" or the error the status line shows.
    std::string perform(const GuiAction& a);
    // The file the state field (Ctrl+S / Ctrl+O) names, e.g. the --state file.
    void setStateFile(const std::string& path) { stateField_ = path; }
    const std::string& stateFile() const { return stateField_; }
    // What a header click does to these techniques: "3 of 4 on: click switches them off".
    std::string toggleDescription(const std::vector<Technique>& list) const;
    // Row/column header semantics: off when any possible one is on, else all on.
    void toggleTechniques(const std::vector<Technique>& list);
    // Text in the panels, relative to viz's scale 1 (12 px): follows the window's font.
    float panelTextScale() const;

    // Tours (gui_tour_window.cpp). openTour: a built-in NAME or a FILE; returns
    // "" or the one-line error (file, step, field), keeping the current tour.
    std::string openTour(const std::string& nameOrFile);
    void goToStep(size_t i);  // applies the step's state (a restart; never waits for the render)
    void setPresenting(bool on);
    const TourPlayer& tourPlayer() const { return tour_; }

private:
    // Windows (gui_windows.cpp)
    void controlsWindow();
    void sceneControls();
    void renderControls();
    bool renderMergeControls(RenderSettings& s);
    void mergeTable(const viz::PathReveal& rv);
    void mergeCellHover(const TechniquePlan& plan, int k, bool checkbox);
    void runControls();
    void displayControls();
    void referenceControls();
    void stateControls();
    void renderWindow();
    void sceneWindow();
    void gridWindow();
    void gridToolbar();
    void gridImage();
    void gridHover();
    void gridCellHover(const viz::GridHit& hit);
    void inspectorWindow();
    void inspectorControls();
    void inspectorSteps();
    void inspectorTable(const char* id, const viz::TextTable& t, bool techniques, const viz::PathReveal& rv);
    void statsWindow();
    void helpWindow();
    void largeTechniqueCaption(const Technique& t);
    void largeTechniqueWindow();
    void errorWindow();
    void shortcuts();
    void compareWindow();
    // Presentation mode (gui_tour_window.cpp).
    void presentationBegin();  // keys, timed actions, the presentation layout
    bool panelShown(const char* title) const;
    void presentationKeys();
    void timedActions();
    void tourWindow();
    void tourSteps();
    void tourAuthoring();
    void captionBand();
    void addViewAsStep();
    void freezeForComparison();

    // Commands
    bool loadScene(const std::string& name, int width, int height);
    // Loads and commits a scene; throws std::runtime_error. Warnings go to the status line.
    std::shared_ptr<const Scene> readScene(const std::string& name, int width, int height, const std::string& camera);
    void applySettings(const RenderSettings& s);
    void setTechniques(const TechniqueMask& mask);
    void selectPixel(glm::ivec2 p);
    void findSample(const Technique& st);
    void exportPanel(Panel p);
    // The display was resized (or a layout was loaded): windows fitted to it.
    void followDisplay();
    void layoutGrid();
    void drawGridInto(viz::Canvas& c);
    void drawSceneInto(viz::Canvas& c, const viz::Rect& area, int fbHeight, bool labels);
    void requestTechniqueImages();
    // The light vertices and the merge query at the inspected eye vertices (PPM, BPM, VCM).
    void requestMergingViews(const SessionSnapshot& s);
    void mergingViewControls();  // the scene window's checkboxes for them
    void drawErrorPlotInto(viz::Canvas& c, const viz::Rect& area, float textScale);
    // Into exportFb_ (width x height), read back.
    viz::Rgba8Image drawOffscreen(int width, int height, const std::function<void(viz::Canvas&)>& draw);
    viz::Rgba8Image drawInspectorPanel();
    // The reference for the current scene and K (throws); "" = none.
    std::shared_ptr<const ReferenceImages> makeReference(const std::string& spec, const Scene& scene,
                                                         const std::string& sceneName, int maxLength);
    TechniquePlan uiPlan() const;  // the techniques as currently set (before the render restarts)

    GuiState st_;
    std::shared_ptr<const Scene> scene_;
    std::unique_ptr<RenderSession> session_;
    std::unique_ptr<PixelWindow> pixelWindow_;  // "Pixel": the per-pixel sample explorer
    std::shared_ptr<const SessionSnapshot> snap_;
    uint64_t shownGeneration_ = ~0ull, shownSpp_ = ~0ull, shownTechniqueSpp_ = ~0ull;
    uint64_t shownThumbnailSpp_ = 0;
    uint64_t shownTechniqueGeneration_ = ~0ull;
    TechniqueImageRequest shownRequest_;
    bool toneMapDirty_ = true;
    bool deferredLast_ = false;                         // the thumbnails waited for a new image last frame
    uint64_t imageVersion_ = 0, techniqueVersion_ = 0;  // +1 whenever the image / technique images are uploaded again
    // What each window's framebuffer shows; redrawn only when this changes (software GL is slow).
    std::string renderKey_, sceneKey_, gridKey_, largeKey_, errorKey_;

    viz::OrbitCamera orbit_;
    std::unique_ptr<viz::Canvas> canvas_;
    viz::RenderView renderView_, largeView_;
    viz::SceneView sceneView_;
    viz::TechniqueGrid grid_;
    viz::Framebuffer renderFb_, sceneFb_, gridFb_, largeFb_, errorFb_, exportFb_;
    viz::ProjectedPath projected_;
    viz::GridLayout gridLayout_;

    // Path inspector
    std::optional<PathRecord> record_;
    std::vector<viz::PathStep> steps_;
    std::optional<MergeQuery> mergeQuery_;            // asked of the session for the inspected sample
    viz::MergeOverlay mergeOverlay_;                  // its answer, once the session gave it
    std::shared_ptr<const MergeQueryResult> merges_;  // keeps mergeOverlay_.merges alive
    glm::ivec2 recordPixel_{-1, -1};
    uint64_t recordSample_ = ~0ull, recordGeneration_ = ~0ull;
    std::optional<Technique> hovered_;  // grid cell / table row / 3D connection under the mouse
    std::optional<Technique> nextHovered_;
    Technique findTechnique_{1, 2};

    // UI bits
    std::string sceneField_, stateField_ = "pathlab-state.json", exportDir_ = "pathlab-output";
    std::string techniquesField_, referenceField_, pathsField_;
    LobePicker lobePicker_;          // the lobe drawn at a vertex of the inspected sample
    bool placeErrorWindow_ = false;  // a reference was just loaded: make room for its plot
    int thumbnailSize_ = 64;
    int maxLengthField_ = 10;  // the slider's value while it is dragged
    bool showHelp_ = false, showStats_ = true, quit_ = false;
    Panel focusedPanel_ = Panel::Render;
    std::optional<std::string> windowExport_;
    std::string status_;
    bool statusError_ = false;
    bool applyLayout_ = true;  // place the windows from st_.layout (or the default) next frame
    glm::vec2 lastDisplay_{0.f};
    bool showDescription_ = true;
    Comparison compare_;
    TourPlayer tour_;
    bool showTour_ = false;
    std::map<std::string, WindowLayout> savedLayout_;  // the user's layout while presenting
    std::string tourField_, newStepTitle_, newStepCaption_;
    bool showCompare_ = false;
    bool showPixel_ = false;        // the Pixel window (the inspector's "pixel study" button)
    bool showingPrevious_ = false;  // a restart has no samples yet: the render view keeps the last image
    glm::ivec2 pixelField_{-1, -1};
    uint64_t sampleField_ = 0;
    bool pixelActive_ = false, sampleActive_ = false;
};

// "all", or "all,-s1t2,..." / "none,s0t2,..." (whichever is shorter).
std::string maskToString(const TechniqueMask& mask, int maxLength);

}  // namespace pl::app
