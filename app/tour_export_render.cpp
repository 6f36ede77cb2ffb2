// The pictures of `pathlab tour --export` in builds without the GUI: the
// step's render as an sRGB PNG.
#include <filesystem>
#include "io/image_file.h"
#include "tour_export.h"
#include "tour_render.h"

namespace pl::app {

StateCheck windowStateCheck() { return {}; }

ExportedStep exportStepImage(const Tour& tour, size_t i, const ExportOptions& o, const std::string& png) {
    const StepSetup s = stepSetup(resolvedState(tour, i));
    const int spp = o.spp > 0 ? o.spp : s.targetSpp > 0 ? s.targetSpp : 32;
    auto r = renderStep(s, o.width, o.height, spp, false, o.threads);
    writeImage((std::filesystem::path(o.dir) / png).string(), r->film().image(), std::exp2(s.exposure));
    return {png, "render", spp};
}

}  // namespace pl::app
