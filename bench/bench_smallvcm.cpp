// pathlab-bench: throughput, peak memory and ray rate on SmallVCM's scene 1
// (512x512, max length 10), against SmallVCM itself (--smallvcm PATH, run in
// the same call, alternating with PathLab's runs) or, without it, against
// SmallVCM figures stored from an earlier run. SmallVCM always uses Russian
// roulette, so the comparable rows are the "--rr" ones. Every PathLab
// configuration runs in its own child process so that its peak memory is its own.
#include <unistd.h>
#include <CLI/CLI.hpp>
#include <cstdio>
#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>
#include "analysis/error_metrics.h"
#include "cpu_affinity.h"
#include "equal_time.h"
#include "io/image_file.h"
#include "pathlab_run.h"
#include "run_stats.h"
#include "smallvcm_run.h"

using namespace pl;
using namespace pl::bench;

namespace {

// SmallVCM on this project's 2-core machine in a quiet run (BPT: 0.546 s of wall time per iteration).
constexpr const char* kStoredDate = "2026-12-24";
const std::map<std::string, double> kStoredSamplesPerSecond = {{"bpt", 0.480}, {"pt", 1.286}};  // M samples/s
constexpr double kStoredVcmSecondsPerIteration = 0;                                             // not stored
constexpr double kStoredBptPeakMB = 250;

struct Row {
    PathLabConfig config;
    std::string smallvcm;  // SmallVCM's algorithm this row compares with, or empty
};

const std::vector<Row> kRows = {
    {{"bpt --rr", Algorithm::BPT, true, false, true}, "bpt"},
    {{"bpt --rr, technique images", Algorithm::BPT, true, true, false}, "bpt"},
    {{"bpt --rr, technique thumbnails", Algorithm::BPT, true, true, false, 8}, "bpt"},
    {{"bpt --rr, thumbnails + 1 full", Algorithm::BPT, true, true, false, 8, true}, "bpt"},
    {{"pt --rr", Algorithm::PT, true, false, true}, "pt"},
    {{"bpt (no rr)", Algorithm::BPT, false, false, false}, ""},
    {{"bpt (no rr), technique images", Algorithm::BPT, false, true, false}, ""},
    {{"pt (no rr)", Algorithm::PT, false, false, false}, ""},
};

struct Options {
    int spp = 16, threads = 0, runs = 1;
    std::string scene = "cornell-smallvcm", smallvcm, reference, workDir, imageDir;
    std::vector<std::string> rayScenes;
    double equalTime = 0;
    int referenceIterations = 1024;
    // SmallVCM has a fixed seed: a bpt reference would contain its equal-time run's
    // own first iterations (correlated errors), so the default reference is its pt;
    // "pathlab": PathLab's BPT at a seed of its own (equal_time.h).
    std::string referenceAlgorithm = "pt";
    std::vector<std::string> compare;  // images to measure against --reference, nothing rendered
    bool vcm = false;
    std::string sampler = "independent";  // PathLab's, in equal-time mode
    double connectionRoulette = 0.0;      // PathLab's, in equal-time mode
};

std::string formatFraction(double f) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%g", f);
    return buf;
}

std::string cell(const RunStats& s, const char* fmt, int runs) {
    char buf[96];
    std::snprintf(buf, sizeof buf, fmt, s.median);
    std::string out = buf;
    if (runs > 1) {
        char lo[32], hi[32];
        std::snprintf(lo, sizeof lo, fmt, s.min);
        std::snprintf(hi, sizeof hi, fmt, s.max);
        out += std::string(" [") + lo + "-" + hi + "]";
    }
    return out;
}

struct Samples {
    std::map<std::string, std::vector<double>> v;  // series name -> one value per run
    RunStats operator()(const std::string& k) const { return v.count(k) ? runStats(v.at(k)) : RunStats{}; }
    bool has(const std::string& k) const { return v.count(k) > 0; }
};

