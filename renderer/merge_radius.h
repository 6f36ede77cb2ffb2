// The merging radius of progressive photon mapping and vertex merging
// (Hachisuka et al. 2008; Knaus and Zwicker 2011; Georgiev et al. 2012,
// sec. 5): iteration i = 1, 2, ... merges within
//   r_i = r_0 i^((alpha - 1) / 2),
// so the kernel's area pi r_i^2 shrinks as i^(alpha - 1). With 0 < alpha < 1
// the bias (which grows with r^2) and the variance (which grows with 1 / r^2)
// both vanish as the iterations go on. The defaults are SmallVCM's: alpha =
// 0.75 and r_0 = 0.003 times the radius of the scene's bounding sphere.
#pragma once
#include <cmath>
#include <cstdint>
#include "light.h"
#include "render_settings.h"

namespace pl {

struct MergeRadius {
    static constexpr double kDefaultFactor = 0.003;  // r_0 / scene radius
    double r0 = 0.0;
    double alpha = 0.75;

    // r_i for iteration i >= 1.
    double at(uint64_t iteration) const {
        return r0 * std::pow(double(iteration < 1 ? 1 : iteration), 0.5 * (alpha - 1.0));
    }
};

// The settings' radius, or the default for this scene.
inline MergeRadius mergeRadius(const RenderSettings& s, const BoundingSphere& scene) {
    const double r0 = s.mergeRadius > 0.0 ? s.mergeRadius : MergeRadius::kDefaultFactor * scene.radius;
    return {r0, s.mergeAlpha};
}

}  // namespace pl
