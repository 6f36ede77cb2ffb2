#include "difference_view.h"
#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace pl::viz {

Rgba8Image differenceImage(const Image& a, const Image& b, float exposure, DifferenceStats* stats) {
    if (a.width != b.width || a.height != b.height)
        throw std::invalid_argument("the images differ in size (" + std::to_string(a.width) + "x" +
                                    std::to_string(a.height) + " and " + std::to_string(b.width) + "x" +
                                    std::to_string(b.height) + ")");
    Rgba8Image out(a.width, a.height);
    const float gain = std::exp2(exposure);
    double sum = 0, mx = 0;
    for (int y = 0; y < a.height; ++y)
        for (int x = 0; x < a.width; ++x) {
            const double d = double(luminance(a.at(x, y))) - double(luminance(b.at(x, y)));
            sum += std::abs(d);
            mx = std::max(mx, std::abs(d));
            const float v = std::sqrt(std::clamp(float(std::abs(d)) * gain, 0.f, 1.f));
            uint8_t* p = out.at(x, y);
            const auto c = uint8_t(std::lround(v * 255.f));
            p[0] = d > 0 ? c : 0;
            p[1] = uint8_t(c / 5);
            p[2] = d < 0 ? c : 0;
            p[3] = 255;
        }
    if (stats) *stats = {a.width * a.height > 0 ? sum / double(a.width * a.height) : 0.0, mx};
    return out;
}

}  // namespace pl::viz