void smallvcmRun(const Options& o, const std::string& algo, Samples& s) {
    const std::string out = o.workDir + "/smallvcm-" + algo + ".hdr";
    std::fprintf(stderr, "pathlab-bench: smallvcm %s ...\n", algo.c_str());  // progress
    SmallVcmRun r = runSmallVcm(o.smallvcm, algo, o.spp, 0, out, o.threads);
    s.v["smallvcm " + algo + " samples/s"].push_back(double(o.spp) * 512 * 512 / r.wallSeconds * 1e-6);
    s.v["smallvcm " + algo + " s/iteration"].push_back(r.wallSeconds / o.spp);
    s.v["smallvcm " + algo + " peak MB"].push_back(r.peakMB);
}

void pathlabRow(const Options& o, const Row& row, const std::string& scene, Samples& s) {
    std::fprintf(stderr, "pathlab-bench: %s, %s ...\n", scene.c_str(), row.config.name.c_str());  // progress
    PathLabRun r = runPathLab(row.config, scene, o.spp, o.threads);
    const std::string k = scene + "|" + row.config.name;
    s.v[k + " seconds"].push_back(r.seconds);
    s.v[k + " samples/s"].push_back(r.samplesPerSecond * 1e-6);  // M
    s.v[k + " rays/s"].push_back(r.raysPerSecond * 1e-6);
    s.v[k + " peak MB"].push_back(r.peakMB);
    s.v[k + " technique MB"].push_back(r.techniqueMB);
    if (!row.config.bareLoop) return;
    if (r.bareClosest + r.bareShadow != r.rays || r.bareShadow != r.shadowRays)
        throw std::runtime_error("the bare loop traced other counts than the render's");
    s.v[k + " shadow fraction"].push_back(100.0 * double(r.shadowRays) / double(r.rays));
    s.v[k + " bare rays/s"].push_back(r.bareRaysPerSecond * 1e-6);
    s.v[k + " stream rays/s"].push_back(r.streamRaysPerSecond * 1e-6);
    s.v[k + " fraction"].push_back(r.raysPerSecond / r.bareRaysPerSecond);
    s.v[k + " stream fraction"].push_back(r.raysPerSecond / r.streamRaysPerSecond);
    s.v[k + " random rays/s"].push_back(r.randomRaysPerSecond * 1e-6);
    s.v[k + " random fraction"].push_back(r.raysPerSecond / r.randomRaysPerSecond);
}

// One run: PathLab's rows, each SmallVCM algorithm right after the first row comparing with it.
void oneRun(const Options& o, Samples& s) {
    std::map<std::string, bool> done;
    for (const Row& row : kRows) {
        pathlabRow(o, row, o.scene, s);
        if (o.smallvcm.empty() || row.smallvcm.empty() || done[row.smallvcm]) continue;
        smallvcmRun(o, row.smallvcm, s);
        done[row.smallvcm] = true;
    }
    if (o.vcm) {  // vertex connection and merging, both at their default radius schedules
        std::fprintf(stderr, "pathlab-bench: %s, vcm --rr ...\n", o.scene.c_str());  // progress
        const PathLabRun r = runPathLab({"vcm --rr", Algorithm::VCM, true, false, false}, o.scene, o.spp, o.threads);
        s.v["pathlab vcm s/iteration"].push_back(r.seconds / o.spp);
        s.v["pathlab vcm peak MB"].push_back(r.peakMB);
        if (!o.smallvcm.empty()) smallvcmRun(o, "vcm", s);
    }
    for (const std::string& scene : o.rayScenes) pathlabRow(o, kRows[0], scene, s);
    // Ratios within this run (PathLab's and SmallVCM's runs alternate).
    const size_t run = s.v[o.scene + "|" + kRows[0].config.name + " samples/s"].size() - 1;
    for (const Row& row : kRows) {
        if (row.smallvcm.empty()) continue;
        double ours = s.v[o.scene + "|" + row.config.name + " samples/s"][run];
        double theirs = o.smallvcm.empty() ? kStoredSamplesPerSecond.at(row.smallvcm)
                                           : s.v["smallvcm " + row.smallvcm + " samples/s"][run];
        s.v[row.config.name + " ratio"].push_back(ours / theirs);
    }
}

