#include "tour_render.h"
#include "analysis/reference_file.h"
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

Image referenceImage(const std::string& reference, int referenceSpp, const StepSetup& base, int width, int height,
                     int threads) {
    if (reference == "analytic") {
        Scene scene = scenes::loadScene(base.scene, width, height);
        return loadReferenceFor("analytic", scene, base.scene, base.settings.maxLength, false).image;
    }
    StepSetup rs = base;
    rs.settings = RenderSettings{};
    rs.settings.maxLength = base.settings.maxLength;
    rs.settings.seed = base.settings.seed + 7919;
    return renderStep(rs, width, height, referenceSpp, false, threads)->film().image();
}

Film::TechniqueImage techniqueImageKind(const std::string& name) {
    if (name == "unweighted") return Film::TechniqueImage::Unweighted;
    if (name == "weight") return Film::TechniqueImage::Weight;
    return Film::TechniqueImage::Weighted;
}

}  // namespace pl::app
