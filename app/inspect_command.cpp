// `pathlab inspect --pixel X,Y --sample I`: replays one sample of a pixel
// (exactly as the render samples it) and prints its path record: every
// technique with its visibility, MIS weight and f/p, or the whole record as JSON.
#include <cstdio>
#include <iostream>
#include <memory>
#include "commands.h"
#include "parse_values.h"
#include "render_flags.h"
#include "io/render_output.h"
#include "scenes/scene_library.h"
#include "subcommands.h"

namespace pl::app {

int inspectCommand(const RenderOptions& o, int px, int py, uint64_t sample, bool json) {
    Scene scene = scenes::loadScene(o.scene, {o.width, o.height, o.camera, nullptr});
    BidirectionalIntegrator integ(scene, o.settings);
    if (px < 0 || py < 0 || px >= scene.camera.width() || py >= scene.camera.height())
        throw std::runtime_error("pixel " + std::to_string(px) + "," + std::to_string(py) + " is outside the " +
                                 std::to_string(scene.camera.width()) + "x" + std::to_string(scene.camera.height()) +
                                 " image");
    struct Null : ContributionSink {
        void add(const Contribution&) override {}
    } sink;
    BidirectionalIntegrator::Scratch sc;
    PathRecord rec;
    integ.sample(px, py, sample, sink, sc, &rec);
    if (json) {
        std::cout << pathRecordJson(rec).dump(2) << "\n";
        return 0;
    }
    std::printf("pixel %d,%d sample %llu: light subpath %zu vertices, eye subpath %zu vertices\n", px, py,
                (unsigned long long)sample, rec.light.size(), rec.eye.size());
    for (auto& t : rec.techniques) {
        std::printf("  %-16s %-10s %s w=%.6f f/p=(%.4g %.4g %.4g) -> pixel %d,%d%s\n", techniqueName(t.st).c_str(),
                    t.pathClass.c_str(), t.visible ? "visible " : "occluded", t.weight, t.unweighted.x, t.unweighted.y,
                    t.unweighted.z, t.pixelX, t.pixelY, t.inClass ? "" : " (not in --paths)");
        std::printf("      f/p =");
        for (size_t i = 0; i < t.factors.size(); ++i)
            std::printf("%s %s=(%.4g %.4g %.4g)", i ? " x" : "", t.factors[i].name.c_str(), t.factors[i].value.x,
                        t.factors[i].value.y, t.factors[i].value.z);
        std::printf("\n");
    }
    std::printf("sum at this pixel (t >= 2): %.6g %.6g %.6g\n", rec.pixelSum.x, rec.pixelSum.y, rec.pixelSum.z);
    return 0;
}

Subcommand addInspectCommand(CLI::App& cli) {
    struct Options {
        RenderFlags flags;
        std::string pixel;
        uint64_t sample = 0;
        bool json = false;
    };
    auto o = std::make_shared<Options>();
    CLI::App* inspect = cli.add_subcommand("inspect", "replay one sample and print its path record");
    addRenderFlags(*inspect, o->flags);
    inspect->add_option("--pixel", o->pixel, "X,Y")->required();
    inspect->add_option("--sample", o->sample, "sample index (= iteration)")->capture_default_str();
    inspect->add_flag("--json", o->json, "print the record as JSON");
    return {inspect, [o] {
                const RenderOptions render = resolveRenderFlags(o->flags);
                const glm::ivec2 p = parsePixel(o->pixel, "--pixel");
                return inspectCommand(render, p.x, p.y, o->sample, o->json);
            }};
}

}  // namespace pl::app
