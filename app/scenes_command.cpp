// `pathlab scenes`: the built-in scenes, one line each; with --techniques
// NAME, the techniques (s,t) that can sample each path length of a scene and
// why the others are left out.
#include <algorithm>
#include <cstdio>
#include <memory>
#include "commands.h"
#include "renderer/technique.h"
#include "scenes/scene_library.h"
#include "subcommands.h"

namespace pl::app {

int scenesCommand(const std::string& techniquesOf, int maxLength) {
    if (techniquesOf.empty()) {
        for (auto& e : scenes::builtinScenes()) std::printf("%-26s %s\n", e.name.c_str(), e.summary.c_str());
        const std::string assets = scenes::assetsDir();
        if (assets.empty())
            std::printf("(no assets directory found: set PATHLAB_ASSETS to list the classroom scenes)\n");
        else
            std::printf("(classroom scenes from %s/scenes)\n", assets.c_str());
        return 0;
    }
    Scene scene = scenes::loadScene(techniquesOf, 16, 16);
    TechniquePlan plan(scene, maxLength, TechniqueMask::all(maxLength));
    std::printf("%s: %s\n", scene.name.c_str(), scene.description.c_str());
    for (int k = 1; k <= maxLength; ++k) {
        std::printf("k=%d:", k);
        for (int s = 0; s <= k + 1; ++s)
            if (plan.info(s, k + 1 - s).possible) std::printf(" (%d,%d)", s, k + 1 - s);
        std::printf("\n");
        for (int s = 0; s <= k + 1; ++s) {
            const TechniqueInfo& i = plan.info(s, k + 1 - s);
            if (!i.possible) std::printf("    left out (%d,%d): %s\n", s, k + 1 - s, i.reason.c_str());
        }
    }
    auto classes = plan.uncoveredPathClasses(std::min(maxLength, 6));
    if (!classes.empty()) {
        std::printf("path classes no technique can sample (k <= %d):", std::min(maxLength, 6));
        for (auto& c : classes) std::printf(" [%s]", c.c_str());
        std::printf("\n");
    }
    return 0;
}

Subcommand addScenesCommand(CLI::App& cli) {
    struct Options {
        std::string techniquesOf;
        int maxLength = 10;
    };
    auto o = std::make_shared<Options>();
    CLI::App* scenes = cli.add_subcommand("scenes", "list the built-in scenes");
    scenes->add_option("--techniques", o->techniquesOf, "print the possible techniques of a scene per path length");
    scenes->add_option("--max-length", o->maxLength, "with --techniques")->check(CLI::Range(1, 1000));
    return {scenes, [o] { return scenesCommand(o->techniquesOf, o->maxLength); }};
}

}  // namespace pl::app