void printThroughput(const Options& o, const Samples& s) {
    std::printf("\n%-30s %-22s %-22s %-22s %-18s %-18s %-20s\n", "configuration", "seconds", "M samples/s", "M rays/s",
                "peak MB", "technique MB", "vs SmallVCM");
    for (const Row& row : kRows) {
        const std::string k = o.scene + "|" + row.config.name;
        std::string ratio = row.smallvcm.empty() ? "" : cell(s(row.config.name + " ratio"), "%.2fx", o.runs);
        std::printf("%-30s %-22s %-22s %-22s %-18s %-18s %-20s\n", row.config.name.c_str(),
                    cell(s(k + " seconds"), "%.2f", o.runs).c_str(), cell(s(k + " samples/s"), "%.3f", o.runs).c_str(),
                    cell(s(k + " rays/s"), "%.2f", o.runs).c_str(), cell(s(k + " peak MB"), "%.0f", o.runs).c_str(),
                    cell(s(k + " technique MB"), "%.1f", o.runs).c_str(), ratio.c_str());
    }
}

void printSmallVcm(const Options& o, const Samples& s) {
    if (o.smallvcm.empty()) {
        std::printf(
            "\nSmallVCM not run (--smallvcm PATH runs it in this call): the ratios above are against its "
            "figures stored from another run on this project's 2-core machine (%s), BPT %.3f and PT %.2f "
            "M samples/s, BPT peak %.0f MB; this machine and its load may differ.\n",
            kStoredDate, kStoredSamplesPerSecond.at("bpt"), kStoredSamplesPerSecond.at("pt"), kStoredBptPeakMB);
        return;
    }
    std::printf("\n%-30s %-22s %-22s %-18s\n", "SmallVCM (wall time)", "s per iteration", "M samples/s", "peak MB");
    for (const char* a : {"bpt", "pt", "vcm"}) {
        const std::string k = std::string("smallvcm ") + a;
        if (!s.has(k + " samples/s")) continue;
        std::printf("%-30s %-22s %-22s %-18s\n", k.c_str(), cell(s(k + " s/iteration"), "%.3f", o.runs).c_str(),
                    cell(s(k + " samples/s"), "%.3f", o.runs).c_str(), cell(s(k + " peak MB"), "%.0f", o.runs).c_str());
    }
}

// VCM: PathLab's time per iteration against SmallVCM's (--vcm).
void printVcm(const Options& o, const Samples& s) {
    const bool theirs = s.has("smallvcm vcm s/iteration");
    const std::string smallvcm = theirs ? cell(s("smallvcm vcm s/iteration"), "%.3f", o.runs)
                                 : o.smallvcm.empty() && kStoredVcmSecondsPerIteration > 0
                                     ? std::to_string(kStoredVcmSecondsPerIteration) + " (stored)"
                                     : "not run (--smallvcm PATH --vcm)";
    const std::string ours = s.has("pathlab vcm s/iteration")
                                 ? cell(s("pathlab vcm s/iteration"), "%.3f", o.runs) + " (peak " +
                                       cell(s("pathlab vcm peak MB"), "%.0f", o.runs) + " MB)"
                                 : "not run (--vcm)";
    std::printf("\nvcm, s per iteration: PathLab %s, SmallVCM %s\n", ours.c_str(), smallvcm.c_str());
}

void printRays(const Options& o, const Samples& s) {
    std::printf(
        "\nrays/s against a bare Embree loop on the same Embree scene (robust mode), the same number of "
        "closest-hit and occlusion rays as the render counted, replayed from the rays of %d recorded "
        "samples (no random numbers, no shading in the loop), oneTBB on the same threads:\n",
        1 << 16);
    std::printf(
        "and against random incoherent rays on the same geometry, the same counts (closest-hit: origins "
        "uniform on the surfaces, uniform directions; occlusion: segments between two such points), the "
        "random numbers generated in the loop, one ray per call (bench/random_ray_loop.h):\n");
    std::printf("%-18s %-12s %-10s %-20s %-20s %-16s %-20s %-16s %-20s %-16s\n", "scene", "config", "shadow %",
                "PathLab M rays/s", "bare 1-ray M rays/s", "fraction", "bare 1M M rays/s", "fraction",
                "random M rays/s", "fraction");
    std::vector<std::pair<std::string, const Row*>> list = {{o.scene, &kRows[0]},
                                                            {o.scene, &kRows[4]}};  // bpt --rr, pt --rr
    for (const std::string& sc : o.rayScenes) list.push_back({sc, &kRows[0]});
    for (auto& [scene, row] : list) {
        const std::string k = scene + "|" + row->config.name;
        if (!s.has(k + " fraction")) continue;
        std::printf("%-18s %-12s %-10s %-20s %-20s %-16s %-20s %-16s %-20s %-16s\n", scene.c_str(),
                    row->config.name.c_str(), cell(s(k + " shadow fraction"), "%.0f", 1).c_str(),
                    cell(s(k + " rays/s"), "%.2f", o.runs).c_str(), cell(s(k + " bare rays/s"), "%.2f", o.runs).c_str(),
                    cell(s(k + " fraction"), "%.2f", o.runs).c_str(),
                    cell(s(k + " stream rays/s"), "%.2f", o.runs).c_str(),
                    cell(s(k + " stream fraction"), "%.2f", o.runs).c_str(),
                    cell(s(k + " random rays/s"), "%.2f", o.runs).c_str(),
                    cell(s(k + " random fraction"), "%.2f", o.runs).c_str());
    }
}

