// `pathlab gui` (and `pathlab` alone): the window on a scene, or - without a
// display or where no window opens - the headless fallback.
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <stdexcept>
#include "gui_command_line.h"
#include "gui_commands.h"
#include "gui_frame_loop.h"
#include "gui_window.h"
#include "parse_values.h"
#include "render_flags.h"
#include "subcommands.h"

namespace pl::app {

int guiCommand(const GuiOptions& o) {
    const char* x11 = std::getenv("DISPLAY");
    const char* wayland = std::getenv("WAYLAND_DISPLAY");
    if ((!x11 || !*x11) && (!wayland || !*wayland) && !o.actions.actions.empty())
        throw std::runtime_error("--actions: needs a window (DISPLAY and WAYLAND_DISPLAY are unset)");
    if ((!x11 || !*x11) && (!wayland || !*wayland))
        return headlessFallback(o, "no display (DISPLAY and WAYLAND_DISPLAY are unset)");
    std::unique_ptr<GuiWindow> window;
    try {
        window = std::make_unique<GuiWindow>(o.windowWidth, o.windowHeight, o.uiScale);
    } catch (const WindowUnavailable& e) {
        return headlessFallback(o, e.what());
    }
    GuiApp app(o.state, o.threads, true);  // destroyed before the window: its framebuffers need the context
    if (!o.stateFile.empty()) app.setStateFile(o.stateFile);
    if (!o.tour.empty()) {
        if (const std::string err = app.openTour(o.tour); !err.empty()) {
            std::fprintf(stderr, "pathlab: --tour: %s\n", err.c_str());
            return 2;
        }
        app.setPresenting(true);
    }
    return runFrameLoop(*window, app, o);
}

namespace {

struct GuiCommandLine {
    RenderFlags flags;
    std::string stateFile, reference, windowSize, actionsFile;
    GuiOptions gui;
};

int runGui(const GuiCommandLine& cl, const CLI::App& command) {
    const RenderOptions o = resolveRenderFlags(cl.flags);
    GuiOptions g = cl.gui;
    g.state = guiStateFromCommandLine(command, o, cl.stateFile, cl.reference);
    g.threads = o.threads;
    if (!cl.actionsFile.empty()) {
        g.actions.file = cl.actionsFile;
        g.actions.actions = loadActions(cl.actionsFile);
    }
    g.stateFile = cl.stateFile;
    if (!cl.windowSize.empty()) {
        const Extent e = parseSize(cl.windowSize, "--window-size");
        g.windowWidth = e.width;
        g.windowHeight = e.height;
    }
    return guiCommand(g);
}

}  // namespace

Subcommand addGuiCommand(CLI::App& cli) {
    auto cl = std::make_shared<GuiCommandLine>();
    GuiOptions& g = cl->gui;
    CLI::App* gui = cli.add_subcommand("gui", "open the window: progressive render, technique grid, path inspector");
    addRenderFlags(*gui, cl->flags);
    gui->add_option("--tour", g.tour, "present a tour: a built-in NAME (pathlab tour --list) or a FILE.json");
    gui->add_option("--state", cl->stateFile, "state JSON file (saved from the GUI) to start from");
    gui->add_option("--reference", cl->reference,
                    "REF.exr (pathlab reference) or 'analytic': live error-against-time plot");
    gui->add_option("--threads", cl->flags.options.threads, "render threads (0 = all cores)")
        ->check(CLI::Range(0, 1024));
    gui->add_option("--frames", g.frames, "quit after N frames (tests)")->check(CLI::Range(1, 1 << 30));
    gui->add_option("--screenshot", g.screenshot, "with --frames: write the last frame as PNG");
    gui->add_option("--save-state", g.saveState, "on quit: write the state as JSON (e.g. after --frames)");
    gui->add_flag("--check-drawing", g.checkDrawing,
                  "tests: compare each incrementally drawn frame with a full redraw");
    gui->add_option("--window-size", cl->windowSize, "WxH of the window (default 1600x1000)");
    gui->add_option("--ui-scale", g.uiScale, "font and widget scale (default: the monitor's)")
        ->check(CLI::Range(0.5, 4.0));
    gui->add_option("--actions", cl->actionsFile, "JSON list of actions to run in the window (see README)");
    gui->add_option("--actions-report", g.actions.report, "with --actions: each action's latency and memory as JSON");
    gui->add_option("--actions-watchdog", g.actions.watchdogSeconds,
                    "with --actions: exit 3 when no frame is shown for this many seconds (default 10)")
        ->check(CLI::Range(0.05, 3600.0));
    return {gui, [cl, gui] { return runGui(*cl, *gui); }};
}

}  // namespace pl::app
