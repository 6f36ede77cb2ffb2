// pathlab: command line and (issue 4) the GUI.
#include <CLI/CLI.hpp>
#include <cstdio>
#include <filesystem>
#include <map>
#include "commands.h"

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
        // No command: until the GUI exists, render the default scene headless.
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
