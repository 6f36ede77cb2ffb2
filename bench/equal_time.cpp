#include "equal_time.h"
#include <stdexcept>
#include "analysis/error_metrics.h"
#include "io/image_file.h"
#include "renderer/progressive_renderer.h"
#include "scenes/scene_library.h"
#include "smallvcm_run.h"

namespace pl::bench {

namespace {

Image flipVertically(const Image& img) {
    Image out(img.width, img.height);
    for (int y = 0; y < img.height; ++y)
        for (int x = 0; x < img.width; ++x) out.set(x, img.height - 1 - y, img.at(x, y));
    return out;
}

// Whole iterations while the next one, at the last one's length, ends nearer `wall`.
Image renderPathLab(double wall, int threads, SamplerKind sampler, double connectionRoulette, EqualTimeResult& res) {
    Scene scene = scenes::loadScene("cornell-smallvcm", 512, 512);
    ProgressiveRenderer r(scene, equalTimeSettings(sampler, connectionRoulette), false, threads);
    double last = 0;
    while (r.seconds() + 0.5 * last < wall) {
        const double before = r.seconds();
        r.renderIteration();
        last = r.seconds() - before;
    }
    res.pathlabSeconds = r.seconds();
    res.pathlabIterations = int(r.film().iterations());
    return r.film().image();
}

}  // namespace

RenderSettings equalTimeSettings(SamplerKind sampler, double connectionRoulette) {
    RenderSettings st;
    st.algorithm = Algorithm::BPT;
    st.heuristic = MisHeuristic::Power;
    st.russianRoulette = true;
    st.maxLength = 10;
    st.sampler = sampler;
    st.connectionRoulette = connectionRoulette;
    return st;
}

RenderSettings referenceSettings() {
    RenderSettings st = equalTimeSettings();
    st.seed = kReferenceSeed;
    return st;
}

Image renderPathLabReference(int iterations, int threads) {
    Scene scene = scenes::loadScene("cornell-smallvcm", 512, 512);
    ProgressiveRenderer r(scene, referenceSettings(), false, threads);
    for (int i = 0; i < iterations; ++i) r.renderIteration();
    return r.film().image();
}

double meanValue(const Image& img) {
    double s = 0;
    for (float v : img.rgb) s += v;
    return img.rgb.empty() ? 0.0 : s / double(img.rgb.size());
}

EqualTimeResult equalTime(const std::string& smallvcm, double seconds, int cpus, const Image& reference,
                          const std::string& workDir, int threads, const std::string& imageDir, SamplerKind sampler,
                          double connectionRoulette) {
    EqualTimeResult res;
    const std::string out = workDir + "/smallvcm-bpt-equal-time.hdr";
    res.smallvcmSeconds = runSmallVcm(smallvcm, "bpt", 0, seconds * cpus, out, threads).wallSeconds;
    const Image theirs = readImage(out);
    const Image ours = renderPathLab(res.smallvcmSeconds, threads, sampler, connectionRoulette, res);
    res.relMseSmallVcm = errorMetrics(theirs, reference).relMse;
    res.relMsePathLab = errorMetrics(ours, reference).relMse;
    res.relMsePathLabFlipped = errorMetrics(ours, flipVertically(reference)).relMse;
    res.meanSmallVcm = meanValue(theirs);
    res.meanPathLab = meanValue(ours);
    res.meanReference = meanValue(reference);
    if (!imageDir.empty()) {
        writeImage(imageDir + "/equal-time-pathlab.png", ours);
        writeImage(imageDir + "/equal-time-smallvcm.png", theirs);
        writeImage(imageDir + "/equal-time-reference.png", reference);
    }
    return res;
}

}  // namespace pl::bench
