// Error against run time (docs/notation.md, "Error against run time"): each configuration (algorithm,
// heuristic, technique mask) renders progressively for the same budget;
// at geometrically spaced checkpoints (budget / 2^(n-1), ..., budget / 2,
// budget) its image is compared with a reference (error_metrics.h). N
// independent runs with different seeds give the mean and the spread.
// Unbiased Monte Carlo has MSE ~ 1/N: slope -1 on a log-log plot against
// time, and the efficiency 1 / (MSE * time) (Veach) says which algorithm wins.
//
// Per technique, the UNWEIGHTED image of (s,t) is that technique's own
// estimate of all light of length k = s + t - 1, so it is compared with the
// reference's part of that length: which technique is best for which effect.
#pragma once
#include <functional>
#include <string>
#include <vector>
#include "renderer/bpt.h"
#include "error_metrics.h"
#include "renderer/film.h"
#include "renderer/scene.h"

namespace pl {

struct ReferenceImages {
    Image image;                 // lengths 1 .. K
    std::vector<Image> lengths;  // lengths[k-1]: only length k (empty: no per-technique errors)
    std::string source;          // "analytic: <formula>" or the file it came from
    double relMseFloor = 0;      // relMSE its own noise adds to every measurement (0: analytic)
    int maxLength = 0;           // K it was made for (0: unknown)
};

struct ConvergenceConfig {
    std::string label;  // as the user wrote it: "bpt:power", "pt", "bpt:mask=s0,s1"
    RenderSettings settings;
};

// "pt,lt,bpt:balance,bpt:power,bpt:uniform,bpt:mask=all,-s0t3": items
// start with pt, lt or bpt; options after ':' are balance | power | uniform
// | rr | explicit | mask=LIST, where LIST (TechniqueMask syntax, commas
// allowed) runs to the next item. `base` gives everything not named.
// Throws std::invalid_argument with a one-line message.
std::vector<ConvergenceConfig> parseConfigurations(const std::string& list, const RenderSettings& base);

struct ConvergenceBudget {
    double seconds = 0;   // > 0: wall-clock render time (error evaluation is not counted)
    uint64_t spp = 0;     // otherwise: samples per pixel (deterministic: for tests)
    int checkpoints = 8;  // geometric, ratio 2, the last one at the budget
};
// The checkpoint schedule, ascending: total / 2^(count-1) ... total.
std::vector<double> checkpointSchedule(double total, int count);

struct TechniqueError {
    Technique st;
    ErrorMetrics error;  // unweighted (s,t) image against the reference's length-k part
};

struct Checkpoint {
    double seconds = 0;  // render time so far
    uint64_t spp = 0;
    ErrorMetrics error;
    std::vector<TechniqueError> techniques;  // when asked for and the reference has its lengths
};

struct ConvergenceRun {
    uint64_t seed = 0;
    std::vector<Checkpoint> points;  // one per schedule entry (an iteration passing two repeats it)
    Image image;                     // at the end of the budget
    SampleCounters counters;
};

struct ConvergenceRunOptions {
    int threads = 0;
    bool perTechnique = false;
    std::function<void(const Checkpoint&)> onCheckpoint;            // progress
    std::function<void(double seconds, uint64_t spp)> onIteration;  // after every iteration (a progress line)
};

ConvergenceRun runConvergence(const Scene& scene, const ConvergenceConfig& config, const ReferenceImages& ref,
                              const ConvergenceBudget& budget, uint64_t seed, const ConvergenceRunOptions& options);

// Mean and spread of independent runs at each checkpoint.
struct SeriesPoint {
    int checkpoint = 0;
    double seconds = 0, spp = 0;      // means over runs
    double relMse = 0, relMseSd = 0;  // mean and standard deviation over runs
    double relMseMin = 0, relMseMax = 0;
    double rmse = 0, mape = 0, mse = 0;  // means
    double efficiency = 0;               // 1 / (relMSE * seconds)
};
struct ConvergenceSeries {
    std::string label;
    int runs = 0;
    std::vector<SeriesPoint> points;  // checkpoints where some run had more samples than at the previous one
};
ConvergenceSeries summarise(const std::string& label, const std::vector<ConvergenceRun>& runs);

// Least-squares slope of log(y) against log(x) (points with x, y > 0).
double logLogSlope(const std::vector<double>& x, const std::vector<double>& y);

}  // namespace pl
