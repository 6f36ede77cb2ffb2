// `pathlab stress [--long]`: every scene of assets/scenes/stress/ with what
// it must show. For each case and algorithm (analysis/sample_audit.h):
//   - NaN, Inf and negative sample counts: must be 0;
//   - the largest single weighted sample contribution (reported);
//   - max |sum_j w_j - 1| over the techniques of each replayed path, and max
//     |w used (recursive) - w explicit|: must be <= 1e-6;
//   - the spread of the technique densities in decades (reported: beyond 38
//     a float could not hold the pdf ratios);
//   - the error: against the closed form (analysis/analytic_reference.h),
//     or the agreement of the independent algorithms with each other.
// Error test, per block of 4x4 pixels (RGB averaged): z = (a - b) / sqrt(se_a^2 +
// se_b^2 + (f b)^2) (each configuration its own seed, so a and b are independent) with the standard errors of the block means over
// iterations (sample_audit.h; the closed form has se 0) and a relative
// floor f for float rounding (1e-4; 1e-3 where the case says why); it
// passes when the mean z^2 over blocks is <= 2 (1 for a correct estimator
// with exact standard errors) and the aggregate sum(a - b) / sqrt(sum of
// the variances) is within +-5. Light tracing is left out of the comparison
// where its samples cannot reach the view in any reasonable time (said so).
// Exit status 1 when a case fails. The short mode (CI, ctest "stress") runs
// in under a minute on 2 cores; --long (a benchmark, about 4 minutes)
// renders 8x the samples and runs BPT on the 1000-segment furnace too.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <optional>
#include <sstream>
#include <stdexcept>
#include "analysis/analytic_reference.h"
#include "analysis/convergence.h"
#include "analysis/sample_audit.h"
#include "convergence_commands.h"
#include "io/image_file.h"
#include "progress_line.h"
#include "scenes/scene_library.h"
#include "subcommands.h"

