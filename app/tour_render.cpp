#include "tour_render.h"
#include "scenes/scene_library.h"

namespace pl::app {

std::unique_ptr<StepRender> renderStep(const StepSetup& setup, int width, int height, int spp, bool techniqueImages,
                                       int threads) {
    auto r = std::make_unique<StepRender>();
    scenes::LoadOptions lo;
    lo.width = width > 0 ? width : setup.width;
    lo.height = height > 0 ? height : setup.height;
    lo.camera = setup.camera;
    std::vector<std::string> warnings;
    lo.warnings = &warnings;  // a tour's scenes are the lecture's own: their warnings are not news
    r->scene = scenes::loadScene(setup.scene, lo);
    r->renderer = std::make_unique<ProgressiveRenderer>(r->scene, setup.settings, techniqueImages, threads);
    for (int i = 0; i < spp; ++i) r->renderer->renderIteration();
    return r;
}

Film::TechniqueImage techniqueImageKind(const std::string& name) {
    if (name == "unweighted") return Film::TechniqueImage::Unweighted;
    if (name == "weight") return Film::TechniqueImage::Weight;
    return Film::TechniqueImage::Weighted;
}

}  // namespace pl::app
