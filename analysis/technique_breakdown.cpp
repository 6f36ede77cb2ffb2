#include "technique_breakdown.h"

namespace pl {

TechniqueBreakdown techniqueBreakdown(const std::vector<PixelStatistics>& per) {
    TechniqueBreakdown b;
    if (per.empty()) return b;
    for (const PixelStatistics& p : per) {
        b.heuristics.push_back(p.heuristic);
        b.totals.push_back(p.value);
    }
    const size_t slots = per[0].techniques.size();
    for (size_t j = 0; j < slots; ++j) {
        TechniqueBreakdown::Row row;
        row.st = per[0].techniques[j].st;
        bool any = false;
        for (const PixelStatistics& p : per) {
            const TechniqueStatistics& t = j < p.techniques.size() ? p.techniques[j] : TechniqueStatistics{};
            row.weighted.push_back(t.value);
            any = any || t.count > 0;
        }
        row.unweighted = per[0].techniques[j].unweighted;
        row.unweightedStdError = per[0].techniques[j].unweightedStdError;
        if (any) b.rows.push_back(row);
    }
    return b;
}

}  // namespace pl
