#include "convergence.h"
#include <cmath>
#include <sstream>
#include <stdexcept>
#include "renderer/progressive_renderer.h"

namespace pl {

namespace {
bool startsWithAlgorithm(const std::string& item) {
    auto head = item.substr(0, item.find(':'));
    return head == "pt" || head == "lt" || head == "bpt" || head == "ppm" || head == "bpm" || head == "vcm";
}
Algorithm algorithmFromName(const std::string& head) {
    for (Algorithm a : {Algorithm::PT, Algorithm::LT, Algorithm::PPM, Algorithm::BPM, Algorithm::VCM})
        if (head == algorithmName(a)) return a;
    return Algorithm::BPT;
}
std::string trim(const std::string& s) {
    size_t a = s.find_first_not_of(" \t"), b = s.find_last_not_of(" \t");
    return a == std::string::npos ? "" : s.substr(a, b - a + 1);
}
}  // namespace

std::vector<ConvergenceConfig> parseConfigurations(const std::string& list, const RenderSettings& base) {
    // Split at commas; a piece that does not start with an algorithm continues the previous mask.
    std::vector<std::string> items;
    std::stringstream ss(list);
    std::string piece;
    while (std::getline(ss, piece, ',')) {
        piece = trim(piece);
        if (piece.empty()) continue;
        if (startsWithAlgorithm(piece) || items.empty() || items.back().find("mask=") == std::string::npos) {
            if (!startsWithAlgorithm(piece))
                throw std::invalid_argument(
                    "--algos: '" + piece +
                    "' is not pt, lt, bpt, ppm, bpm or vcm[:balance|power|uniform|rr|explicit|mask=...]");
            items.push_back(piece);
        } else {
            items.back() += "," + piece;
        }
    }
    if (items.empty()) throw std::invalid_argument("--algos: empty list");
    std::vector<ConvergenceConfig> out;
    for (const std::string& item : items) {
        ConvergenceConfig c;
        c.label = item;
        c.settings = base;
        c.settings.techniques = "all";
        std::string head = item.substr(0, item.find(':'));
        c.settings.algorithm = algorithmFromName(head);
        std::string rest = item.size() > head.size() ? item.substr(head.size() + 1) : "";
        if (item.size() > head.size() && rest.empty())
            throw std::invalid_argument("--algos: nothing after ':' in '" + item + "'");
        while (!rest.empty()) {
            if (rest.rfind("mask=", 0) == 0) {
                c.settings.techniques = rest.substr(5);
                (void)TechniqueMask::parse(c.settings.techniques, c.settings.maxLength);  // throws on a bad list
                break;
            }
            size_t colon = rest.find(':');
            std::string opt = rest.substr(0, colon);
            rest = colon == std::string::npos ? "" : rest.substr(colon + 1);
            if (opt == "balance")
                c.settings.heuristic = MisHeuristic::Balance;
            else if (opt == "power")
                c.settings.heuristic = MisHeuristic::Power;
            else if (opt == "uniform")
                c.settings.heuristic = MisHeuristic::Uniform;
            else if (opt == "rr")
                c.settings.russianRoulette = true;
            else if (opt == "explicit")
                c.settings.explicitMis = true;
            else if (opt == "sobol")
                c.settings.sampler = SamplerKind::Sobol;
            else
                throw std::invalid_argument("--algos: unknown option '" + opt + "' in '" + item +
                                            "' (use balance, power, uniform, rr, explicit, sobol or mask=LIST)");
        }
        out.push_back(c);
    }
    return out;
}

std::vector<double> checkpointSchedule(double total, int count) {
    std::vector<double> out;
    count = std::max(count, 1);
    for (int i = count - 1; i >= 0; --i) out.push_back(total / std::exp2(double(i)));
    return out;
}

ConvergenceRun runConvergence(const Scene& scene, const ConvergenceConfig& config, const ReferenceImages& ref,
                              const ConvergenceBudget& budget, uint64_t seed, const ConvergenceRunOptions& opt) {
    RenderSettings st = config.settings;
    st.seed = seed;
    const bool perTechnique = opt.perTechnique && !ref.lengths.empty();
    ProgressiveRenderer r(scene, st, perTechnique, opt.threads);
    const bool timed = budget.seconds > 0;
    std::vector<double> schedule =
        checkpointSchedule(timed ? budget.seconds : double(std::max<uint64_t>(budget.spp, 1)), budget.checkpoints);
    if (!timed)
        for (double& s : schedule) s = std::max(1.0, std::round(s));  // whole samples per pixel
    ConvergenceRun run;
    run.seed = seed;
    const TechniquePlan& plan = r.integrator().plan();
    size_t next = 0;
    while (next < schedule.size()) {
        r.renderIteration();
        if (opt.onIteration) opt.onIteration(r.seconds(), r.film().iterations());
        const double progress = timed ? r.seconds() : double(r.film().iterations());
        if (progress < schedule[next]) continue;
        Checkpoint cp;
        cp.seconds = r.seconds();
        cp.spp = r.film().iterations();
        Image img = r.film().image();
        cp.error = errorMetrics(img, ref.image);
        if (perTechnique)
            for (int slot = 0; slot < plan.slotCount(); ++slot) {
                const Technique& t = plan.slotTechnique(slot);
                if (t.k() > int(ref.lengths.size())) continue;
                cp.techniques.push_back(
                    {t, errorMetrics(r.film().techniqueImage(slot, Film::TechniqueImage::Unweighted),
                                     ref.lengths[t.k() - 1])});
            }
        if (opt.onCheckpoint) opt.onCheckpoint(cp);
        while (next < schedule.size() && progress >= schedule[next]) {
            run.points.push_back(cp);
            ++next;
        }
        if (next == schedule.size()) run.image = std::move(img);
    }
    run.counters = r.film().counters(-1);
    return run;
}

ConvergenceSeries summarise(const std::string& label, const std::vector<ConvergenceRun>& runs) {
    ConvergenceSeries s;
    s.label = label;
    s.runs = int(runs.size());
    if (runs.empty()) return s;
    size_t n = runs[0].points.size();
    for (const ConvergenceRun& r : runs) n = std::min(n, r.points.size());
    for (size_t i = 0; i < n; ++i) {
        if (i > 0) {
            bool advanced = false;
            for (const ConvergenceRun& r : runs) advanced = advanced || r.points[i].spp != r.points[i - 1].spp;
            if (!advanced) continue;
        }
        SeriesPoint p;
        p.checkpoint = int(i);
        p.relMseMin = INFINITY;
        p.relMseMax = -INFINITY;
        for (const ConvergenceRun& r : runs) {
            const Checkpoint& c = r.points[i];
            p.seconds += c.seconds;
            p.spp += double(c.spp);
            p.relMse += c.error.relMse;
            p.rmse += c.error.rmse;
            p.mape += c.error.mape;
            p.mse += c.error.mse;
            p.relMseMin = std::min(p.relMseMin, c.error.relMse);
            p.relMseMax = std::max(p.relMseMax, c.error.relMse);
        }
        const double m = double(runs.size());
        p.seconds /= m;
        p.spp /= m;
        p.relMse /= m;
        p.rmse /= m;
        p.mape /= m;
        p.mse /= m;
        double var = 0;
        for (const ConvergenceRun& r : runs)
            var += (r.points[i].error.relMse - p.relMse) * (r.points[i].error.relMse - p.relMse);
        p.relMseSd = runs.size() > 1 ? std::sqrt(var / (m - 1)) : 0.0;
        p.efficiency = p.relMse > 0 && p.seconds > 0 ? 1.0 / (p.relMse * p.seconds) : 0.0;
        s.points.push_back(p);
    }
    return s;
}

double logLogSlope(const std::vector<double>& x, const std::vector<double>& y) {
    double sx = 0, sy = 0, sxx = 0, sxy = 0;
    int n = 0;
    for (size_t i = 0; i < std::min(x.size(), y.size()); ++i) {
        if (!(x[i] > 0) || !(y[i] > 0)) continue;
        const double lx = std::log(x[i]), ly = std::log(y[i]);
        sx += lx;
        sy += ly;
        sxx += lx * lx;
        sxy += lx * ly;
        ++n;
    }
    const double den = n * sxx - sx * sx;
    if (n < 2 || !(std::abs(den) > 0)) return NAN;
    return (n * sxy - sx * sy) / den;
}

}  // namespace pl