namespace pl::app {

namespace {

constexpr double kWeightTolerance = 1e-6;
constexpr double kMeanZ2Limit = 2.0, kAggregateZLimit = 5.0;
// Blocks of up to 4 x 4 pixels, at least 64 of them.
int blockSize(int w, int h) { return std::clamp(int(std::sqrt(double(w) * h / 64.0)), 1, 4); }

struct StressConfig {
    std::string label;
    RenderSettings settings;
    int recordStride = 7;  // replay every 7th sample's path record (0: none; K = 1000 BPT would need GBs)
    bool longOnly = false;
    bool compared = true;  // part of the error check (else only the sample audit, for the reason `why`)
    std::string why;
    int sppScale = 1;  // light tracing: cheap samples, most of them miss the view
    int fixedSpp = 0;  // > 0: this many in both modes (BPT over 1000 segments: 5e5 connections a sample)
};

struct StressCase {
    std::string name;
    bool closedForm = true;  // else: the algorithms must agree
    int spp = 16;            // short mode; --long: 8x
    std::vector<StressConfig> configs;
    double relFloor = 1e-4;  // relative error allowed on top of the noise (float rounding)
};

StressConfig config(const std::string& label, Algorithm a, MisHeuristic h, int maxLength) {
    StressConfig c;
    c.label = label;
    c.settings.algorithm = a;
    c.settings.heuristic = h;
    c.settings.maxLength = maxLength;
    c.settings.seed = 1234;
    return c;
}
std::vector<StressConfig> ptLtBpt(int maxLength) {
    std::vector<StressConfig> c = {config("pt", Algorithm::PT, MisHeuristic::Power, maxLength),
                                   config("lt", Algorithm::LT, MisHeuristic::Power, maxLength),
                                   config("bpt:power", Algorithm::BPT, MisHeuristic::Power, maxLength)};
    c[1].sppScale = 8;
    return c;
}

std::vector<StressCase> stressCases() {
    std::vector<StressCase> cs;
    auto add = [&](std::string name, bool closed, int spp, std::vector<StressConfig> cfgs) {
        StressCase c;
        c.name = std::move(name);
        c.closedForm = closed;
        c.spp = spp;
        c.configs = std::move(cfgs);
        // Independent random numbers per configuration: with one seed PT and BPT would share
        // their eye subpaths, and the agreement test would be looser than its z says.
        for (size_t i = 0; i < c.configs.size(); ++i) c.configs[i].settings.seed = 1234 + 7919 * uint64_t(i);
        cs.push_back(std::move(c));
        return &cs.back();
    };
    // Light tracing cannot reach some views in any reasonable time: audited, not compared.
    auto ltAuditOnly = [](std::vector<StressConfig> c, const char* why) {
        for (StressConfig& x : c)
            if (x.settings.algorithm == Algorithm::LT) {
                x.compared = false;
                x.why = why;
            }
        return c;
    };
    add("tiny-bright-light", true, 128, ptLtBpt(4));
    add("huge-dim-light", true, 128, ptLtBpt(4));
    add("light-near-wall", true, 128,
        ltAuditOnly(ptLtBpt(4), "the camera sees a patch of the light 1e-3 wide, about 1e-7 of its area"));
    add("grazing-light", true, 64,
        ltAuditOnly(ptLtBpt(4), "the view receives the light emitted within 2e-4 rad of the horizon, 1e-4 of it"));
    add("grazing-camera", true, 64, ltAuditOnly(ptLtBpt(4), "the view is a strip of the plane 1e-2 wide"))->relFloor =
        1e-3;  // float camera rays resolve a 1e-4 rad grazing angle to about 1e-3 of it
    add("phong-near-mirror", false, 128,
        ltAuditOnly(ptLtBpt(4), "a pinhole is reached through a lobe 3e-3 rad wide only by chance"));
    add("phong-near-diffuse", false, 128, ptLtBpt(4));
    add("corner", false, 128, ptLtBpt(6));
    {
        std::vector<StressConfig> f = {config("pt", Algorithm::PT, MisHeuristic::Power, 1000),
                                       config("lt", Algorithm::LT, MisHeuristic::Power, 1000),
                                       config("bpt:power K=100", Algorithm::BPT, MisHeuristic::Power, 100),
                                       config("bpt:power", Algorithm::BPT, MisHeuristic::Power, 1000)};
        f[0].recordStride = 509;  // a PT record of a 1000-segment path holds 2000 techniques of 1000 densities
        f[1].recordStride = 13;
        f[2].recordStride = 31;
        f[3].recordStride = 0;
        f[3].longOnly = true;
        f[3].fixedSpp = 8;
        add("furnace-albedo-0.999", true, 16, f);
    }
    for (const char* s : {"scale-1e-4-plane", "scale-1e4-plane"}) add(s, true, 256, ptLtBpt(4));
    for (const char* s : {"scale-1e-4-furnace", "scale-1e4-furnace"}) add(s, true, 32, ptLtBpt(5));
    add("translated-1e6-plane", true, 256, ptLtBpt(4))->relFloor =
        1e-3;  // vertices in steps of 1/16: 6e-5 of the scene
    add("translated-1e6-furnace", true, 32, ptLtBpt(5))->relFloor = 1e-3;
    {
        std::vector<StressConfig> w = {config("pt", Algorithm::PT, MisHeuristic::Power, 60),
                                       config("bpt:power", Algorithm::BPT, MisHeuristic::Power, 60),
                                       config("lt", Algorithm::LT, MisHeuristic::Power, 60)};
        w[2].compared = false;
        w[2].why = "light subpaths from the sky almost never enter the wedge";
        w[1].recordStride = 11;
        add("specular-wedge", false, 64, w);
    }
    return cs;
}

struct Comparison {
    double meanZ2 = 0, aggregateZ = 0, maxZ = 0;
    int worstBlock = 0;
    bool pass() const { return meanZ2 <= kMeanZ2Limit && std::abs(aggregateZ) <= kAggregateZLimit; }
};
// z-scores of the blocks of a against those of b (a closed form when seB is null: se 0).
// `largest`: the largest single contribution of either render. A block mean cannot be
// resolved better than one such sample: a rare event (a hit on the rim of a light) that
// never happened in a block leaves its standard error too small otherwise.
Comparison compare(const BlockStatistics& a, const std::vector<double>& b, const BlockStatistics* seB, double relFloor,
                   double largest) {
    Comparison c;
    double diffSum = 0, varSum = 0;
    for (int i = 0; i < a.count(); ++i) {
        const double va = a.mean(i), vb = b[size_t(i)], sa = a.standardError(i), sb = seB ? seB->standardError(i) : 0.0;
        const double one = largest / (double(a.iterations) * a.pixels(i));
        const double var = sa * sa + sb * sb + (relFloor * vb) * (relFloor * vb) + one * one + 1e-30;
        const double z = (va - vb) / std::sqrt(var);
        c.meanZ2 += z * z;
        if (std::abs(z) > c.maxZ) {
            c.maxZ = std::abs(z);
            c.worstBlock = i;
        }
        diffSum += va - vb;
        varSum += var;
    }
    c.meanZ2 /= double(std::max(a.count(), 1));
    c.aggregateZ = diffSum / std::sqrt(varSum);
    return c;
}
std::vector<double> means(const BlockStatistics& s) {
    std::vector<double> out(size_t(s.count()));
    for (int i = 0; i < s.count(); ++i) out[size_t(i)] = s.mean(i);
    return out;
}

void printWorst(const BlockStatistics& b, const Comparison& c) {
    const int x = (c.worstBlock % b.columns) * b.size, y = (c.worstBlock / b.columns) * b.size;
    std::printf("      worst block: pixels x %d..%d, y %d..%d, z = %.1f\n", x, std::min(x + b.size, b.width) - 1, y,
                std::min(y + b.size, b.height) - 1, c.maxZ);
}

struct ConfigResult {
    StressConfig config;
    int spp = 0;
    SampleAudit audit;
    Image image;
    BlockStatistics blocks;
    double seconds = 0;
};

std::string stressDir() {
    const std::string assets = scenes::assetsDir();
    if (assets.empty()) throw std::runtime_error("cannot find the assets directory (set PATHLAB_ASSETS)");
    return assets + "/scenes/stress";
}

// The cases named by --only, in that order.
std::vector<StressCase> chooseCases(const std::vector<StressCase>& cases, const std::string& only) {
    std::vector<StressCase> chosen;
    std::stringstream ss(only);
    std::string name;
    while (std::getline(ss, name, ',')) {
        auto it = std::find_if(cases.begin(), cases.end(), [&](const StressCase& c) { return c.name == name; });
        if (it == cases.end())
            throw std::invalid_argument("--only: unknown stress case '" + name + "' (see pathlab stress --list)");
        chosen.push_back(*it);
    }
    return chosen;
}

int configSpp(const StressCase& c, const StressConfig& cfg, const StressOptions& o) {
    return cfg.fixedSpp > 0 ? cfg.fixedSpp : (o.longMode ? 8 * c.spp : c.spp) * cfg.sppScale;
}

// The progress line: the configuration being rendered, the share of all samples done.
struct StressProgress {
    ProgressLine line;
    double done = 0, total = 0;  // samples per pixel over all configurations to run
    int config = 0, configs = 0;
};

// One configuration rendered with the sample audit.
ConfigResult renderAudited(const Scene& scene, const StressCase& c, const StressConfig& cfg, const StressOptions& o) {
    ConfigResult r;
    r.config = cfg;
    r.spp = configSpp(c, cfg, o);
    BidirectionalIntegrator integ(scene, cfg.settings);
    Film film(scene.camera.width(), scene.camera.height(), &integ.plan(), false);
    auto t0 = std::chrono::steady_clock::now();
    r.blocks = BlockStatistics(film.width(), film.height(), blockSize(film.width(), film.height()));
    r.audit = auditedRender(integ, film, 0, r.spp, cfg.recordStride, o.threads, &r.blocks);
    r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    r.image = film.image();
    return r;
}

// The table's columns of one configuration that come from the closed form ("-" without one).
struct ClosedFormCheck {
    std::string relMse = "-", meanZ2 = "-", aggregateZ = "-";
    std::optional<Comparison> failed;  // the comparison, when it failed
};

ClosedFormCheck checkClosedForm(const StressCase& c, const ConfigResult& r, const AnalyticReference& analytic) {
    ClosedFormCheck check;
    const Image ref = analytic.image(r.config.settings.maxLength);
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.3e", errorMetrics(r.image, ref).relMse);
    check.relMse = buf;
    if (!r.config.compared) return check;
    Comparison cmp = compare(r.blocks, r.blocks.blockMeans(ref), nullptr, c.relFloor, r.audit.largest);
    std::snprintf(buf, sizeof buf, "%.2f", cmp.meanZ2);
    check.meanZ2 = buf;
    std::snprintf(buf, sizeof buf, "%+.2f", cmp.aggregateZ);
    check.aggregateZ = buf;
    if (!cmp.pass()) check.failed = cmp;
    return check;
}

void printRow(const ConfigResult& r, const ClosedFormCheck& check, bool ok) {
    const SampleAudit& a = r.audit;
    char st[24];
    std::snprintf(st, sizeof st, "(%d,%d)", a.largestAt.s, a.largestAt.t);
    char dev[2][16];
    if (a.auditedPaths) {
        std::snprintf(dev[0], 16, "%.1e", a.weightSumDeviation);
        std::snprintf(dev[1], 16, "%.1e", a.recursiveDeviation);
    } else {
        std::snprintf(dev[0], 16, "not run");
        std::snprintf(dev[1], 16, "not run");
    }
    std::printf("   %-16s %5d %4llu %4llu %4llu %11.4g %-7s %9s %9s %7.1f %10s %7s %7s  %s (%.1f s)\n",
                r.config.label.c_str(), r.spp, (unsigned long long)a.nan, (unsigned long long)a.inf,
                (unsigned long long)a.negative, a.largest, st, dev[0], dev[1], a.densityDecades, check.relMse.c_str(),
                check.meanZ2.c_str(), check.aggregateZ.c_str(), ok ? "ok" : "FAIL", r.seconds);
    if (!r.config.compared)
        std::printf("      (%s: audited only, not compared: %s)\n", r.config.label.c_str(), r.config.why.c_str());
    if (check.failed) printWorst(r.blocks, *check.failed);
    std::fflush(stdout);
}

// --images: the render (and, with the case's first configuration, the closed form) as EXR.
void writeCaseImages(const StressOptions& o, const StressCase& c, const StressConfig& cfg, const ConfigResult& r,
                     const std::optional<AnalyticReference>& analytic) {
    std::string label = cfg.label;
    std::replace(label.begin(), label.end(), ' ', '_');
    std::replace(label.begin(), label.end(), ':', '_');
    writeImage(o.imagesDir + "/" + c.name + "_" + label + ".exr", r.image);
    if (analytic && &cfg == &c.configs.front())
        writeImage(o.imagesDir + "/" + c.name + "_closed_form.exr", analytic->image(cfg.settings.maxLength));
}

// Agreement of the independent algorithms, pair by pair.
bool algorithmsAgree(const StressCase& c, const std::vector<ConfigResult>& results) {
    bool ok = true;
    for (size_t i = 0; i < results.size(); ++i)
        for (size_t j = i + 1; j < results.size(); ++j) {
            if (!results[i].config.compared || !results[j].config.compared) continue;
            Comparison cmp = compare(results[i].blocks, means(results[j].blocks), &results[j].blocks, c.relFloor,
                                     std::max(results[i].audit.largest, results[j].audit.largest));
            const ErrorMetrics e = errorMetrics(results[i].image, results[j].image);
            std::printf("   agreement %s ~ %s: relMSE %.3e, mean z^2 %.2f, aggregate z %+.2f, max |z| %.1f  %s\n",
                        results[i].config.label.c_str(), results[j].config.label.c_str(), e.relMse, cmp.meanZ2,
                        cmp.aggregateZ, cmp.maxZ, cmp.pass() ? "ok" : "FAIL");
            if (!cmp.pass()) printWorst(results[i].blocks, cmp);
            ok = ok && cmp.pass();
        }
    return ok;
}

// One case: every configuration audited, then checked against the closed form or each other. True when it passes.
bool runCase(const StressCase& c, const std::string& dir, const StressOptions& o, StressProgress& progress) {
    const std::string file = dir + "/" + c.name + ".gltf";
    Scene scene = scenes::loadScene(file);
    std::printf("\n== %s: %s\n", c.name.c_str(), scene.description.c_str());
    std::optional<AnalyticReference> analytic;
    if (c.closedForm) {
        analytic = AnalyticReference::detect(scene);
        if (!analytic) throw std::runtime_error(file + ": expected a closed form, but the scene has none");
        std::printf("   closed form: %s\n", analytic->description().c_str());
    }
    std::printf("   %-16s %5s %4s %4s %4s %11s %-7s %9s %9s %7s %10s %7s %7s  %s\n", "config", "spp", "nan", "inf",
                "neg", "largest", "(s,t)", "|sum-1|", "|rec-exp|", "decades", "relMSE", "z^2", "z_sum", "result");
    bool caseOk = true;
    std::vector<ConfigResult> results;
    for (const StressConfig& cfg : c.configs) {
        if (cfg.longOnly && !o.longMode) continue;
        progress.line.show(progress.done / progress.total,
                           "stress " + c.name + ": " + cfg.label + " (" + std::to_string(++progress.config) + "/" +
                               std::to_string(progress.configs) + ")",
                           true);
        ConfigResult r = renderAudited(scene, c, cfg, o);
        progress.done += r.spp;
        progress.line.finish();
        const SampleAudit& a = r.audit;
        bool ok = a.finite() && a.weightSumDeviation <= kWeightTolerance && a.recursiveDeviation <= kWeightTolerance;
        const ClosedFormCheck check = analytic ? checkClosedForm(c, r, *analytic) : ClosedFormCheck{};
        ok = ok && !check.failed;
        printRow(r, check, ok);
        if (!o.imagesDir.empty()) writeCaseImages(o, c, cfg, r, analytic);
        caseOk = caseOk && ok;
        results.push_back(std::move(r));
    }
    if (!c.closedForm) caseOk = algorithmsAgree(c, results) && caseOk;
    std::printf("   %s: %s\n", c.name.c_str(), caseOk ? "ok" : "FAILED");
    return caseOk;
}

}  // namespace

int stressCommand(const StressOptions& o) {
    std::vector<StressCase> cases = stressCases();
    if (o.list) {
        for (const StressCase& c : cases) {
            Scene sc = scenes::loadScene(stressDir() + "/" + c.name + ".gltf", 8, 8);
            std::printf("%-24s %s\n", c.name.c_str(), sc.description.c_str());
            std::string configs;
            for (const StressConfig& cfg : c.configs) {
                StressOptions shortMode, longMode;
                longMode.longMode = true;
                configs += (configs.empty() ? "" : ", ") + cfg.label + " " +
                           (cfg.longOnly ? "--long only, " + std::to_string(configSpp(c, cfg, longMode))
                                         : std::to_string(configSpp(c, cfg, shortMode)) + " (--long " +
                                               std::to_string(configSpp(c, cfg, longMode)) + ")") +
                           " spp";
            }
            std::printf("%-24s %s\n", "", configs.c_str());
        }
        return 0;
    }
    if (!o.only.empty()) cases = chooseCases(cases, o.only);
    const std::string dir = stressDir();
    if (!o.imagesDir.empty()) {
        std::error_code ec;
        std::filesystem::create_directories(o.imagesDir, ec);
        if (ec) throw std::runtime_error(o.imagesDir + ": cannot create the directory");
    }
    int failed = 0;
    std::printf(
        "pathlab stress (%s mode): %zu cases; limits: NaN/Inf/negative = 0, |sum w - 1| and |w_rec - w_exp| <= %g, "
        "mean z^2 <= %g, |aggregate z| <= %g\n",
        o.longMode ? "long" : "short", cases.size(), kWeightTolerance, kMeanZ2Limit, kAggregateZLimit);
    StressProgress progress{ProgressLine(true)};
    for (const StressCase& c : cases)
        for (const StressConfig& cfg : c.configs)
            if (!cfg.longOnly || o.longMode) progress.total += configSpp(c, cfg, o), ++progress.configs;
    for (const StressCase& c : cases)
        if (!runCase(c, dir, o, progress)) ++failed;
    std::printf("\npathlab stress: %zu cases, %d failed\n", cases.size(), failed);
    return failed ? 1 : 0;
}

Subcommand addStressCommand(CLI::App& cli) {
    auto o = std::make_shared<StressOptions>();
    CLI::App* stress =
        cli.add_subcommand("stress", "run the stress suite (assets/scenes/stress): exit 1 when a case fails");
    stress->add_flag("--long", o->longMode, "8x the samples, and BPT on the 1000-segment furnace (a benchmark)");
    stress->add_option("--only", o->only, "comma-separated case names");
    stress->add_flag("--list", o->list, "list the cases and what each must show");
    stress->add_option("--images", o->imagesDir,
                       "also write every render (and closed form) as EXR into this directory");
    stress->add_option("--threads", o->threads, "worker threads (0 = all cores)")->check(CLI::Range(0, 1024));
    return {stress, [o] { return stressCommand(*o); }};
}

}  // namespace pl::app
