#include "tour_curves.h"
#include "analysis/error_metrics.h"
#include "tour_render.h"

namespace pl::app {

std::vector<TourCurve> stepErrorCurves(const Tour& tour, size_t i, int width, int height, int threads) {
    std::vector<TourCurve> out;
    const nlohmann::json state = resolvedState(tour, i);
    for (const Claim& c : tour.steps.at(i).claims) {
        if (c.kind != "lowerError") continue;
        const Image ref = referenceImage(c.reference, c.referenceSpp, stepSetup(state), width, height, threads);
        for (const ErrorConfig* e : {&c.a, &c.b}) {
            nlohmann::json s = state;
            s.merge_patch(e->state);
            auto r = renderStep(stepSetup(s), width, height, 0, false, threads);
            TourCurve curve{e->label + " (1.." + std::to_string(2 * e->spp) + " spp)", {}};
            for (uint64_t n = 1; n <= uint64_t(2 * e->spp); ++n) {
                r->renderer->renderIteration();
                if ((n & (n - 1)) == 0 || n == uint64_t(e->spp) || n == uint64_t(2 * e->spp))
                    curve.points.push_back({n, r->renderer->seconds(), errorMetrics(r->film().image(), ref).relMse});
            }
            out.push_back(curve);
        }
    }
    return out;
}

}  // namespace pl::app
