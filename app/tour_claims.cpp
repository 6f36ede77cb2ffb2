#include "tour_claims.h"
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>
#include "analysis/error_metrics.h"
#include "tour_render.h"

namespace pl::app {

namespace {

std::string fmt(double v) {
    char b[32];
    std::snprintf(b, sizeof b, "%.4g", v);
    return b;
}

// Pixel bounds of a relative region, at least one pixel.
struct PixelRect {
    int x0, y0, x1, y1;  // [x0, x1) x [y0, y1)
};
PixelRect pixels(const Region& r, int w, int h) {
    PixelRect p{int(std::floor(r.x0 * w)), int(std::floor(r.y0 * h)), int(std::ceil(r.x1 * w)),
                int(std::ceil(r.y1 * h))};
    p.x1 = std::clamp(std::max(p.x1, p.x0 + 1), 1, w);
    p.y1 = std::clamp(std::max(p.y1, p.y0 + 1), 1, h);
    p.x0 = std::clamp(p.x0, 0, p.x1 - 1);
    p.y0 = std::clamp(p.y0, 0, p.y1 - 1);
    return p;
}

Image crop(const Image& im, const Region& r) {
    const PixelRect p = pixels(r, im.width, im.height);
    Image out(p.x1 - p.x0, p.y1 - p.y0);
    for (int y = p.y0; y < p.y1; ++y)
        for (int x = p.x0; x < p.x1; ++x) out.set(x - p.x0, y - p.y0, im.at(x, y));
    return out;
}

double meanLuminance(const Image& im) {
    double sum = 0;
    for (int y = 0; y < im.height; ++y)
        for (int x = 0; x < im.width; ++x) sum += luminance(im.at(x, y));
    return im.width * im.height > 0 ? sum / (double(im.width) * im.height) : 0;
}

// The weighted image of technique (s,t), or a black image when it has no
// buffer (impossible or switched off: it contributes nothing).
Image techniqueImage(const StepRender& r, std::pair<int, int> st, Film::TechniqueImage kind) {
    const int slot = r.plan().active(st.first, st.second) ? r.plan().slot(st.first, st.second) : -1;
    if (slot < 0) return Image(r.film().width(), r.film().height());
    return r.film().techniqueImage(slot, kind);
}

void compare(ClaimResult& res, const Claim& c) {
    if (c.below) {
        res.bound = "< " + fmt(*c.below);
        res.pass = res.value < *c.below;
    } else {
        res.bound = "> " + fmt(*c.above);
        res.pass = res.value > *c.above;
    }
}

void regionMean(const Claim& c, const StepRender& r, ClaimResult& res) {
    const Image im =
        c.image.technique ? techniqueImage(r, *c.image.technique, techniqueImageKind(c.image.kind)) : r.film().image();
    res.value = meanLuminance(crop(im, c.region));
    compare(res, c);
}

// Share of the image: sum of the technique's weighted image over the image's sum.
void contributes(const Claim& c, const StepRender& r, ClaimResult& res) {
    const double total = meanLuminance(r.film().image());
    const double part = meanLuminance(techniqueImage(r, c.technique, Film::TechniqueImage::Weighted));
    res.value = total > 0 ? part / total : part;
    res.detail = r.plan().active(c.technique.first, c.technique.second) ? "" : "technique not active";
    if (c.expect) {
        res.bound = "> " + fmt(c.above.value_or(0));
        res.pass = res.value > c.above.value_or(0);
    } else {
        res.bound = "= 0";
        res.pass = res.value == 0;
    }
}

// max |sum_j weighted_j - image| / (|image| + 1e-3) over pixels and channels.
void weightedSum(const Claim& c, const StepRender& r, ClaimResult& res) {
    const Image final = r.film().image();
    std::vector<double> sum(final.rgb.size(), 0.0);
    for (int slot = 0; slot < r.plan().slotCount(); ++slot) {
        const Image w = r.film().techniqueImage(slot, Film::TechniqueImage::Weighted);
        for (size_t i = 0; i < sum.size(); ++i) sum[i] += w.rgb[i];
    }
    double maxRel = 0;
    for (size_t i = 0; i < sum.size(); ++i)
        maxRel = std::max(maxRel, std::abs(sum[i] - final.rgb[i]) / (std::abs(final.rgb[i]) + 1e-3));
    res.value = maxRel;
    res.detail = std::to_string(r.plan().slotCount()) + " technique images";
    compare(res, c);
}

// Active techniques sampling length k, or whether the path class is sampled.
void coverage(const Claim& c, const TechniquePlan& plan, ClaimResult& res) {
    if (c.pathClass.empty()) {
        int n = 0;
        for (int s = 0; s <= c.length + 1; ++s) n += plan.active(s, c.length + 1 - s);
        res.value = n;
        res.detail = "active techniques of length " + std::to_string(c.length);
    } else {
        const int k = int(std::count(c.pathClass.begin(), c.pathClass.end(), ' '));
        const auto un = plan.uncoveredPathClasses(k);
        res.value = std::find(un.begin(), un.end(), c.pathClass) == un.end() ? 1 : 0;
        res.detail = "1: some active technique samples it, 0: none";
    }
    res.bound = c.expect ? "> 0" : "= 0";
    res.pass = c.expect ? res.value > 0 : res.value == 0;
}

StepSetup patched(const nlohmann::json& state, const nlohmann::json& patch) {
    nlohmann::json s = state;
    s.merge_patch(patch);
    return stepSetup(s);
}

// The claim's reference, rendered once per cache.
Image cachedReference(const Claim& c, const StepSetup& base, const CheckSettings& chk, int threads,
                      ReferenceCache* cache) {
    const std::string key = c.reference + " " + std::to_string(c.referenceSpp) + " " + base.scene + " " + base.camera +
                            " " + std::to_string(base.settings.maxLength) + " " + std::to_string(base.settings.seed) +
                            " " + std::to_string(chk.width) + "x" + std::to_string(chk.height);
    if (cache) {
        auto it = cache->find(key);
        if (it != cache->end()) return it->second;
    }
    Image ref = referenceImage(c.reference, c.referenceSpp, base, chk.width, chk.height, threads);
    if (cache) (*cache)[key] = ref;
    return ref;
}

std::string referenceName(const Claim& c) {
    return c.reference == "analytic" ? std::string("the closed form")
                                     : "BPT " + std::to_string(c.referenceSpp) + " spp";
}

void error(const Claim& c, const StepRender& r, const StepSetup& base, const CheckSettings& chk, int threads,
           ReferenceCache* cache, ClaimResult& res) {
    const Image ref = cachedReference(c, base, chk, threads, cache);
    res.value = errorMetrics(crop(r.film().image(), c.region), crop(ref, c.region)).relMse;
    res.detail = "against " + referenceName(c);
    compare(res, c);
}

// relMSE of a against b over the region, against the reference: ratio a / b.
void lowerError(const Claim& c, const nlohmann::json& state, const CheckSettings& chk, int threads,
                ReferenceCache* cache, ClaimResult& res) {
    const Image ref = cachedReference(c, stepSetup(state), chk, threads, cache);
    double err[2];
    for (int i = 0; i < 2; ++i) {
        const ErrorConfig& e = i == 0 ? c.a : c.b;
        auto r = renderStep(patched(state, e.state), chk.width, chk.height, e.spp, false, threads);
        err[i] = errorMetrics(crop(r->film().image(), c.region), crop(ref, c.region)).relMse;
    }
    res.value = err[1] > 0 ? err[0] / err[1] : INFINITY;
    res.detail = "relMSE " + c.a.label + " " + fmt(err[0]) + ", " + c.b.label + " " + fmt(err[1]) + " against " +
                 referenceName(c);
    res.bound = "< " + fmt(*c.below);
    res.pass = res.value < *c.below;
}

bool needsRender(const Claim& c) {
    return c.kind == "regionMean" || c.kind == "contributes" || c.kind == "weightedSum" || c.kind == "error";
}
bool needsTechniqueImages(const Claim& c) {
    return c.kind == "contributes" || c.kind == "weightedSum" || (c.kind == "regionMean" && c.image.technique);
}

}  // namespace

std::vector<ClaimResult> evaluateClaims(const Tour& tour, size_t i, int threads, ReferenceCache* cache) {
    const TourStep& step = tour.steps.at(i);
    const nlohmann::json state = resolvedState(tour, i);
    const StepSetup setup = stepSetup(state);
    const CheckSettings chk = checkSettings(tour, i);
    bool render = false, plan = false, techniqueImages = false;
    for (const Claim& c : step.claims) {
        render = render || needsRender(c);
        plan = plan || c.kind == "coverage";
        techniqueImages = techniqueImages || needsTechniqueImages(c);
    }
    std::unique_ptr<StepRender> r;  // coverage needs only the plan: no samples
    if (render || plan) r = renderStep(setup, chk.width, chk.height, render ? chk.spp : 0, techniqueImages, threads);
    std::vector<ClaimResult> out;
    for (const Claim& c : step.claims) {
        ClaimResult res;
        res.step = i;
        res.stepTitle = step.title;
        res.text = claimText(c);
        if (c.kind == "regionMean") regionMean(c, *r, res);
        if (c.kind == "contributes") contributes(c, *r, res);
        if (c.kind == "weightedSum") weightedSum(c, *r, res);
        if (c.kind == "coverage") coverage(c, r->plan(), res);
        if (c.kind == "error") error(c, *r, setup, chk, threads, cache, res);
        if (c.kind == "lowerError") lowerError(c, state, chk, threads, cache, res);
        out.push_back(res);
    }
    return out;
}

std::string formatClaimResult(const ClaimResult& r) {
    return "step " + std::to_string(r.step + 1) + " '" + r.stepTitle + "' | " + r.text + " | measured " + fmt(r.value) +
           (r.detail.empty() ? "" : " (" + r.detail + ")") + " | bound " + r.bound + " | " + (r.pass ? "PASS" : "FAIL");
}

}  // namespace pl::app
