// The median, minimum and maximum of a configuration's runs.
#pragma once
#include <algorithm>
#include <vector>

namespace pl::bench {

struct RunStats {
    double median = 0, min = 0, max = 0;
};

// The median of an even count is the mean of the two middle values.
inline RunStats runStats(std::vector<double> v) {
    if (v.empty()) return {};
    std::sort(v.begin(), v.end());
    const size_t n = v.size();
    const double median = n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
    return {median, v.front(), v.back()};
}

}  // namespace pl::bench
