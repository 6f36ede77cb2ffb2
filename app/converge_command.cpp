// `pathlab converge --scene NAME [--reference REF.exr] --algos LIST --time SECONDS
// --runs N --out DIR`: every configuration renders for the same wall-clock
// budget, N times with seeds seed, seed + 1, ...; the error against the
// reference (relMSE, RMSE, MAPE with eps = 0.01, error_metrics.h) is
// measured at geometrically spaced checkpoints (convergence.h). Writes
//   DIR/convergence.csv  every run's checkpoints,
//   DIR/summary.csv      mean and spread over the runs per checkpoint,
//   DIR/techniques.csv   (--per-technique) every unweighted (s,t) image
//                        against the reference's part of its length k,
//   DIR/convergence.png  relMSE against seconds, log-log, slope -1 guide,
//   DIR/equal_time.png   each configuration's image at the same time, with
//                        its spp and error, and its error heat map,
// and prints the table: error, spp, efficiency 1 / (relMSE * seconds).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <memory>
#include <tuple>
#include <unistd.h>
#include "parse_values.h"
#include "analysis/analytic_reference.h"
#include "analysis/convergence.h"
#include "analysis/reference_file.h"
#include "convergence_commands.h"
#include "progress_line.h"
#include "render_flags.h"
#include "analysis/analytic_reference.h"
#include "analysis/convergence.h"
#include "analysis/reference_file.h"
#include "scenes/scene_library.h"
#include "subcommands.h"
#ifdef PATHLAB_HAVE_GUI
#include "viz/equal_time_sheet.h"
#include "viz/headless_context.h"
#include "viz/plot_loglog.h"
#endif

