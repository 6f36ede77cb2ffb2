// `pathlab render`: a progressive render for --spp samples per pixel (or
// --time seconds), written as an image, per-technique images and statistics.
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <memory>
#include "parse_values.h"
#include "io/image_file.h"
#include "commands.h"
#include "render_flags.h"
#include "io/render_output.h"
#include "progress_line.h"
#include "scenes/scene_library.h"
#include "subcommands.h"

namespace pl::app {

namespace {
// Fail before a long render, not after it.
void checkWritable(const std::string& path) {
    if (path.empty()) return;
    bool existed = std::filesystem::exists(path);
    std::ofstream f(path, std::ios::app);
    if (!f) throw std::runtime_error(path + ": cannot write (missing directory or no permission)");
    f.close();
    if (!existed) std::filesystem::remove(path);
}

// Path lengths and path classes (k <= 6) that no enabled technique samples: their light is missing.
void warnUncovered(const TechniquePlan& plan) {
    for (int k : plan.uncoveredLengths())
        std::fprintf(
            stderr, "pathlab: warning: no enabled technique samples paths of length k=%d: their light is missing\n", k);
    auto classes = plan.uncoveredPathClasses(6);
    if (classes.empty()) return;
    std::string list;
    for (size_t i = 0; i < classes.size() && i < 6; ++i) list += (i ? ", " : "") + classes[i];
    if (classes.size() > 6) list += ", ...";
    std::fprintf(stderr, "pathlab: warning: %zu path classes (k <= 6) no enabled technique can sample: %s\n",
                 classes.size(), list.c_str());
}
}  // namespace

int renderCommand(const RenderOptions& o) {
    checkWritable(o.out);
    checkWritable(o.stats);
    if (!o.out.empty()) {
        std::string ext = std::filesystem::path(o.out).extension().string();
        if (ext != ".exr" && ext != ".pfm" && ext != ".hdr" && ext != ".png")
            throw std::runtime_error(o.out + ": unknown image format (use .exr, .pfm, .hdr or .png)");
    }
    Scene scene = scenes::loadScene(o.scene, {o.width, o.height, o.camera, nullptr, !o.noDefaultLight});
    ProgressiveRenderer r(scene, o.settings, !o.techniqueImages.empty(), o.threads);
    const TechniquePlan& plan = r.integrator().plan();
    warnUncovered(plan);
    auto start = std::chrono::steady_clock::now();
    ProgressLine progress(!o.quiet);
    for (;;) {
        r.renderIteration();
        double el = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
        const int spp = int(r.film().iterations());
        if (o.seconds > 0 ? el >= o.seconds : spp >= o.spp) break;
        progress.show(o.seconds > 0 ? el / o.seconds : double(spp) / o.spp,
                      "render " + std::to_string(spp) + (o.seconds > 0 ? "" : "/" + std::to_string(o.spp)) + " spp");
    }
    progress.finish();
    const Film& film = r.film();
    const double samples = double(film.iterations()) * film.width() * film.height();
    SampleCounters c = film.counters(-1);
    if (!o.quiet)
        std::printf(
            "%s %s %s: %llu spp at %dx%d in %.2f s, %.3f M samples/s, %.2f M rays/s, nan %llu inf %llu negative %llu\n",
            scene.name.c_str(), algorithmName(o.settings.algorithm), heuristicName(o.settings.heuristic),
            (unsigned long long)film.iterations(), film.width(), film.height(), r.seconds(),
            samples / r.seconds() * 1e-6, double(r.rays()) / r.seconds() * 1e-6, (unsigned long long)c.nan,
            (unsigned long long)c.inf, (unsigned long long)c.negative);
    if (!o.out.empty()) {
        writeImage(o.out, film.image());
        if (!o.quiet) std::printf("image: %s\n", o.out.c_str());
    }
    if (!o.techniqueImages.empty()) {
        writeTechniqueImages(film, plan, o.techniqueImages);
        if (!o.quiet)
            std::printf("technique images: %s/index.json (%d techniques)\n", o.techniqueImages.c_str(),
                        plan.slotCount());
    }
    if (!o.stats.empty()) {
        std::ofstream f(o.stats);
        f << renderStatsJson(r, scene).dump(2) << "\n";
        if (!f) throw std::runtime_error(o.stats + ": cannot write");
        if (!o.quiet) std::printf("stats: %s\n", o.stats.c_str());
    }
    return 0;
}

int renderDefaultScene() {
    RenderOptions o = resolveRenderFlags(RenderFlags{});
    o.out = "pathlab-output/cornell-smallvcm.png";
    o.techniqueImages = "pathlab-output/techniques";
    o.stats = "pathlab-output/stats.json";
    std::filesystem::create_directories("pathlab-output");
    return renderCommand(o);
}

Subcommand addRenderCommand(CLI::App& cli) {
    auto flags = std::make_shared<RenderFlags>();
    RenderOptions& o = flags->options;
    CLI::App* render = cli.add_subcommand("render", "render an image");
    addRenderFlags(*render, *flags);
    addNoDefaultLightFlag(*render, o);
    auto* sppOpt =
        render->add_option("--spp", o.spp, "samples per pixel")->check(CLI::Range(1, 1 << 30))->capture_default_str();
    render->add_option("--time", o.seconds, "render for SECONDS instead of --spp")
        ->check(CLI::PositiveNumber)
        ->excludes(sppOpt);
    render->add_option("--threads", o.threads, "worker threads (0 = all cores)")->check(CLI::Range(0, 1024));
    render->add_option("--out", o.out, "image file (.exr .pfm .hdr .png)")->check(outputPath());
    render->add_option("--technique-images", o.techniqueImages, "directory for the per-(s,t) images")
        ->check(outputPath());
    render->add_option("--stats", o.stats, "statistics JSON file")->check(outputPath());
    render->add_flag("--quiet", o.quiet, "print nothing but errors");
    return {render, [flags] { return renderCommand(resolveRenderFlags(*flags)); }};
}

}  // namespace pl::app
