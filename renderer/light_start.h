// The start of a light subpath (Veach 1997, sec. 10.2): y0, a light picked by
// power with a point on it, and the walk's first ray, in the direction sampled
// from its emission. BPT's light walk and vertex merging's stored light
// subpaths start the same way, with the same random numbers.
#pragma once
#include <vector>
#include "path_vertex.h"
#include "random_walk.h"
#include "sampler.h"
#include "scene.h"

namespace pl {

struct LightStart {
    int light = -1;    // index of the picked light
    float pick = 0.f;  // its pick probability
};

// Appends y0 to y and sets `ray`; false (nothing appended) when the sampled
// emission has zero density.
bool startLightSubpath(const Scene& scene, Sampler& rng, std::vector<PathVertex>& y, WalkRay& ray, LightStart& start);

}  // namespace pl
