// Evaluating a tour's claims (tour.h: Claim): each step rendered headless at
// its check size and samples per pixel with fixed seeds, each claim measured
// on that render and compared with its bound.
#pragma once
#include <map>
#include <string>
#include <vector>
#include "renderer/image.h"
#include "tour.h"

namespace pl::app {

struct ClaimResult {
    size_t step = 0;  // index into tour.steps
    std::string stepTitle, text;
    double value = 0;    // what was measured
    std::string bound;   // "< 0.01", "= 0", ...
    std::string detail;  // e.g. both relMSEs of a comparison
    bool pass = false;
};

// References already rendered (by scene, settings, size and samples), shared
// by the claims of a tour: steps that compare on the same scene render it once.
using ReferenceCache = std::map<std::string, Image>;

// Every claim of step i. Throws std::runtime_error with one line when the
// step cannot be rendered (unknown scene, no closed form for "analytic").
std::vector<ClaimResult> evaluateClaims(const Tour& tour, size_t i, int threads = 0, ReferenceCache* cache = nullptr);

// "step 5 'Light tracing' | under LT ... | measured 0.00012 | bound < 0.01 | PASS"
std::string formatClaimResult(const ClaimResult& r);

}  // namespace pl::app