Image loadReference(const Options& o) {
    if (o.referenceAlgorithm == "pathlab") {
        std::printf("reference: PathLab bpt --rr (power, seed %llu), %d samples per pixel ...\n",
                    (unsigned long long)kReferenceSeed, o.referenceIterations);
        std::fflush(stdout);
        Image ref = renderPathLabReference(o.referenceIterations, o.threads);
        if (!o.imageDir.empty()) {
            writeImage(o.imageDir + "/equal-time-reference.pfm", ref);
            std::printf("reference kept: %s/equal-time-reference.pfm (--reference for the next run)\n",
                        o.imageDir.c_str());
        }
        return ref;
    }
    const std::string out = o.workDir + "/smallvcm-reference.hdr";
    std::printf("reference: SmallVCM %s, %d iterations ...\n", o.referenceAlgorithm.c_str(), o.referenceIterations);
    std::fflush(stdout);
    runSmallVcm(o.smallvcm, o.referenceAlgorithm, o.referenceIterations, 0, out);
    if (!o.imageDir.empty()) {  // kept for the next run's --reference
        std::filesystem::copy_file(out, o.imageDir + "/equal-time-reference.hdr",
                                   std::filesystem::copy_options::overwrite_existing);
        std::printf("reference kept: %s/equal-time-reference.hdr (--reference for the next run)\n", o.imageDir.c_str());
    }
    return readImage(out);
}

void runEqualTime(const Options& o, const Image& reference) {
    std::vector<double> ours, theirs, ratio, tOurs, tTheirs, iterations;
    EqualTimeResult last;
    for (int i = 0; i < o.runs; ++i) {
        last = equalTime(o.smallvcm, o.equalTime, availableCpus(), reference, o.workDir, o.threads, o.imageDir,
                         o.sampler == "sobol" ? SamplerKind::Sobol : SamplerKind::Independent, o.connectionRoulette);
        ours.push_back(last.relMsePathLab);
        theirs.push_back(last.relMseSmallVcm);
        ratio.push_back(last.relMsePathLab / last.relMseSmallVcm);
        tOurs.push_back(last.pathlabSeconds);
        tTheirs.push_back(last.smallvcmSeconds);
        iterations.push_back(last.pathlabIterations);
    }
    std::printf(
        "\nequal time (reference: %s): SmallVCM bpt %s s wall, PathLab bpt --rr (power, %s sampler%s) %s s, %s "
        "iterations\n",
        o.reference.empty()
            ? ((o.referenceAlgorithm == "pathlab" ? "PathLab bpt, " : "SmallVCM " + o.referenceAlgorithm + ", ") +
               std::to_string(o.referenceIterations) + " iterations")
                  .c_str()
            : o.reference.c_str(),
        cell(runStats(tTheirs), "%.1f", o.runs).c_str(), o.sampler.c_str(),
        o.connectionRoulette > 0 ? (", --connection-rr " + formatFraction(o.connectionRoulette)).c_str() : "",
        cell(runStats(tOurs), "%.1f", o.runs).c_str(), cell(runStats(iterations), "%.0f", o.runs).c_str());
    std::printf("relMSE: PathLab %s, SmallVCM %s, PathLab / SmallVCM %s\n",
                cell(runStats(ours), "%.4f", o.runs).c_str(), cell(runStats(theirs), "%.4f", o.runs).c_str(),
                cell(runStats(ratio), "%.2fx", o.runs).c_str());
    std::printf(
        "orientation and scale (last run): means PathLab %.4f, SmallVCM %.4f, reference %.4f; PathLab's "
        "relMSE against the reference flipped upside down %.4f\n",
        last.meanPathLab, last.meanSmallVcm, last.meanReference, last.relMsePathLabFlipped);
    const double scale = last.meanPathLab / last.meanReference;
    if (scale < 0.95 || scale > 1.05 || last.relMsePathLabFlipped < last.relMsePathLab)
        std::printf("warning: PathLab's image and the reference differ in scale or orientation\n");
}

