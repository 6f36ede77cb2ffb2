// What the user chose to render: the algorithm (its technique set), the MIS
// heuristic, the longest path, Russian roulette, the seed and the technique
// list (docs/notation.md, "Subpaths and techniques").
#pragma once
#include <cstdint>
#include <string>
#include "mis.h"
#include "sampler.h"
#include "technique.h"

namespace pl {

// Path tracing and light tracing are BPT with fewer techniques:
// PT = {s <= 1, t >= 2}, LT = {t <= 1}.
enum class Algorithm { PT, LT, BPT };
const char* algorithmName(Algorithm a);

struct RenderSettings {
    Algorithm algorithm = Algorithm::BPT;
    MisHeuristic heuristic = MisHeuristic::Power;
    int maxLength = 10;            // k = 1 .. maxLength segments
    bool russianRoulette = false;  // its probability is part of every pdf
    uint64_t seed = 1;
    std::string techniques = "all";  // TechniqueMask::parse syntax, intersected with the algorithm's set
    bool explicitMis = false;        // use the explicit weights even when the recursive ones apply
    SamplerKind sampler = SamplerKind::Independent;  // where the random numbers come from (sampler.h)
    std::string paths;  // light path expression (path_expression.h): only these paths; empty: all
};

// The techniques the algorithm uses, intersected with the user's list.
TechniqueMask techniqueMask(const RenderSettings& settings);

}  // namespace pl
