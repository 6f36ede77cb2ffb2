// `pathlab pixel --pixel X,Y --samples N [--region WxH] [--json]`: every
// contribution that lands in a pixel over the first N iterations, per
// technique (s,t) and merging cell mN: its mean, variance and share of the pixel's variance,
// the largest single contribution and the sample (and source pixel) that
// made it, and the total, which is the pixel of `pathlab render --spp N`.
#include <cstdio>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include "analysis/pixel_study.h"
#include "commands.h"
#include "parse_values.h"
#include "render_flags.h"
#include "scenes/scene_library.h"
#include "subcommands.h"

namespace pl::app {

namespace {
nlohmann::json rgb(const Rgb& c) { return {c.x, c.y, c.z}; }

nlohmann::json contributionJson(const RegionContribution& r) {
    return {{"s", r.c.st.s},
            {"t", r.c.st.t},
            {"merge", r.c.merge},  // a merge of y_{s-1} and z_{t-1}: length k = s + t - 2
            {"k", r.c.technique().k()},
            {"label", techniqueLabel(r.c.technique())},
            {"sample", r.sample},
            {"source", {r.sourceX, r.sourceY}},
            {"pixel", {r.c.x, r.c.y}},
            {"weighted", rgb(r.c.weighted)},
            {"unweighted", rgb(r.c.unweighted)},
            {"weight", r.c.weight},
            {"value", contributionValue(r.c.weighted)}};
}

nlohmann::json studyJson(const PixelStudy& p, const std::string& sceneName) {
    const PixelStatistics& s = p.statistics;
    nlohmann::json j{{"scene", sceneName},
                     {"pixel", {s.region.x, s.region.y}},
                     {"region", {s.region.width, s.region.height}},
                     {"samples", s.iterations},
                     {"algo", algorithmName(p.request.settings.algorithm)},
                     {"mis", heuristicName(p.request.settings.heuristic)},
                     {"seed", p.request.settings.seed},
                     {"seconds", p.seconds},
                     {"total", rgb(s.total)},
                     {"value", s.value},
                     {"variance", s.variance},
                     {"rejected", p.samples.rejected}};
    for (const Rgb& v : s.pixels) j["pixels"].push_back(rgb(v));
    j["techniques"] = nlohmann::json::array();
    for (const TechniqueStatistics& t : s.techniques) {
        nlohmann::json e{{"s", t.st.s},
                         {"t", t.st.t},
                         {"merge", t.st.merge},
                         {"k", t.st.k()},
                         {"count", t.count},
                         {"mean", rgb(t.mean)},
                         {"value", t.value},
                         {"variance", t.variance},
                         {"variance_share", t.share},
                         {"max", t.max},
                         {"unweighted", t.unweighted},
                         {"unweighted_std_error", t.unweightedStdError}};
        if (t.maxIndex >= 0) {
            const RegionContribution& m = p.samples.contributions[size_t(t.maxIndex)];
            e["max_sample"] = m.sample;
            e["max_source"] = {m.sourceX, m.sourceY};
        }
        j["techniques"].push_back(e);
    }
    j["largest"] = nlohmann::json::array();
    for (int i : s.largest) j["largest"].push_back(contributionJson(p.samples.contributions[size_t(i)]));
    nlohmann::json b;
    for (size_t h = 0; h < p.breakdown.heuristics.size(); ++h) {
        nlohmann::json rows = nlohmann::json::array();
        for (const auto& r : p.breakdown.rows)
            rows.push_back({{"s", r.st.s}, {"t", r.st.t}, {"merge", r.st.merge}, {"weighted", r.weighted[h]}});
        b[heuristicName(p.breakdown.heuristics[h])] = {{"total", p.breakdown.totals[h]}, {"techniques", rows}};
    }
    j["breakdown"] = b;
    return j;
}

void printStudy(const PixelStudy& p, const std::string& sceneName) {
    const PixelStatistics& s = p.statistics;
    const RenderSettings& rs = p.request.settings;
    std::printf("pixel %d,%d", s.region.x, s.region.y);
    if (s.region.pixels() > 1) std::printf(" region %dx%d", s.region.width, s.region.height);
    std::printf(" of %s (%s, %s, seed %llu): %d iterations of the whole image in %.2f s\n", sceneName.c_str(),
                algorithmName(rs.algorithm), heuristicName(rs.heuristic), (unsigned long long)rs.seed, s.iterations,
                p.seconds);
    std::printf("%7s %8s %12s %12s %7s %12s %8s %11s %12s %10s\n", "(s,t)", "count", "mean", "variance", "share", "max",
                "max at", "from pixel", "unweighted", "std.err");
    for (const TechniqueStatistics& t : s.techniques) {
        if (t.count == 0) continue;
        const RegionContribution& m = p.samples.contributions[size_t(t.maxIndex)];
        const std::string from = std::to_string(m.sourceX) + "," + std::to_string(m.sourceY);
        std::printf("%7s %8llu %12.6g %12.6g %6.1f%% %12.6g %8llu %11s %12.6g %10.3g\n", techniqueLabel(t.st).c_str(),
                    (unsigned long long)t.count, t.value, t.variance, 100.0 * t.share, t.max,
                    (unsigned long long)m.sample, from.c_str(), t.unweighted, t.unweightedStdError);
    }
    std::printf("total %.9g %.9g %.9g (channel mean %.6g, variance %.6g)\n", s.total.x, s.total.y, s.total.z, s.value,
                s.variance);
    std::printf("largest contributions:\n");
    for (int i : s.largest) {
        const RegionContribution& r = p.samples.contributions[size_t(i)];
        std::printf("  %s %.6g = w %.4g x f/p %.6g, sample %llu of pixel %d,%d\n",
                    techniqueLabel(r.c.technique()).c_str(), contributionValue(r.c.weighted), r.c.weight,
                    contributionValue(r.c.unweighted), (unsigned long long)r.sample, r.sourceX, r.sourceY);
    }
    if (p.breakdown.heuristics.size() < 2) return;
    std::printf("weighted means per heuristic:\n%7s", "(s,t)");
    for (MisHeuristic h : p.breakdown.heuristics) std::printf(" %12s", heuristicName(h));
    std::printf("\n");
    for (const auto& r : p.breakdown.rows) {
        std::printf("%7s", techniqueLabel(r.st).c_str());
        for (double v : r.weighted) std::printf(" %12.6g", v);
        std::printf("\n");
    }
    std::printf("%7s", "total");
    for (double v : p.breakdown.totals) std::printf(" %12.6g", v);
    std::printf("\n");
}
}  // namespace

Subcommand addPixelCommand(CLI::App& cli) {
    struct Options {
        RenderFlags flags;
        std::string pixel, region;
        int samples = 64, largest = 10;
        bool json = false, compare = false;
    };
    auto o = std::make_shared<Options>();
    CLI::App* c = cli.add_subcommand("pixel", "every contribution that lands in a pixel, per technique");
    addRenderFlags(*c, o->flags);
    c->add_option("--pixel", o->pixel, "X,Y (the region's top-left corner)")->required();
    c->add_option("--samples", o->samples, "iterations N (samples per pixel)")->capture_default_str();
    c->add_option("--region", o->region, "WxH pixels from X,Y (default 1x1)");
    c->add_option("--largest", o->largest, "how many of the largest contributions to list")->capture_default_str();
    c->add_option("--threads", o->flags.options.threads, "worker threads (0 = all cores)")->check(CLI::Range(0, 1024));
    c->add_flag("--compare-mis", o->compare, "also run balance, power and uniform weights (3x the time)");
    c->add_flag("--json", o->json, "print JSON");
    return {
        c, [o] {
            const RenderOptions render = resolveRenderFlags(o->flags);
            const glm::ivec2 p = parsePixel(o->pixel, "--pixel");
            PixelStudyRequest q;
            q.settings = render.settings;
            q.region = {p.x, p.y, 1, 1};
            if (!o->region.empty()) {
                const Extent e = parseSize(o->region, "--region");
                q.region.width = e.width;
                q.region.height = e.height;
            }
            if (o->samples <= 0)
                throw std::invalid_argument("--samples: expected a positive number, got " + std::to_string(o->samples));
            q.iterations = o->samples;
            q.compareHeuristics = o->compare;
            q.largest = o->largest;
            Scene scene = scenes::loadScene(render.scene, {render.width, render.height, render.camera, nullptr});
            PixelSampleRun run;
            run.threads = render.threads;
            const PixelStudy study = studyPixel(scene, q, run);
            if (o->json)
                std::cout << studyJson(study, render.scene).dump(2) << "\n";
            else
                printStudy(study, render.scene);
            return 0;
        }};
}

}  // namespace pl::app