void throughput(const Options& o) {
    std::printf("scene %s, 512x512, max length 10, %d spp per row, %s threads, %d run(s); medians [min-max]\n",
                o.scene.c_str(), o.spp, o.threads ? std::to_string(o.threads).c_str() : "all", o.runs);
    Samples s;
    for (int i = 0; i < o.runs; ++i) oneRun(o, s);
    printThroughput(o, s);
    printSmallVcm(o, s);
    printVcm(o, s);
    printRays(o, s);
    const std::string off = o.scene + "|" + kRows[0].config.name;
    for (int i = 1; i <= 3; ++i) {  // the technique image rows against bpt --rr
        const std::string on = o.scene + "|" + kRows[size_t(i)].config.name;
        std::printf("%s%s / off: %.2f of the throughput\n", i == 1 ? "\n" : "", kRows[size_t(i)].config.name.c_str(),
                    s(on + " samples/s").median / s(off + " samples/s").median);
    }
}

// Bad input: exit code 2; a failed run (SmallVCM or a configuration): 1.
int fail(const std::string& message, int code = 2) {
    std::fprintf(stderr, "pathlab-bench: %s\n", message.c_str());
    return code;
}

// --compare: the equal-time error measure between stored images, e.g. two references.
int compareImages(const Options& o, const Image& reference) {
    if (o.reference.empty()) return fail("--compare needs --reference FILE");
    for (const std::string& f : o.compare) {
        Image x;
        try {
            x = readImage(f);
        } catch (const std::exception& e) {
            return fail(std::string("--compare ") + e.what());
        }
        if (x.width != reference.width || x.height != reference.height)
            return fail("--compare " + f + ": not the size of the reference");
        std::printf("%s against %s: relMSE %.4f, means %.4f and %.4f\n", f.c_str(), o.reference.c_str(),
                    errorMetrics(x, reference).relMse, meanValue(x), meanValue(reference));
    }
    return 0;
}

}  // namespace

