// `pathlab tour`: the built-in tours (--list), their claims measured headless
// (--check, exit code 1 when one fails) and the handouts (--export DIR).
#include <cstdio>
#include <memory>
#include "parse_values.h"
#include "subcommands.h"
#include "tour_claims.h"
#include "tour_export.h"
#include "tour_library.h"

namespace pl::app {

namespace {

struct TourCommandLine {
    bool list = false, check = false, quiet = false;
    std::string exportDir, tour, size;
    int spp = 0, threads = 0;
};

int listTours() {
    for (const TourEntry& t : builtinTours())
        std::printf("%-10s %2zu steps  %s\n", t.name.c_str(), t.steps, t.title.c_str());
    return 0;
}

// Every claim of the tour, one line each; the number that failed.
int checkTour(const Tour& tour, const std::string& name, int threads) {
    int claims = 0, failed = 0;
    ReferenceCache references;
    for (size_t i = 0; i < tour.steps.size(); ++i)
        for (const ClaimResult& r : evaluateClaims(tour, i, threads, &references)) {
            std::printf("%s: %s\n", name.c_str(), formatClaimResult(r).c_str());
            std::fflush(stdout);
            ++claims;
            failed += !r.pass;
        }
    std::printf("%s: %d claims, %d passed, %d failed\n", name.c_str(), claims, claims - failed, failed);
    return failed;
}

int runTour(const TourCommandLine& cl) {
    if (int(cl.list) + int(cl.check) + int(!cl.exportDir.empty()) != 1)
        throw std::invalid_argument("tour: give one of --list, --check, --export DIR");
    if (cl.list) return listTours();
    const StateCheck stateCheck = windowStateCheck();
    if (cl.check) {
        int failed = 0;
        if (!cl.tour.empty()) return checkTour(findTour(cl.tour, stateCheck), cl.tour, cl.threads) ? 1 : 0;
        for (const TourEntry& t : builtinTours()) failed += checkTour(findTour(t.file, stateCheck), t.name, cl.threads);
        return failed ? 1 : 0;
    }
    ExportOptions o;
    o.dir = cl.exportDir;
    o.spp = cl.spp;
    o.threads = cl.threads;
    o.quiet = cl.quiet;
    if (!cl.size.empty()) {
        const Extent e = parseSize(cl.size, "--size");
        o.width = e.width;
        o.height = e.height;
    }
    return exportTour(findTour(cl.tour.empty() ? "lecture" : cl.tour, stateCheck), o);
}

}  // namespace

Subcommand addTourCommand(CLI::App& cli) {
    auto cl = std::make_shared<TourCommandLine>();
    CLI::App* tour =
        cli.add_subcommand("tour", "guided tours of the lecture: list, check their claims, export handouts");
    tour->add_flag("--list", cl->list, "the built-in tours");
    tour->add_flag("--check", cl->check, "measure every claim (all built-in tours, or --tour); exit 1 if one fails");
    tour->add_option("--export", cl->exportDir, "DIR: a PNG per step and the handout index.html, index.md");
    tour->add_option("--tour", cl->tour, "NAME (a built-in tour) or FILE.json (--export default: lecture)");
    tour->add_option("--size", cl->size, "--export: WxH of every render (default: the step's own)");
    tour->add_option("--spp", cl->spp, "--export: samples per pixel of every step (default: its target, else 32)")
        ->check(CLI::Range(1, 1 << 20));
    tour->add_option("--threads", cl->threads, "render threads (0 = all cores)")->check(CLI::Range(0, 1024));
    tour->add_flag("--quiet", cl->quiet, "--export: print nothing but errors");
    return {tour, [cl] { return runTour(*cl); }};
}

}  // namespace pl::app
