// `pathlab screenshot`: the GUI's panels drawn headless (EGL, else OSMesa),
// after rendering --spp samples per pixel with the state's settings.
#include <imgui.h>
#include <backends/imgui_impl_opengl3.h>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include "gui_commands.h"
#include "gui_style.h"
#include "viz/headless_context.h"

namespace pl::app {

viz::Rgba8Image drawWindowOffscreen(GuiApp& app, int width, int height, int frames, float uiScale) {
    IMGUI_CHECKVERSION();
    ImGuiContext* ctx = ImGui::CreateContext();
    ImGuiIO& io = ImGui::GetIO();
    io.IniFilename = nullptr;
    io.DisplaySize = ImVec2(float(width), float(height));
    io.DeltaTime = 1.f / 60.f;
    setupImGuiStyle(uiScale);
    if (!ImGui_ImplOpenGL3_Init("#version 330")) {
        ImGui::DestroyContext(ctx);
        throw std::runtime_error("the Dear ImGui OpenGL 3 backend failed to start");
    }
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
    viz::Rgba8Image img = fb.read();
    ImGui_ImplOpenGL3_Shutdown();
    ImGui::DestroyContext(ctx);
    return img;
}

int screenshotCommand(const ScreenshotOptions& o) {
    Panel panel = Panel::Render;
    const bool window = o.panel == "window";
    if (!window && !parsePanel(o.panel, panel))
        throw std::invalid_argument("--panel: unknown panel '" + o.panel + "' (use render, scene, grid, inspector, error, window)");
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
        throw std::runtime_error("--panel window: Dear ImGui's OpenGL 3 backend (libimgui-dev) loads OpenGL through "
                                 "libGL/GLX and cannot draw in an OSMesa context; use EGL (PATHLAB_GL=egl) or another --panel");
    GuiState st = o.state;
    st.targetSpp = o.spp;
    st.targetSeconds = 0;
    st.paused = false;
    GuiApp app(st, o.threads);
    if (st.pixel && !app.state().pixel) {
        const Camera& cam = app.scene().camera;
        throw std::invalid_argument("--pixel " + std::to_string(st.pixel->x) + "," + std::to_string(st.pixel->y) +
                                    " is outside the " + std::to_string(cam.width()) + "x" + std::to_string(cam.height()) +
                                    " image");
    }
    app.update();  // sends the technique-image request
    if (!app.session().waitUntilIdle(3600.0)) throw std::runtime_error("rendering did not finish within an hour");
    app.update();
    const SessionStats& stats = app.session().snapshot()->stats;
    if (stats.state == SessionState::Failed) throw std::runtime_error("render failed: " + stats.error);
    viz::Rgba8Image img = window ? drawWindowOffscreen(app, o.width > 0 ? o.width : 1600, o.height > 0 ? o.height : 1000, 3, 1.f)
                                 : app.drawPanel(panel, o.width, o.height);
    viz::writePng(o.out, img);
    if (!o.quiet)
        std::printf("screenshot: %s (%s panel, %dx%d, %llu spp, %s)\n", o.out.c_str(), o.panel.c_str(), img.width, img.height,
                    (unsigned long long)stats.spp, context.description().c_str());
    return 0;
}

}  // namespace pl::app