int main(int argc, char** argv) {
    CLI::App cli{"pathlab-bench: PathLab against SmallVCM and a bare Embree loop on SmallVCM's scene 1"};
    cli.failure_message(
        [](const CLI::App*, const CLI::Error& e) { return std::string("pathlab-bench: ") + e.what() + "\n"; });
    Options o;
    cli.add_option("--spp", o.spp, "samples per pixel (iterations) per configuration")->capture_default_str();
    cli.add_option("--threads", o.threads,
                   "PathLab's and SmallVCM's threads: the bench runs on the first N CPUs it may use; 0 = all")
        ->capture_default_str();
    cli.add_option("--scene", o.scene)->capture_default_str();
    cli.add_option("--runs", o.runs, "runs of every configuration (medians, min-max)")->capture_default_str();
    cli.add_option("--smallvcm", o.smallvcm, "a SmallVCM binary to run in this call");
    cli.add_flag("--vcm", o.vcm, "also time SmallVCM's vcm per iteration");
    cli.add_option("--ray-scenes", o.rayScenes, "more scenes for the bare-loop comparison (bpt --rr)");
    cli.add_option(
        "--equal-time", o.equalTime,
        "instead of the throughput table: the relMSE of both BPTs after this many seconds (needs --smallvcm)");
    cli.add_option("--images", o.imageDir,
                   "equal time: write both images and the reference as PNG here (created; a rendered reference "
                   "also as HDR or PFM)");
    cli.add_option("--sampler", o.sampler, "equal time: PathLab's sampler (SmallVCM's is independent)")
        ->check(CLI::IsMember({"independent", "sobol"}))
        ->capture_default_str();
    cli.add_option("--connection-rr", o.connectionRoulette,
                   "equal time: PathLab's connection roulette, F x the mean pixel value (0: off)")
        ->check(CLI::Range(0.0, 100.0));
    cli.add_option("--reference", o.reference,
                   "reference image (.exr, .pfm, .hdr); default: rendered first (--reference-algorithm)");
    cli.add_option("--compare", o.compare,
                   "with --reference: the relMSE and mean of each of these images against it (nothing rendered)");
    cli.add_option("--reference-iterations", o.referenceIterations, "iterations (samples per pixel) of the reference")
        ->capture_default_str();
    cli.add_option("--reference-algorithm", o.referenceAlgorithm,
                   "the reference: SmallVCM's pt, bpt or vcm, or PathLab's bpt with a seed of its own (pathlab)")
        ->check(CLI::IsMember({"pt", "bpt", "vcm", "pathlab"}))
        ->capture_default_str();
    try {
        cli.parse(argc, argv);
    } catch (const CLI::ParseError& e) {
        return cli.exit(e) == 0 ? 0 : 2;
    }
    if (o.runs < 1 || o.runs > 1000) return fail("--runs " + std::to_string(o.runs) + ": must be 1 to 1000");
    if (o.threads < 0 || o.threads > 1024)
        return fail("--threads " + std::to_string(o.threads) + ": must be 0 (all CPUs) to 1024");
    if (o.spp < 1) return fail("--spp " + std::to_string(o.spp) + ": must be at least 1");
    if (o.equalTime < 0 || o.referenceIterations < 1)
        return fail("--equal-time and --reference-iterations: must be positive");
    if (!o.compare.empty() && (o.equalTime > 0 || !o.imageDir.empty() || !o.smallvcm.empty()))
        return fail("--compare renders nothing: drop --equal-time, --images and --smallvcm");
    if (!o.smallvcm.empty()) {
        if (std::string e = checkSmallVcmBinary(o.smallvcm); !e.empty()) return fail(e);
    } else if (o.equalTime > 0 || o.vcm) {
        return fail("--equal-time and --vcm run SmallVCM: give --smallvcm PATH");
    }
    if (o.threads > 0) {  // the whole bench on N CPUs: every renderer it starts inherits them
        try {
            const cpu_set_t cpus = firstCpus(o.threads);
            if (CPU_COUNT(&cpus) < o.threads)
                return fail("--threads " + std::to_string(o.threads) + ": this process may run on only " +
                            std::to_string(CPU_COUNT(&cpus)) + " CPU(s)");
            runOn(cpus);
        } catch (const std::exception& e) {
            return fail(std::string("--threads: ") + e.what());
        }
    }
    if (!o.imageDir.empty()) {  // before minutes of rendering, not after
        std::error_code ec;
        std::filesystem::create_directories(o.imageDir, ec);
        if (!std::filesystem::is_directory(o.imageDir, ec))
            return fail("--images " + o.imageDir + ": cannot create the directory");
    }
    Image reference;
    if (!o.reference.empty()) {
        try {
            reference = readImage(o.reference);
        } catch (const std::exception& e) {
            return fail(std::string("--reference ") + e.what());
        }
        if (reference.width != 512 || reference.height != 512)
            return fail("--reference " + o.reference + ": not 512x512");
    }
    if (!o.compare.empty()) return compareImages(o, reference);
    try {
        std::error_code ec;
        o.workDir = (std::filesystem::temp_directory_path() / ("pathlab-bench-" + std::to_string(getpid()))).string();
        std::filesystem::create_directories(o.workDir);
        if (o.equalTime > 0) {  // its own mode: the equal-time error only
            if (o.reference.empty()) reference = loadReference(o);
            runEqualTime(o, reference);
        } else {
            throughput(o);
        }
        std::filesystem::remove_all(o.workDir, ec);
    } catch (const std::exception& e) {
        return fail(e.what(), 1);
    }
    return 0;
}
