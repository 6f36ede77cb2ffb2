#include "pathlab_run.h"
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>
#include <stdexcept>
#include "bare_ray_loop.h"
#include "random_ray_loop.h"
#include "renderer/progressive_renderer.h"
#include "scenes/scene_library.h"

namespace pl::bench {

namespace {

constexpr int kPoolSamples = 1 << 16;  // samples whose rays the bare loop replays

void timeBareLoop(const Scene& scene, const RenderSettings& settings, int threads, PathLabRun& run) {
    const RayPool pool = recordRayPool(scene, settings, kPoolSamples, 7);
    const uint64_t closest = run.rays - run.shadowRays;
    BareLoopResult one = traceBareLoop(scene, pool, closest, run.shadowRays, threads, false);
    BareLoopResult streams = traceBareLoop(scene, pool, closest, run.shadowRays, threads, true);
    run.bareClosest = one.closest;
    run.bareShadow = one.shadow;
    run.bareRaysPerSecond = one.raysPerSecond();
    run.streamRaysPerSecond = streams.raysPerSecond();
    const BareLoopResult random = traceRandomLoop(scene, closest, run.shadowRays, threads, 11);
    run.randomRaysPerSecond = random.raysPerSecond();
}

PathLabRun renderInChild(const PathLabConfig& c, const std::string& sceneName, int spp, int threads) {
    Scene scene = scenes::loadScene(sceneName, 512, 512);
    RenderSettings st;
    st.algorithm = c.algorithm;
    st.russianRoulette = c.russianRoulette;
    st.maxLength = 10;
    ProgressiveRenderer r(scene, st, c.techniqueImages, threads);
    if (c.thumbnailFactor > 1) {
        TechniqueResolution res{c.thumbnailFactor, {}};
        if (c.oneFull) res.full.assign(size_t(r.integrator().plan().slotCount()), false);
        if (c.oneFull) res.full[size_t(r.integrator().plan().slot(1, 2))] = true;
        r.setTechniqueResolution(res);
    }
    r.renderIteration();  // warm-up: page in buffers, spin up threads
    r.reset();
    for (int i = 0; i < spp; ++i) r.renderIteration();
    PathLabRun run;
    run.spp = spp;
    run.seconds = r.seconds();
    run.samplesPerSecond = double(spp) * 512 * 512 / r.seconds();
    run.rays = r.rays();
    run.shadowRays = r.shadowRays();
    run.raysPerSecond = double(r.rays()) / r.seconds();
    rusage u{};
    getrusage(RUSAGE_SELF, &u);
    run.peakMB = u.ru_maxrss / 1024.0;  // before the bare loop's ray pool
    run.techniqueMB = double(r.film().techniqueBytes()) / 1e6;
    if (c.bareLoop) timeBareLoop(scene, st, threads, run);
    return run;
}

}  // namespace

PathLabRun runPathLab(const PathLabConfig& c, const std::string& scene, int spp, int threads) {
    int fd[2];
    if (pipe(fd) != 0) throw std::runtime_error("pathlab-bench: pipe failed");
    pid_t pid = fork();
    if (pid == 0) {
        close(fd[0]);
        try {
            PathLabRun r = renderInChild(c, scene, spp, threads);
            if (write(fd[1], &r, sizeof r) != sizeof r) _exit(1);
        } catch (const std::exception& e) {
            std::fprintf(stderr, "pathlab-bench: %s\n", e.what());
            _exit(1);
        }
        _exit(0);
    }
    close(fd[1]);
    PathLabRun r;
    ssize_t n = read(fd[0], &r, sizeof r);
    close(fd[0]);
    int status = 0;
    waitpid(pid, &status, 0);
    if (n != sizeof r) throw std::runtime_error("configuration '" + c.name + "' on " + scene + " failed");
    return r;
}

}  // namespace pl::bench
