// What one vertex merge produced for one sample (vertex_merging.h), as the
// merge computed it: the eye vertex z = z_{t-1}, the stored light vertex
// y = y_{s-1} it merged with, the factors of
//   f/p = beta(z) fs(z; wi_y) beta(y) / (pi r^2 N_L)
// (Georgiev et al. 2012, eq. 15's kernel with a disk), the merged path's
// densities and the MIS weight the render used.
#pragma once
#include <cstdint>
#include "mis.h"
#include "vecmath.h"

namespace pl {

struct MergeSample {
    int s = 0, t = 0;                          // y_{s-1} merged with z_{t-1}, k = s + t - 2
    uint32_t lightVertex = 0;                  // y's index in the iteration's LightVertexStore
    double radius = 0.0;                       // the iteration's r
    float kernel = 0.f;                        // 1 / (pi r^2 N_L)
    Rgb betaZ{0.f}, fsZ{0.f};                  // beta(z_{t-1}); fs at z towards y's incoming direction
    Rgb betaY{0.f};                            // beta(y_{s-1}): the stored photon's throughput
    const PathDensities* densities = nullptr;  // x0 .. xk of the merged path (VertexMerging::fillMergeDensities)
    bool inClass = true;  // the merged path matches the render's path expression (or there is none)
};

}  // namespace pl
