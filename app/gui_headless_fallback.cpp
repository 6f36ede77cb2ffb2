// `pathlab gui` without a display: one line saying so, then the scene
// rendered headless into pathlab-output/ (the image, and a screenshot of the
// whole window where an EGL context can draw it).
#include <cstdio>
#include <filesystem>
#include <memory>
#include "io/image_file.h"
#include "gui_commands.h"
#include "renderer/image.h"
#include "scenes/scene_library.h"
#include "viz/headless_context.h"

namespace pl::app {

int headlessFallback(const GuiOptions& o, const std::string& why) {
    const std::string dir = "pathlab-output";
    std::fprintf(stderr, "pathlab: %s: rendering %s headless into %s/ instead (see 'pathlab screenshot --help')\n",
                 why.c_str(), o.state.scene.c_str(), dir.c_str());
    std::filesystem::create_directories(dir);
    GuiState st = o.state;
    st.targetSpp = st.targetSpp > 0 ? st.targetSpp : 16;
    st.targetSeconds = 0;
    st.paused = false;
    std::string base = dir + "/" + std::filesystem::path(st.scene).stem().string();
    auto writeRender = [&](const SessionSnapshot& s) {
        writeImage(base + ".png", s.image);
        writeImage(base + ".exr", s.image);
        std::printf("image: %s and %s.exr (%llu spp at %dx%d, %s %s, %.1f s)\n", (base + ".png").c_str(), base.c_str(),
                    (unsigned long long)s.stats.spp, s.stats.width, s.stats.height, algorithmName(s.settings.algorithm),
                    heuristicName(s.settings.heuristic), s.stats.seconds);
    };
    std::unique_ptr<viz::HeadlessContext> gl;
    std::string glError;
    try {
        gl = std::make_unique<viz::HeadlessContext>();
    } catch (const std::exception& e) {
        glError = e.what();
    }
    if (!gl) {  // no OpenGL at all: the render only
        RenderSession session(o.threads);
        session.setTarget(st.targetSpp, 0);  // before the scene: no iteration past it
        session.setScene(std::make_shared<const Scene>(scenes::loadScene(st.scene, st.width, st.height)), st.settings);
        session.waitUntilIdle(3600.0);
        writeRender(*session.snapshot());
        std::printf("window screenshot: skipped (%s)\n", glError.c_str());
        return 0;
    }
    GuiApp app(st, o.threads);
    app.update();
    app.session().waitUntilIdle(3600.0);
    app.update();
    writeRender(*app.session().snapshot());
    if (gl->backend() == viz::GlBackend::OSMesa) {  // Dear ImGui's loader reaches GLX and EGL contexts only
        std::printf("window screenshot: skipped (Dear ImGui cannot draw in an OSMesa context: %s)\n",
                    gl->description().c_str());
        return 0;
    }
    std::string window = dir + "/window.png";
    viz::writePng(window, drawWindowOffscreen(app, o.windowWidth, o.windowHeight, 3, 1.f));
    std::printf("window screenshot: %s (%s)\n", window.c_str(), gl->description().c_str());
    return 0;
}

}  // namespace pl::app
