// Equal-time error: SmallVCM's BPT and PathLab's BPT (power heuristic, Russian
// roulette) each render scene 1 for the same wall time; the relMSE of both
// images against one reference (analysis/error_metrics.h).
#pragma once
#include <string>
#include "renderer/image.h"
#include "renderer/render_settings.h"
#include "renderer/sampler.h"

namespace pl::bench {

struct EqualTimeResult {
    double smallvcmSeconds = 0, pathlabSeconds = 0;  // wall time each rendered
    int pathlabIterations = 0;
    double relMseSmallVcm = 0, relMsePathLab = 0;
    // Orientation and scale: the means of both images and the reference, and the
    // relMSE of PathLab's image against the reference flipped upside down.
    double meanSmallVcm = 0, meanPathLab = 0, meanReference = 0, relMsePathLabFlipped = 0;
};

// SmallVCM runs first (its -t is CPU time: `seconds` x `cpus`); PathLab then
// renders whole iterations until its wall time is closest to SmallVCM's
// measured wall time; both on `threads` (0: all CPUs). `workDir` receives SmallVCM's image; `imageDir` (if not
// empty) PNGs of both images and the reference.
// `sampler`: PathLab's random numbers (SmallVCM's are always independent);
// `connectionRoulette`: PathLab's RenderSettings::connectionRoulette (0: off).
EqualTimeResult equalTime(const std::string& smallvcm, double seconds, int cpus, const Image& reference,
                          const std::string& workDir, int threads, const std::string& imageDir = "",
                          SamplerKind sampler = SamplerKind::Independent, double connectionRoulette = 0.0);

// PathLab's side of the equal-time run: BPT, power heuristic, Russian
// roulette, max length 10, the default seed.
RenderSettings equalTimeSettings(SamplerKind sampler = SamplerKind::Independent, double connectionRoulette = 0.0);

// A reference from PathLab's own BPT: the equal-time settings (independent
// sampler) with a seed no equal-time run uses, so that its errors are
// independent of both images compared; `iterations` samples per pixel.
constexpr uint64_t kReferenceSeed = 1000003;
RenderSettings referenceSettings();
Image renderPathLabReference(int iterations, int threads);

double meanValue(const Image& img);

}  // namespace pl::bench
