// Ideal mirror: a delta lobe. fs = R delta(w - mirror(w')) / |cos|.
#pragma once
#include "vecmath.h"

namespace pl::mirror {

inline Vec3 sample(const Vec3& wFixLocal) { return {-wFixLocal.x, -wFixLocal.y, wFixLocal.z}; }

}  // namespace pl::mirror
