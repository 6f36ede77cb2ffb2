// `pathlab screenshot`: the GUI's panels drawn headless (EGL, else OSMesa),
// after rendering --spp samples per pixel with the state's settings.
#include <imgui.h>
#include <backends/imgui_impl_opengl3.h>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <memory>
#include <stdexcept>
#include "gui_command_line.h"
#include "gui_commands.h"
#include "gui_imgui.h"
#include "gui_pixel_window.h"
#include "gui_style.h"
#include "parse_values.h"
#include "render_flags.h"
#include "subcommands.h"
#include "scenes/scene_library.h"
#include "viz/headless_context.h"

namespace pl::app {

viz::Rgba8Image drawWindowOffscreen(GuiApp& app, int width, int height, int frames, float uiScale) {
    ImGuiContextOwner imgui(uiScale);
    ImGuiIO& io = ImGui::GetIO();
    io.DisplaySize = ImVec2(float(width), float(height));
    io.DeltaTime = 1.f / 60.f;
    ImGuiOpenGl3Backend renderer;
    UiScaler scaler(uiScale);
    scaler.update(float(width), float(height), true);
    viz::Framebuffer fb;
    fb.resize(width, height);
    for (int f = 0; f < std::max(frames, 1); ++f) {
        ImGui_ImplOpenGL3_NewFrame();
        ImGui::NewFrame();
        app.frame();
        ImGui::Render();
        fb.bind();
        glClearColor(0.06f, 0.06f, 0.07f, 1.f);
        glClear(GL_COLOR_BUFFER_BIT);
        ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
    }
    return fb.read();
}

namespace {
// "go to brightest" of the Pixel window: the inspector shows the sample that
// made the largest contribution landing in the selected pixel.
void goToBrightest(GuiState& st, int samples) {
    if (!st.pixel) throw std::invalid_argument("--go-to-brightest needs --pixel");
    const Scene scene = scenes::loadScene(st.scene, {st.width, st.height, st.camera, nullptr});
    PixelStudyRequest q;
    q.settings = st.settings;
    q.region = {st.pixel->x, st.pixel->y, 1, 1};
    q.iterations = samples;
    const PixelStudy study = studyPixel(scene, q);
    if (study.statistics.largest.empty())
        throw std::runtime_error("--go-to-brightest: no contribution lands in the pixel");
    inspectContribution(st, study, study.statistics.largest[0]);
}
}  // namespace

int screenshotCommand(const ScreenshotOptions& o) {
    Panel panel = Panel::Render;
    const bool window = o.panel == "window";
    if (!window && !parsePanel(o.panel, panel))
        throw std::invalid_argument("--panel: unknown panel '" + o.panel +
                                    "' (use render, scene, grid, inspector, error, window)");
    if (o.out.size() < 4 || o.out.substr(o.out.size() - 4) != ".png")
        throw std::invalid_argument("--out: '" + o.out + "' must be a .png file");
    {  // fail before rendering, not after
        bool existed = std::filesystem::exists(o.out);
        std::ofstream probe(o.out, std::ios::app);
        if (!probe) throw std::runtime_error(o.out + ": cannot write (missing directory or no permission)");
        probe.close();
        if (!existed) std::filesystem::remove(o.out);
    }
    viz::HeadlessContext context;  // throws with the reason
    if (window && context.backend() == viz::GlBackend::OSMesa)
        throw std::runtime_error(
            "--panel window: Dear ImGui's OpenGL 3 backend (libimgui-dev) loads OpenGL through "
            "libGL/GLX and cannot draw in an OSMesa context; use EGL (PATHLAB_GL=egl) or another --panel");
    GuiState st = o.state;
    if (o.pixelStudy > 0) goToBrightest(st, o.pixelStudy);
    st.targetSpp = o.spp;
    st.targetSeconds = 0;
    st.paused = false;
    GuiApp app(st, o.threads);
    if (st.pixel && !app.state().pixel) {
        const Camera& cam = app.scene().camera;
        throw std::invalid_argument("--pixel " + std::to_string(st.pixel->x) + "," + std::to_string(st.pixel->y) +
                                    " is outside the " + std::to_string(cam.width()) + "x" +
                                    std::to_string(cam.height()) + " image");
    }
    app.update();  // sends the technique-image request
    if (!app.session().waitUntilIdle(3600.0)) throw std::runtime_error("rendering did not finish within an hour");
    app.update();
    const SessionStats& stats = app.session().snapshot()->stats;
    if (stats.state == SessionState::Failed) throw std::runtime_error("render failed: " + stats.error);
    viz::Rgba8Image img =
        window ? drawWindowOffscreen(app, o.width > 0 ? o.width : 1600, o.height > 0 ? o.height : 1000, 3, 1.f)
               : app.drawPanel(panel, o.width, o.height);
    viz::writePng(o.out, img);
    if (!o.quiet)
        std::printf("screenshot: %s (%s panel, %dx%d, %llu spp, %s)\n", o.out.c_str(), o.panel.c_str(), img.width,
                    img.height, (unsigned long long)stats.spp, context.description().c_str());
    return 0;
}

namespace {

struct ScreenshotCommandLine {
    RenderFlags flags;
    std::string stateFile, reference, pixel, panelSize, display, gridKind;
    uint64_t sample = 0;
    int step = -1;
    float exposure = 0.f;
    ScreenshotOptions shot;
};

int runScreenshot(const ScreenshotCommandLine& cl, const CLI::App& command) {
    const RenderOptions o = resolveRenderFlags(cl.flags);
    ScreenshotOptions s = cl.shot;
    s.state = guiStateFromCommandLine(command, o, cl.stateFile, cl.reference);
    auto given = [&](const char* name) { return command.get_option(name)->count() > 0; };
    if (!cl.pixel.empty()) s.state.pixel = parsePixel(cl.pixel, "--pixel");
    if (given("--sample")) s.state.sample = cl.sample;
    if (given("--step")) s.state.step = cl.step;
    if (given("--exposure")) s.state.toneMap.exposure = cl.exposure;
    if (!cl.display.empty()) viz::parseDisplayMode(cl.display, s.state.toneMap.mode);
    if (!cl.gridKind.empty()) viz::parseTechniqueImage(cl.gridKind, s.state.gridKind);
    if (!cl.panelSize.empty()) {
        const Extent e = parseSize(cl.panelSize, "--panel-size");
        s.width = e.width;
        s.height = e.height;
    }
    return screenshotCommand(s);
}

}  // namespace

Subcommand addScreenshotCommand(CLI::App& cli) {
    auto cl = std::make_shared<ScreenshotCommandLine>();
    ScreenshotOptions& s = cl->shot;
    CLI::App* shot = cli.add_subcommand("screenshot", "draw a GUI panel headless (EGL) after rendering --spp samples");
    addRenderFlags(*shot, cl->flags);
    shot->add_option("--state", cl->stateFile, "state JSON file (saved from the GUI)");
    shot->add_option("--reference", cl->reference, "REF.exr or 'analytic': the error panel's reference");
    shot->add_option("--panel", s.panel, "render | scene | grid | inspector | error | window")
        ->check(CLI::IsMember({"render", "scene", "grid", "inspector", "error", "window"}))
        ->capture_default_str();
    shot->add_option("--pixel", cl->pixel, "X,Y: the inspected pixel");
    shot->add_option("--sample", cl->sample, "the inspected sample index");
    shot->add_option("--step", cl->step, "inspector: show the path up to this step (-1 = all)")
        ->check(CLI::Range(-1, 1 << 20));
    shot->add_option("--spp", s.spp, "samples per pixel to render first")
        ->check(CLI::Range(1, 1 << 20))
        ->capture_default_str();
    shot->add_option("--out", s.out, "PNG file")->required()->check(outputPath());
    shot->add_option("--threads", s.threads, "render threads (0 = all cores)")->check(CLI::Range(0, 1024));
    shot->add_option("--panel-size", cl->panelSize, "WxH of the window / scene panel");
    shot->add_option("--exposure", cl->exposure, "exposure in stops");
    shot->add_option("--display", cl->display, "srgb | gamma2.2 | linear | false-colour")
        ->check(CLI::IsMember({"srgb", "gamma2.2", "linear", "false-colour"}));
    shot->add_option("--grid", cl->gridKind, "weighted | unweighted | weight")
        ->check(CLI::IsMember({"weighted", "unweighted", "weight"}));
    shot->add_option("--go-to-brightest", s.pixelStudy,
                     "N: study --pixel over N samples and inspect its brightest contribution")
        ->check(CLI::Range(1, 65536));
    shot->add_flag("--quiet", s.quiet, "print nothing but errors");
    return {shot, [cl, shot] { return runScreenshot(*cl, *shot); }};
}

}  // namespace pl::app
