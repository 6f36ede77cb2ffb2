// One weighted sample of one technique (s,t), as the film receives it.
#pragma once
#include "technique.h"
#include "vecmath.h"

namespace pl {

struct Contribution {
    Technique st;
    int slot = -1;        // TechniquePlan slot
    int x = 0, y = 0;     // pixel (t <= 1: the splat's pixel)
    Rgb weighted{0.f};    // w * f / p
    Rgb unweighted{0.f};  // f / p
    float weight = 0.f;   // w
    bool splat = false;   // t <= 1: lands on another pixel than the sample's own
    bool merge = false;   // a vertex merge of y_{s-1} and z_{t-1} (k = s + t - 2, vertex_merging.h)
    // Its technique, or for a merge its merging cell.
    Technique technique() const { return merge ? Technique::mergeCell(st.s + st.t - 2) : st; }
};

class ContributionSink {
public:
    virtual ~ContributionSink() = default;
    virtual void add(const Contribution& c) = 0;
};

}  // namespace pl
