// pathlab: command line and (issue 4) the GUI.
#include <CLI/CLI.hpp>
#include <cstdio>
#include <filesystem>
#include <map>
#include "commands.h"
#include "convergence_commands.h"
#ifdef PATHLAB_HAVE_GUI
#include "gui_commands.h"
#endif

using namespace pl;

int main(int argc, char** argv) {
    CLI::App cli{"PathLab: Veach's path integral at work (PT, LT, BPT with MIS)"};
    cli.require_subcommand(0, 1);
    app::RenderOptions o;
    std::string algo = "bpt", mis = "power", size;
    std::map<std::string, Algorithm> algos{{"pt", Algorithm::PT}, {"lt", Algorithm::LT}, {"bpt", Algorithm::BPT}};
    std::map<std::string, MisHeuristic> heuristics{
        {"balance", MisHeuristic::Balance}, {"power", MisHeuristic::Power}, {"uniform", MisHeuristic::Uniform}};

    auto addCommon = [&](CLI::App* c) {
        c->add_option("--scene", o.scene, "built-in scene name or .gltf/.glb file")->capture_default_str();
        c->add_option("--camera", o.camera, "glTF scenes: name of the camera (or its node) to render from");
        c->add_option("--algo", algo, "pt | lt | bpt")->check(CLI::IsMember({"pt", "lt", "bpt"}))->capture_default_str();
        c->add_option("--mis", mis, "balance | power | uniform")->check(CLI::IsMember({"balance", "power", "uniform"}))->capture_default_str();
        c->add_option("--max-length", o.settings.maxLength, "maximum path length k (segments)")->check(CLI::Range(1, 100000))->capture_default_str();
        c->add_option("--size", size, "image size WxH (default: the scene's)");
        c->add_option("--seed", o.settings.seed, "random seed")->capture_default_str();
        c->add_option("--techniques", o.settings.techniques, "techniques: all, none, sN, tN, kN, sNtM, -item")->capture_default_str();
        c->add_flag("--rr", o.settings.russianRoulette, "Russian roulette (its probability is in every pdf)");
        c->add_flag("--explicit-mis", o.settings.explicitMis, "explicit MIS weights instead of the recursive ones");
    };
    CLI::App* render = cli.add_subcommand("render", "render an image");
    addCommon(render);
    auto* sppOpt = render->add_option("--spp", o.spp, "samples per pixel")->check(CLI::Range(1, 1 << 30))->capture_default_str();
    render->add_option("--time", o.seconds, "render for SECONDS instead of --spp")->check(CLI::PositiveNumber)->excludes(sppOpt);
    render->add_option("--threads", o.threads, "worker threads (0 = all cores)")->check(CLI::Range(0, 1024));
    render->add_option("--out", o.out, "image file (.exr .pfm .hdr .png)");
    render->add_option("--technique-images", o.techniqueImages, "directory for the per-(s,t) images");
    render->add_option("--stats", o.stats, "statistics JSON file");
    render->add_flag("--quiet", o.quiet, "print nothing but errors");

    CLI::App* inspect = cli.add_subcommand("inspect", "replay one sample and print its path record");
    addCommon(inspect);
    std::string pixel;
    uint64_t sample = 0;
    bool json = false;
    inspect->add_option("--pixel", pixel, "X,Y")->required();
    inspect->add_option("--sample", sample, "sample index (= iteration)")->capture_default_str();
    inspect->add_flag("--json", json, "print the record as JSON");

    CLI::App* scenesCmd = cli.add_subcommand("scenes", "list the built-in scenes");
    std::string techniquesOf;
    int kmax = 10;
    scenesCmd->add_option("--techniques", techniquesOf, "print the possible techniques of a scene per path length");
    scenesCmd->add_option("--max-length", kmax, "with --techniques")->check(CLI::Range(1, 1000));

    // Error against run time and the stress suite (issue 5: convergence_commands.h).
    app::ReferenceOptions refOpt;
    app::ConvergeOptions convOpt;
    app::StressOptions stressOpt;
    CLI::App* reference = cli.add_subcommand("reference", "render a reference image (or write the closed form) for error measurements");
    addCommon(reference);
    reference->add_option("--time", o.seconds, "render for SECONDS")->check(CLI::PositiveNumber)->required();
    reference->add_option("--out", o.out, "reference image (.exr); REF.json next to it says how it was made")->required();
    reference->add_option("--threads", o.threads, "worker threads (0 = all cores)")->check(CLI::Range(0, 1024));
    reference->add_flag("--per-length", refOpt.perLength, "also REF_k<k>.exr: the part of each path length (per-technique errors)");
    reference->add_flag("--render", refOpt.forceRender, "render even when the scene has a closed form");
    reference->add_flag("--quiet", o.quiet, "no progress bar");
    CLI::App* converge = cli.add_subcommand("converge", "error against time of several algorithms at equal time");
    converge->add_option("--scene", o.scene, "built-in scene name or .gltf/.glb file")->capture_default_str();
    converge->add_option("--camera", o.camera, "glTF scenes: name of the camera (or its node) to render from");
    converge->add_option("--reference", convOpt.reference, "REF.exr from 'pathlab reference' (default: the scene's closed form)");
    converge->add_option("--algos", convOpt.algos, "configurations: pt, lt, bpt[:balance|power|uniform|rr|explicit|mask=LIST]")->capture_default_str();
    auto* convTime = converge->add_option("--time", o.seconds, "wall-clock seconds per run and configuration")->check(CLI::PositiveNumber);
    converge->add_option("--spp", o.spp, "samples per pixel per run instead of --time (reproducible)")->check(CLI::Range(1, 1 << 30))->excludes(convTime);
    converge->add_option("--runs", convOpt.runs, "independent runs (seeds) per configuration")->check(CLI::Range(1, 1000))->capture_default_str();
    converge->add_option("--checkpoints", convOpt.checkpoints, "geometrically spaced checkpoints per run")->check(CLI::Range(1, 40))->capture_default_str();
    converge->add_option("--out", convOpt.outDir, "output directory: convergence.csv, convergence.png, equal_time.png")->required();
    converge->add_option("--max-length", o.settings.maxLength, "maximum path length k (segments)")->check(CLI::Range(1, 100000))->capture_default_str();
    converge->add_option("--size", size, "image size WxH (default: the scene's)");
    converge->add_option("--seed", o.settings.seed, "seed of run 0 (run r uses seed + r)")->capture_default_str();
    converge->add_option("--threads", o.threads, "worker threads (0 = all cores)")->check(CLI::Range(0, 1024));
    converge->add_option("--exposure", convOpt.exposure, "exposure of the equal-time sheet in stops (default: the reference's 95th percentile at 0.8)");
    converge->add_flag("--rr", o.settings.russianRoulette, "Russian roulette in every configuration");
    converge->add_flag("--per-technique", convOpt.perTechnique, "also the error of every unweighted (s,t) image (techniques.csv)");
    converge->add_flag("--quiet", o.quiet, "print only the table");
    CLI::App* stress = cli.add_subcommand("stress", "run the stress suite (assets/scenes/stress): exit 1 when a case fails");
    stress->add_flag("--long", stressOpt.longMode, "8x the samples, and BPT on the 1000-segment furnace (a benchmark)");
    stress->add_option("--only", stressOpt.only, "comma-separated case names");
    stress->add_flag("--list", stressOpt.list, "list the cases and what each must show");
    stress->add_option("--images", stressOpt.imagesDir, "also write every render (and closed form) as EXR into this directory");
    stress->add_option("--threads", stressOpt.threads, "worker threads (0 = all cores)")->check(CLI::Range(0, 1024));

#ifdef PATHLAB_HAVE_GUI
    // The GUI: `pathlab gui` (also `pathlab` alone) and its headless panels, `pathlab screenshot`.
    std::string stateFile, shotPixel, panelSize, display, gridKind, referenceSpec;
    app::GuiOptions guiOpt;
    app::ScreenshotOptions shotOpt;
    uint64_t shotSample = 0;
    int shotStep = -1;
    float exposure = 0.f;
    CLI::App* gui = cli.add_subcommand("gui", "open the window: progressive render, technique grid, path inspector");
    addCommon(gui);
    gui->add_option("--state", stateFile, "state JSON file (saved from the GUI) to start from");
    gui->add_option("--reference", referenceSpec, "REF.exr (pathlab reference) or 'analytic': live error-against-time plot");
    gui->add_option("--threads", o.threads, "render threads (0 = all cores)")->check(CLI::Range(0, 1024));
    gui->add_option("--frames", guiOpt.frames, "quit after N frames (tests)")->check(CLI::Range(1, 1 << 30));
    gui->add_option("--screenshot", guiOpt.screenshot, "with --frames: write the last frame as PNG");
    gui->add_option("--save-state", guiOpt.saveState, "on quit: write the state as JSON (e.g. after --frames)");
    gui->add_flag("--check-drawing", guiOpt.checkDrawing, "tests: compare each incrementally drawn frame with a full redraw");
    std::string windowSize;
    gui->add_option("--window-size", windowSize, "WxH of the window (default 1600x1000)");
    gui->add_option("--ui-scale", guiOpt.uiScale, "font and widget scale (default: the monitor's)")->check(CLI::Range(0.5, 4.0));
    CLI::App* shot = cli.add_subcommand("screenshot", "draw a GUI panel headless (EGL) after rendering --spp samples");
    addCommon(shot);
    shot->add_option("--state", stateFile, "state JSON file (saved from the GUI)");
    shot->add_option("--reference", referenceSpec, "REF.exr or 'analytic': the error panel's reference");
    shot->add_option("--panel", shotOpt.panel, "render | scene | grid | inspector | error | window")
        ->check(CLI::IsMember({"render", "scene", "grid", "inspector", "error", "window"}))->capture_default_str();
    shot->add_option("--pixel", shotPixel, "X,Y: the inspected pixel");
    shot->add_option("--sample", shotSample, "the inspected sample index");
    shot->add_option("--step", shotStep, "inspector: show the path up to this step (-1 = all)")->check(CLI::Range(-1, 1 << 20));
    shot->add_option("--spp", shotOpt.spp, "samples per pixel to render first")->check(CLI::Range(1, 1 << 20))->capture_default_str();
    shot->add_option("--out", shotOpt.out, "PNG file")->required();
    shot->add_option("--threads", shotOpt.threads, "render threads (0 = all cores)")->check(CLI::Range(0, 1024));
    shot->add_option("--panel-size", panelSize, "WxH of the window / scene panel");
    shot->add_option("--exposure", exposure, "exposure in stops");
    shot->add_option("--display", display, "srgb | gamma2.2 | linear | false-colour")
        ->check(CLI::IsMember({"srgb", "gamma2.2", "linear", "false-colour"}));
    shot->add_option("--grid", gridKind, "weighted | unweighted | weight")->check(CLI::IsMember({"weighted", "unweighted", "weight"}));
    shot->add_flag("--quiet", shotOpt.quiet, "print nothing but errors");
    auto parseSize = [](const std::string& text, const char* what, int& w, int& h) {
        char x = 0, extra = 0;
        if (std::sscanf(text.c_str(), "%d%c%d%c", &w, &x, &h, &extra) != 3 || (x != 'x' && x != 'X') || w < 1 || h < 1 ||
            w > 16384 || h > 16384)
            throw std::invalid_argument(std::string(what) + ": expected WxH with 1..16384, got '" + text + "'");
    };
    // The state file first, then every option given on the command line.
    auto guiState = [&](CLI::App* sub) {
        app::GuiState st;
        if (!stateFile.empty()) st = app::loadState(stateFile);
        auto given = [&](const char* name) { return sub->get_option(name)->count() > 0; };
        if (given("--scene")) st.scene = o.scene;
        if (given("--camera")) st.camera = o.camera;
        if (given("--reference")) st.reference = referenceSpec;
        if (given("--algo")) st.settings.algorithm = o.settings.algorithm;
        if (given("--mis")) st.settings.heuristic = o.settings.heuristic;
        if (given("--max-length")) st.settings.maxLength = o.settings.maxLength;
        if (given("--seed")) st.settings.seed = o.settings.seed;
        if (given("--techniques")) st.settings.techniques = o.settings.techniques;
        if (given("--rr")) st.settings.russianRoulette = true;
        if (given("--explicit-mis")) st.settings.explicitMis = true;
        if (given("--size")) {
            st.width = o.width;
            st.height = o.height;
        }
        if (st.settings.maxLength > 64) throw std::invalid_argument("--max-length: the GUI shows path lengths up to 64");
        (void)TechniqueMask::parse(st.settings.techniques, st.settings.maxLength);
        return st;
    };
#endif
    try {
        cli.parse(argc, argv);
    } catch (const CLI::CallForHelp& e) {
        return cli.exit(e);
    } catch (const CLI::ParseError& e) {
        std::fprintf(stderr, "pathlab: %s\n", e.what());
        return 2;
    }
    try {
        o.settings.algorithm = algos.at(algo);
        o.settings.heuristic = heuristics.at(mis);
        if (!size.empty()) {
            int w = 0, h = 0;
            char x = 0, extra = 0;
            if (std::sscanf(size.c_str(), "%d%c%d%c", &w, &x, &h, &extra) != 3 || (x != 'x' && x != 'X') || w < 1 || h < 1 ||
                w > 16384 || h > 16384)
                throw std::invalid_argument("--size: expected WxH with 1..16384, got '" + size + "'");
            o.width = w;
            o.height = h;
        }
        (void)TechniqueMask::parse(o.settings.techniques, o.settings.maxLength);  // validate early
        if (*inspect) {
            int px, py;
            char comma = 0, extra = 0;
            if (std::sscanf(pixel.c_str(), "%d%c%d%c", &px, &comma, &py, &extra) != 3 || comma != ',')
                throw std::invalid_argument("--pixel: expected X,Y, got '" + pixel + "'");
            return app::inspectCommand(o, px, py, sample, json);
        }
        if (*scenesCmd) return app::scenesCommand(techniquesOf, kmax);
        if (*render) return app::renderCommand(o);
        if (*reference) {
            refOpt.render = o;
            return app::referenceCommand(refOpt);
        }
        if (*converge) {
            convOpt.render = o;
            if (o.seconds <= 0 && converge->get_option("--spp")->count() == 0)
                throw std::invalid_argument("converge: give --time SECONDS (or --spp N)");
            if (converge->get_option("--spp")->count() == 0) convOpt.render.spp = 0;
            return app::convergeCommand(convOpt);
        }
        if (*stress) return app::stressCommand(stressOpt);
#ifdef PATHLAB_HAVE_GUI
        if (*gui) {
            guiOpt.state = guiState(gui);
            guiOpt.threads = o.threads;
            if (!windowSize.empty()) parseSize(windowSize, "--window-size", guiOpt.windowWidth, guiOpt.windowHeight);
            return app::guiCommand(guiOpt);
        }
        if (*shot) {
            shotOpt.state = guiState(shot);
            if (!shotPixel.empty()) {
                int px, py;
                char comma = 0, extra = 0;
                if (std::sscanf(shotPixel.c_str(), "%d%c%d%c", &px, &comma, &py, &extra) != 3 || comma != ',')
                    throw std::invalid_argument("--pixel: expected X,Y, got '" + shotPixel + "'");
                shotOpt.state.pixel = glm::ivec2(px, py);
            }
            if (shot->get_option("--sample")->count()) shotOpt.state.sample = shotSample;
            if (shot->get_option("--step")->count()) shotOpt.state.step = shotStep;
            if (shot->get_option("--exposure")->count()) shotOpt.state.toneMap.exposure = exposure;
            if (!display.empty()) viz::parseDisplayMode(display, shotOpt.state.toneMap.mode);
            if (!gridKind.empty()) viz::parseTechniqueImage(gridKind, shotOpt.state.gridKind);
            if (!panelSize.empty()) parseSize(panelSize, "--panel-size", shotOpt.width, shotOpt.height);
            return app::screenshotCommand(shotOpt);
        }
        // No command: the GUI on the default scene with BPT (headless when there is no display).
        return app::guiCommand(guiOpt);
#endif
        // No command (built without the GUI): render the default scene headless.
        o.out = "pathlab-output/cornell-smallvcm.png";
        o.techniqueImages = "pathlab-output/techniques";
        o.stats = "pathlab-output/stats.json";
        std::filesystem::create_directories("pathlab-output");
        return app::renderCommand(o);
    } catch (const std::invalid_argument& e) {
        std::fprintf(stderr, "pathlab: %s\n", e.what());
        return 2;
    } catch (const std::exception& e) {
        std::fprintf(stderr, "pathlab: %s\n", e.what());
        return 2;
    }
}
