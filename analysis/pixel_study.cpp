#include "pixel_study.h"
#include <stdexcept>
#include <string>

namespace pl {

namespace {
void check(const Scene& scene, const PixelStudyRequest& q) {
    const int w = scene.camera.width(), h = scene.camera.height();
    const PixelRegion& r = q.region;
    if (r.width < 1 || r.height < 1 || r.x < 0 || r.y < 0 || r.x + r.width > w || r.y + r.height > h)
        throw std::invalid_argument(
            "pixel " + std::to_string(r.x) + "," + std::to_string(r.y) +
            (r.pixels() > 1 ? " region " + std::to_string(r.width) + "x" + std::to_string(r.height) : std::string()) +
            " is outside the " + std::to_string(w) + "x" + std::to_string(h) + " image");
    if (q.iterations <= 0)
        throw std::invalid_argument("samples: expected a positive number of iterations, got " +
                                    std::to_string(q.iterations));
    if (double(r.pixels()) * q.iterations > double(kMaxPixelSamples))
        throw std::invalid_argument("region " + std::to_string(r.width) + "x" + std::to_string(r.height) + " with " +
                                    std::to_string(q.iterations) + " samples: at most " +
                                    std::to_string(kMaxPixelSamples) + " pixel samples (each contribution is kept)");
}
}  // namespace

PixelStudy studyPixel(const Scene& scene, const PixelStudyRequest& q, const PixelSampleRun& run) {
    check(scene, q);
    PixelStudy out;
    out.request = q;
    TechniquePlan plan(scene, q.settings.maxLength, techniqueMask(q.settings));
    if (usesMerging(q.settings.algorithm)) plan.addMergeCells();  // as the integrator's plan (bpt.cpp)
    int done = 0;
    PixelSampleRun part = run;
    part.progress = [&](int n) {
        if (run.progress) run.progress(done + n);
    };
    out.samples = recordPixelSamples(scene, q.settings, q.region, q.iterations, part);
    done += q.iterations;
    out.seconds = out.samples.seconds;
    out.statistics = pixelStatistics(out.samples, plan, q.largest);
    out.histogram = pixelHistogram(out.samples, plan, q.bins);
    std::vector<PixelStatistics> per;
    const MisHeuristic all[] = {MisHeuristic::Balance, MisHeuristic::Power, MisHeuristic::Uniform};
    for (MisHeuristic h : all) {
        if (h == q.settings.heuristic) {
            per.push_back(out.statistics);
            continue;
        }
        if (!q.compareHeuristics) continue;
        RenderSettings s = q.settings;
        s.heuristic = h;
        PixelSamples other = recordPixelSamples(scene, s, q.region, q.iterations, part);
        done += q.iterations;
        out.seconds += other.seconds;
        if (other.iterations < q.iterations) return out;  // cancelled
        per.push_back(pixelStatistics(other, plan, 0));
    }
    out.breakdown = techniqueBreakdown(per);
    out.complete = out.samples.iterations == q.iterations;
    return out;
}

}  // namespace pl
