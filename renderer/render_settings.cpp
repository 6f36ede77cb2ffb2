#include "render_settings.h"

namespace pl {

const char* algorithmName(Algorithm a) {
    switch (a) {
    case Algorithm::PT: return "pt";
    case Algorithm::LT: return "lt";
    case Algorithm::BPT: return "bpt";
    case Algorithm::PPM: return "ppm";
    case Algorithm::BPM: return "bpm";
    case Algorithm::VCM: return "vcm";
    }
    return "?";
}

bool algorithmFromName(const std::string& name, Algorithm& out) {
    for (Algorithm a : kAlgorithms)
        if (name == algorithmName(a)) {
            out = a;
            return true;
        }
    return false;
}

const char* samplerName(SamplerKind k) { return k == SamplerKind::Sobol ? "sobol" : "independent"; }

TechniqueMask techniqueMask(const RenderSettings& st) {
    TechniqueMask m = TechniqueMask::parse(st.techniques, st.maxLength);
    for (int k = 1; k <= st.maxLength; ++k)
        for (int s = 0; s <= k + 1; ++s) {
            int t = k + 1 - s;
            bool inAlgo = st.algorithm == Algorithm::BPT || (st.algorithm == Algorithm::PT && s <= 1 && t >= 2) ||
                          (st.algorithm == Algorithm::LT && t <= 1) || st.algorithm == Algorithm::VCM ||
                          ((st.algorithm == Algorithm::PPM || st.algorithm == Algorithm::BPM) && s == 0);
            if (!inAlgo) m.set(s, t, false);
        }
    return m;
}

}  // namespace pl
