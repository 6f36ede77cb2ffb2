#include "pixel_samples.h"
#include <chrono>
#include <memory>
#include <tbb/enumerable_thread_specific.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

namespace pl {

namespace {
// The render's integrator and, for PPM, BPM and VCM, its light vertex store
// (one light subpath per pixel, as in ProgressiveRenderer), so that merges,
// connections and weights are the render's.
struct RenderIntegrator {
    BidirectionalIntegrator integ;
    std::unique_ptr<VertexMerging> merging;
    RenderIntegrator(const Scene& scene, const RenderSettings& settings) : integ(scene, settings) {
        if (!usesMerging(settings.algorithm)) return;
        merging = std::make_unique<VertexMerging>(scene, settings, integ.plan(),
                                                  double(scene.camera.width()) * scene.camera.height());
        integ.setMerging(merging.get());
    }
    // The light subpaths of iteration `sample`, before its eye samples.
    void prepare(uint64_t sample, tbb::task_arena& arena) {
        if (merging) merging->prepare(sample, arena);
    }
};

// One iteration over the whole image, one list per row (merged in row order).
void recordIteration(const BidirectionalIntegrator& integ, int w, const PixelRegion& region, uint64_t sample,
                     std::vector<std::vector<RegionContribution>>& rows, uint64_t& rejected,
                     const std::atomic<bool>* cancel) {
    const int h = int(rows.size());
    tbb::enumerable_thread_specific<BidirectionalIntegrator::Scratch> scratch;
    std::atomic<uint64_t> dropped{0};
    tbb::parallel_for(0, h, [&](int y) {
        if (cancel && cancel->load(std::memory_order_relaxed)) return;
        RegionSink sink(region, rows[size_t(y)]);
        auto& sc = scratch.local();
        for (int x = 0; x < w; ++x) {
            sink.setSource(x, y, sample);
            integ.sample(x, y, sample, sink, sc);
        }
        dropped += sink.rejected();
    });
    rejected += dropped;
}
}  // namespace

PixelSamples recordPixelSamples(const Scene& scene, const RenderSettings& settings, const PixelRegion& region,
                                int iterations, const PixelSampleRun& run) {
    RenderIntegrator render(scene, settings);
    const BidirectionalIntegrator& integ = render.integ;
    auto t0 = std::chrono::steady_clock::now();
    PixelSamples out;
    out.region = region;
    out.settings = settings;
    std::vector<std::vector<RegionContribution>> rows(size_t(scene.camera.height()));
    tbb::task_arena own(run.threads > 0 ? run.threads : int(tbb::task_arena::automatic));
    tbb::task_arena& arena = run.arena ? *run.arena : own;
    for (int it = 0; it < iterations; ++it) {
        render.prepare(uint64_t(it), arena);
        arena.execute([&] {
            recordIteration(integ, scene.camera.width(), region, uint64_t(it), rows, out.rejected, run.cancel);
        });
        if (run.cancel && run.cancel->load()) break;
        for (auto& row : rows) {
            out.contributions.insert(out.contributions.end(), row.begin(), row.end());
            row.clear();
        }
        out.iterations = it + 1;
        if (run.progress) run.progress(out.iterations);
    }
    out.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    return out;
}

namespace {
std::optional<RegionContribution> firstOf(const std::vector<RegionContribution>& list, const Technique& st) {
    for (const RegionContribution& r : list)
        if (r.c.technique() == st && !isBlack(r.c.weighted)) return r;
    return std::nullopt;
}
}  // namespace

std::optional<RegionContribution> findContribution(const Scene& scene, const RenderSettings& settings, int x, int y,
                                                   const Technique& st, uint64_t firstSample, int samples,
                                                   double maxSeconds, int threads) {
    const auto t0 = std::chrono::steady_clock::now();
    RenderIntegrator render(scene, settings);
    const BidirectionalIntegrator& integ = render.integ;
    if (integ.plan().slotOf(st) < 0) return std::nullopt;  // not active (or no merging cell)
    const PixelRegion region{x, y, 1, 1};
    std::vector<std::vector<RegionContribution>> rows(size_t(scene.camera.height()));
    BidirectionalIntegrator::Scratch sc;
    tbb::task_arena arena(threads > 0 ? threads : int(tbb::task_arena::automatic));
    for (int n = 0; n < samples; ++n) {
        const uint64_t sample = firstSample + uint64_t(n);
        std::optional<RegionContribution> hit;
        render.prepare(sample, arena);
        if (st.t >= 2) {  // the pixel's own sample (merges too: st.t = k + 2)
            RegionSink sink(region, rows[0]);
            sink.setSource(x, y, sample);
            integ.sample(x, y, sample, sink, sc);
            hit = firstOf(rows[0], st);
            rows[0].clear();
        } else {
            uint64_t rejected = 0;
            arena.execute(
                [&] { recordIteration(integ, scene.camera.width(), region, sample, rows, rejected, nullptr); });
            for (auto& row : rows) {
                if (!hit) hit = firstOf(row, st);
                row.clear();
            }
        }
        if (hit) return hit;
        if (maxSeconds > 0 && std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count() > maxSeconds)
            break;
    }
    return std::nullopt;
}

// Film::addOwnPixel / addSplats / endIteration / image() for one pixel:
// per iteration two float sums (own pixel, splats), their sum added in double.
Rgb filmValue(const PixelSamples& s, int x, int y) {
    double sum[3] = {0, 0, 0};
    size_t i = 0;
    for (int it = 0; it < s.iterations; ++it) {
        float own[3] = {0.f, 0.f, 0.f}, splat[3] = {0.f, 0.f, 0.f};
        for (; i < s.contributions.size() && s.contributions[i].sample == uint64_t(it); ++i) {
            const Contribution& c = s.contributions[i].c;
            if (c.x != x || c.y != y) continue;
            float* target = c.splat ? splat : own;
            for (int ch = 0; ch < 3; ++ch) target[ch] += c.weighted[ch];
        }
        for (int ch = 0; ch < 3; ++ch) sum[ch] += double(own[ch]) + splat[ch];
    }
    const double inv = s.iterations ? 1.0 / double(s.iterations) : 0.0;
    return Rgb(float(sum[0] * inv), float(sum[1] * inv), float(sum[2] * inv));
}

}  // namespace pl