namespace pl::app {

namespace {

ReferenceImages loadReferenceFor(const ConvergeOptions& co, const Scene& scene, int K) {
    std::string warning;
    ReferenceImages ref = pl::loadReferenceFor(co.reference, scene, co.render.scene, K, co.perTechnique, &warning);
    if (!warning.empty()) std::fprintf(stderr, "pathlab: warning: %s\n", warning.c_str());
    return ref;
}

std::string fmt(const char* f, double v) {
    char buf[64];
    std::snprintf(buf, sizeof buf, f, v);
    return buf;
}

#ifdef PATHLAB_HAVE_GUI
// Stops that bring the reference's 95th percentile of luminance down to 0.8 (never brighten):
// the equal-time sheet's exposure.
float autoExposure(const Image& ref) {
    std::vector<float> lum;
    for (int y = 0; y < ref.height; ++y)
        for (int x = 0; x < ref.width; ++x) lum.push_back(luminance(ref.at(x, y)));
    if (lum.empty()) return 0.f;
    auto p95 = lum.begin() + std::ptrdiff_t(0.95 * double(lum.size() - 1));
    std::nth_element(lum.begin(), p95, lum.end());
    return *p95 > 0.8f ? -std::log2(*p95 / 0.8f) : 0.f;
}
#endif

// Per configuration and path length k: every technique's error at the end of the budget
// (mean over the runs), the best marked with '*'.
void printTechniqueTable(const std::string& label, const std::vector<std::vector<Checkpoint>>& finals) {
    std::map<std::pair<int, int>, std::pair<double, int>> acc;  // (k, s) -> (sum relMSE, runs)
    for (const auto& run : finals)
        for (const Checkpoint& c : run)
            for (const TechniqueError& t : c.techniques) {
                auto& a = acc[{t.st.k(), t.st.s}];
                a.first += t.error.relMse;
                a.second += 1;
            }
    if (acc.empty()) return;
    std::printf("%s: relMSE of each unweighted technique image against the reference's length-k part (* best)\n",
                label.c_str());
    int k = -1;
    double best = INFINITY;
    std::string line;
    auto flush = [&] {
        if (k >= 0) std::printf("  k=%d:%s\n", k, line.c_str());
    };
    std::vector<std::tuple<int, int, double>> rows;
    for (const auto& [key, a] : acc) rows.emplace_back(key.first, key.second, a.first / a.second);
    for (size_t i = 0; i < rows.size(); ++i) {
        auto [kk, s, e] = rows[i];
        if (kk != k) {
            flush();
            k = kk;
            line.clear();
            best = INFINITY;
            for (size_t j = i; j < rows.size() && std::get<0>(rows[j]) == kk; ++j)
                best = std::min(best, std::get<2>(rows[j]));
        }
        line += "  (" + std::to_string(s) + "," + std::to_string(kk + 1 - s) + ") " + fmt("%.2e", e) +
                (e == best ? "*" : " ");
    }
    flush();
}

std::string budgetText(const RenderOptions& o) {
    return o.seconds > 0 ? fmt("%.3g s", o.seconds) : std::to_string(o.spp) + " spp";
}

// The CSV files written while the runs go: every run's checkpoints, and (--per-technique) every technique's error.
struct RunFiles {
    std::string csvPath;
    std::ofstream csv, techniques;
};

// One run's checkpoints as CSV rows.
void writeRunRows(RunFiles& files, const std::string& label, int run, uint64_t seed, const ConvergenceRun& r) {
    for (size_t i = 0; i < r.points.size(); ++i) {
        const Checkpoint& p = r.points[i];
        files.csv << label << "," << run << "," << seed << "," << i << "," << p.seconds << "," << p.spp << ","
                  << p.error.relMse << "," << p.error.rmse << "," << p.error.mape << "," << p.error.mse << "\n";
        for (const TechniqueError& t : p.techniques)
            files.techniques << label << "," << run << "," << i << "," << p.seconds << "," << p.spp << "," << t.st.k()
                             << "," << t.st.s << "," << t.st.t << "," << t.error.relMse << "," << t.error.rmse << ","
                             << t.error.mape << "\n";
    }
}

// What the table and the pictures need of one configuration's runs.
struct ConfigOutcome {
    ConvergenceSeries series;
    std::vector<std::vector<Checkpoint>> finals;  // --per-technique: each run's last checkpoint
    ConvergenceRun first;                         // run 0, for the equal-time sheet
    SampleCounters total;
};

// Every run of one configuration, with its progress: every checkpoint on a terminal, the end of each run otherwise.
// The progress line: configuration and run, the share of all runs done.
struct ConvergeProgress {
    ProgressLine line;
    int config = 0, configs = 0;
};

ConfigOutcome runConfiguration(const ConvergeOptions& co, const Scene& scene, const ConvergenceConfig& cfg,
                               const ReferenceImages& ref, const ConvergenceBudget& budget, RunFiles& files,
                               ConvergeProgress& progress) {
    const RenderOptions& o = co.render;
    TechniquePlan plan(scene, o.settings.maxLength, techniqueMask(cfg.settings));
    for (int k : plan.uncoveredLengths())
        std::fprintf(stderr, "pathlab: warning: %s samples no path of length k=%d: its light is missing (bias)\n",
                     cfg.label.c_str(), k);
    std::vector<ConvergenceRun> runs;
    ConfigOutcome out;
    for (int run = 0; run < co.runs; ++run) {
        ConvergenceRunOptions ro;
        ro.threads = o.threads;
        ro.perTechnique = co.perTechnique;
        const int unit = progress.config * co.runs + run, units = progress.configs * co.runs;
        double relMse = -1;  // at the last checkpoint
        ro.onCheckpoint = [&relMse](const Checkpoint& cp) { relMse = cp.error.relMse; };
        ro.onIteration = [&, unit, units](double seconds, uint64_t spp) {
            if (!progress.line.drawing()) return;
            const double inRun = budget.seconds > 0 ? seconds / budget.seconds : double(spp) / budget.spp;
            char what[160];
            std::snprintf(what, sizeof what, "converge %s (%d/%d) run %d/%d: %llu spp", cfg.label.c_str(),
                          progress.config + 1, progress.configs, run + 1, co.runs, (unsigned long long)spp);
            std::string text = what;
            if (relMse >= 0) {
                std::snprintf(what, sizeof what, ", relMSE %.3e", relMse);
                text += what;
            }
            progress.line.show((unit + std::min(1.0, inRun)) / units, text);
        };
        const uint64_t seed = o.settings.seed + uint64_t(run);
        ConvergenceRun r = runConvergence(scene, cfg, ref, budget, seed, ro);
        writeRunRows(files, cfg.label, run, seed, r);
        out.total.nan += r.counters.nan;
        out.total.inf += r.counters.inf;
        out.total.negative += r.counters.negative;
        runs.push_back(std::move(r));
    }
    progress.line.finish();
    out.series = summarise(cfg.label, runs);
    if (co.perTechnique)
        for (const ConvergenceRun& r : runs)
            if (!r.points.empty()) out.finals.push_back({r.points.back()});
    out.first = std::move(runs[0]);
    return out;
}

void writeSummary(const std::string& outDir, const std::vector<ConfigOutcome>& outcomes) {
    std::ofstream sum(outDir + "/summary.csv");
    sum << "config,checkpoint,seconds,spp,relmse_mean,relmse_sd,relmse_min,relmse_max,rmse_mean,mape_mean,efficiency\n";
    for (const ConfigOutcome& c : outcomes)
        for (const SeriesPoint& p : c.series.points)
            sum << c.series.label << "," << p.checkpoint << "," << p.seconds << "," << p.spp << "," << p.relMse << ","
                << p.relMseSd << "," << p.relMseMin << "," << p.relMseMax << "," << p.rmse << "," << p.mape << ","
                << p.efficiency << "\n";
    if (!sum) throw std::runtime_error(outDir + "/summary.csv: cannot write");
}

// The table, at the end of the budget (means over the runs).
void printTable(const ConvergeOptions& co, const Scene& scene, const ReferenceImages& ref,
                const std::vector<ConfigOutcome>& outcomes) {
    const RenderOptions& o = co.render;
    std::printf("%s, %s per run, %d runs; reference: %s\n", scene.name.c_str(), budgetText(o).c_str(), co.runs,
                ref.source.c_str());
    std::printf(
        "relMSE = mean (x-ref)^2/(ref^2+eps), MAPE = mean |x-ref|/(ref+eps), eps = %.2g; efficiency = 1/(relMSE * "
        "seconds)\n",
        kErrorEpsilon);
    std::printf("%-26s %8s %8s %12s %10s %10s %10s %12s %7s %s\n", "config", "spp", "seconds", "relMSE", "+-sd", "RMSE",
                "MAPE", "efficiency", "slope", "nan/inf/neg");
    for (const ConfigOutcome& c : outcomes) {
        const ConvergenceSeries& s = c.series;
        if (s.points.empty()) continue;
        const SeriesPoint& p = s.points.back();
        std::vector<double> xs, ys;
        for (const SeriesPoint& q : s.points) {
            xs.push_back(o.seconds > 0 ? q.seconds : q.spp);
            ys.push_back(q.relMse);
        }
        const double slope = logLogSlope(xs, ys);
        std::printf("%-26s %8.0f %8.2f %12.4e %10.2e %10.4e %10.4e %12.4g %7.2f %llu/%llu/%llu\n", s.label.c_str(),
                    p.spp, p.seconds, p.relMse, p.relMseSd, p.rmse, p.mape, p.efficiency, slope,
                    (unsigned long long)c.total.nan, (unsigned long long)c.total.inf,
                    (unsigned long long)c.total.negative);
    }
    if (ref.relMseFloor > 0)
        std::printf("the reference's own noise adds about %.2e to every relMSE above (its floor)\n", ref.relMseFloor);
    if (co.perTechnique)
        for (const ConfigOutcome& c : outcomes) printTechniqueTable(c.series.label, c.finals);
}

#ifdef PATHLAB_HAVE_GUI
// relMSE against time (or spp), log-log, with the spread of the runs.
std::string writeErrorPlot(const ConvergeOptions& co, const Scene& scene, const std::vector<ConfigOutcome>& outcomes) {
    const RenderOptions& o = co.render;
    viz::LogLogPlot plot;
    plot.title = scene.name + ": error against render time, mean of " + std::to_string(co.runs) + " run" +
                 (co.runs > 1 ? "s" : "") + " (bars: min..max)";
    plot.xLabel = o.seconds > 0 ? "render time [s]" : "samples per pixel";
    plot.yLabel = "relMSE = mean (x-ref)^2/(ref^2+0.01)";
    plot.guideLabel = o.seconds > 0 ? "slope -1 (MSE ~ 1/t)" : "slope -1 (MSE ~ 1/N)";
    for (const ConfigOutcome& c : outcomes) {
        viz::PlotSeries ps;
        ps.label = c.series.label;
        for (const SeriesPoint& p : c.series.points)
            ps.points.push_back({o.seconds > 0 ? p.seconds : p.spp, p.relMse, p.relMseMin, p.relMseMax});
        plot.series.push_back(std::move(ps));
    }
    const std::string path = co.outDir + "/convergence.png";
    viz::writePng(path, viz::renderLogLogPlot(plot, 1100, 720, 2));
    return path;
}

// Each configuration's run 0 next to the reference, with its error heat map.
std::string writeEqualTimeSheet(const ConvergeOptions& co, const Scene& scene, const ReferenceImages& ref,
                                const std::vector<ConfigOutcome>& outcomes) {
    viz::EqualTimeSheet sheet;
    sheet.title = scene.name + ": every configuration after " + budgetText(co.render) + " (run 0), and its error";
    sheet.tone.exposure = std::isnan(co.exposure) ? autoExposure(ref.image) : co.exposure;
    sheet.title += ", exposure " + fmt("%+.1f", sheet.tone.exposure) + " stops";
    sheet.reference.title = "reference";
    sheet.reference.image = ref.image;
    if (co.reference.empty())
        sheet.reference.lines = {"closed form", "exact"};
    else
        sheet.reference.lines = {
            std::filesystem::path(co.reference).filename().string(),
            ref.relMseFloor > 0 ? "noise floor " + fmt("%.2e", ref.relMseFloor) : "no noise estimate"};
    for (const ConfigOutcome& c : outcomes) {
        const ConvergenceRun& r = c.first;
        viz::EqualTimeEntry e;
        e.title = c.series.label;
        e.image = r.image;
        e.error = relativeSquaredError(r.image, ref.image);
        if (!r.points.empty()) {
            const Checkpoint& p = r.points.back();
            e.lines = {std::to_string(p.spp) + " spp in " + fmt("%.2f s", p.seconds),
                       "relMSE " + fmt("%.3e", p.error.relMse), "MAPE " + fmt("%.3e", p.error.mape)};
        }
        sheet.entries.push_back(std::move(e));
    }
    const std::string path = co.outDir + "/equal_time.png";
    viz::writePng(path, viz::renderEqualTimeSheet(sheet, 1));
    return path;
}
#endif

// The two pictures (built with viz/ only).
void writePictures(const ConvergeOptions& co, const Scene& scene, const ReferenceImages& ref,
                   const std::vector<ConfigOutcome>& outcomes, const std::string& csvPath) {
    const RenderOptions& o = co.render;
#ifdef PATHLAB_HAVE_GUI
    viz::HeadlessContext context;  // throws with the reason when there is no OpenGL
    const std::string plotPath = writeErrorPlot(co, scene, outcomes);
    const std::string sheetPath = writeEqualTimeSheet(co, scene, ref, outcomes);
    if (!o.quiet)
        std::printf("wrote %s, %s/summary.csv, %s, %s\n", csvPath.c_str(), co.outDir.c_str(), plotPath.c_str(),
                    sheetPath.c_str());
#else
    (void)scene, (void)ref, (void)outcomes;
    std::fprintf(stderr,
                 "pathlab: warning: built without viz/ (PATHLAB_GUI=OFF): no convergence.png or equal_time.png\n");
    if (!o.quiet) std::printf("wrote %s, %s/summary.csv\n", csvPath.c_str(), co.outDir.c_str());
#endif
}

// The output directory and the CSV files, with their headers; the announcement in between.
void openRunFiles(RunFiles& files, const ConvergeOptions& co, const Scene& scene, size_t configs,
                  const ReferenceImages& ref) {
    std::error_code ec;
    std::filesystem::create_directories(co.outDir, ec);
    if (ec || !std::filesystem::is_directory(co.outDir))
        throw std::runtime_error(co.outDir + ": cannot create the output directory");
    files.csvPath = co.outDir + "/convergence.csv";
    files.csv.open(files.csvPath);
    if (!files.csv) throw std::runtime_error(files.csvPath + ": cannot write");
    if (!co.render.quiet)
        std::fprintf(stderr, "converge %s: %zu configurations x %d runs x %s against %s (relMSE floor %.2e)\n",
                     scene.name.c_str(), configs, co.runs, budgetText(co.render).c_str(), ref.source.c_str(),
                     ref.relMseFloor);
    files.csv << "config,run,seed,checkpoint,seconds,spp,relmse,rmse,mape,mse\n";
    if (co.perTechnique) {
        files.techniques.open(co.outDir + "/techniques.csv");
        if (!files.techniques) throw std::runtime_error(co.outDir + "/techniques.csv: cannot write");
        files.techniques << "config,run,checkpoint,seconds,spp,k,s,t,relmse,rmse,mape\n";
    }
}

}  // namespace

int convergeCommand(const ConvergeOptions& co) {
    const RenderOptions& o = co.render;
    scenes::LoadOptions lo;
    lo.width = o.width;
    lo.height = o.height;
    lo.camera = o.camera;
    lo.defaultLight = !o.noDefaultLight;
    Scene scene = scenes::loadScene(o.scene, lo);
    const int K = o.settings.maxLength;
    const std::vector<ConvergenceConfig> configs = parseConfigurations(co.algos, o.settings);
    const ReferenceImages ref = loadReferenceFor(co, scene, K);
    RunFiles files;
    openRunFiles(files, co, scene, configs.size(), ref);
    ConvergenceBudget budget;
    budget.seconds = o.seconds;
    budget.spp = o.seconds > 0 ? 0 : uint64_t(o.spp);
    budget.checkpoints = co.checkpoints;
    std::vector<ConfigOutcome> outcomes;
    ConvergeProgress progress{ProgressLine(!o.quiet)};
    progress.configs = int(configs.size());
    for (const ConvergenceConfig& cfg : configs) {
        outcomes.push_back(runConfiguration(co, scene, cfg, ref, budget, files, progress));
        ++progress.config;
    }
    if (!files.csv) throw std::runtime_error(files.csvPath + ": cannot write");
    writeSummary(co.outDir, outcomes);
    printTable(co, scene, ref, outcomes);
    writePictures(co, scene, ref, outcomes, files.csvPath);
    return 0;
}

Subcommand addConvergeCommand(CLI::App& cli) {
    struct Options {
        RenderFlags flags;
        ConvergeOptions converge;
    };
    auto opt = std::make_shared<Options>();
    RenderOptions& o = opt->flags.options;
    ConvergeOptions& c = opt->converge;
    CLI::App* converge = cli.add_subcommand("converge", "error against time of several algorithms at equal time");
    converge->add_option("--scene", o.scene, "built-in scene name or .gltf/.glb file")->capture_default_str();
    converge->add_option("--camera", o.camera, "glTF scenes: name of the camera (or its node) to render from");
    converge->add_option("--reference", c.reference,
                         "REF.exr from 'pathlab reference' (default: the scene's closed form)");
    converge
        ->add_option("--algos", c.algos,
                     "configurations: pt, lt, bpt, ppm, bpm, vcm[:balance|power|uniform|rr|explicit|sobol|mask=LIST]")
        ->capture_default_str();
    auto* time = converge->add_option("--time", o.seconds, "wall-clock seconds per run and configuration")
                     ->check(CLI::PositiveNumber);
    converge->add_option("--spp", o.spp, "samples per pixel per run instead of --time (reproducible)")
        ->check(CLI::Range(1, 1 << 30))
        ->excludes(time);
    converge->add_option("--runs", c.runs, "independent runs (seeds) per configuration")
        ->check(CLI::Range(1, 1000))
        ->capture_default_str();
    converge->add_option("--checkpoints", c.checkpoints, "geometrically spaced checkpoints per run")
        ->check(CLI::Range(1, 40))
        ->capture_default_str();
    converge->add_option("--out", c.outDir, "output directory: convergence.csv, convergence.png, equal_time.png")
        ->required()
        ->check(outputPath());
    converge->add_option("--max-length", o.settings.maxLength, "maximum path length k (segments)")
        ->check(CLI::Range(1, 100000))
        ->capture_default_str();
    converge->add_option("--size", opt->flags.size, "image size WxH (default: the scene's)");
    converge->add_option("--seed", o.settings.seed, "seed of run 0 (run r uses seed + r)")->capture_default_str();
    converge->add_option("--threads", o.threads, "worker threads (0 = all cores)")->check(CLI::Range(0, 1024));
    converge->add_option("--exposure", c.exposure,
                         "exposure of the equal-time sheet in stops (default: the reference's 95th percentile at 0.8)");
    converge->add_flag("--rr", o.settings.russianRoulette, "Russian roulette in every configuration");
    converge
        ->add_option("--connection-rr", o.settings.connectionRoulette,
                     "connection roulette (F x the mean pixel value) in every configuration")
        ->check(CLI::Range(0.0, 100.0));
    addNoDefaultLightFlag(*converge, o);
    converge->add_flag("--per-technique", c.perTechnique,
                       "also the error of every unweighted (s,t) image (techniques.csv)");
    converge->add_flag("--quiet", o.quiet, "print only the table");
    return {converge, [opt, converge] {
                ConvergeOptions co = opt->converge;
                co.render = resolveRenderFlags(opt->flags);
                const bool sppGiven = converge->get_option("--spp")->count() > 0;
                if (co.render.seconds <= 0 && !sppGiven)
                    throw std::invalid_argument("converge: give --time SECONDS (or --spp N)");
                if (!sppGiven) co.render.spp = 0;
                return convergeCommand(co);
            }};
}

}  // namespace pl::app
