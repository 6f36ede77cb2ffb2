// Contributions that wait for their shadow rays. Without an observer (and
// without vertex merging), a technique hands its contribution here with the
// index of its segment in a ShadowBatch; flush() traces the batch and adds
// the visible ones to their sinks in the order they were made: the same sums,
// bit for bit, as adding each at once. Contributions without a shadow ray (s = 0, t = 0, or rays
// answered at once) wait in the same queue, to keep that order.
#pragma once
#include <vector>
#include "contribution.h"
#include "shadow_batch.h"

namespace pl {

class PendingContributions {
public:
    ShadowBatch& shadows() { return shadows_; }
    // c goes to `sink` if `visible` and, for ray >= 0, its segment is unoccluded.
    void add(ContributionSink& sink, const Contribution& c, int ray, bool visible) {
        if (!visible) return;
        items_.push_back({c, &sink, ray});
    }
    // Enough waiting to fill several packets (or to bound the memory): time to flush.
    bool full() const { return shadows_.rays() >= 128 || items_.size() >= 1024; }
    bool empty() const { return items_.empty() && shadows_.empty(); }
    void flush(const Scene& scene) {
        shadows_.trace(scene);
        for (const Item& i : items_)
            if (i.ray < 0 || shadows_.visible(i.ray)) i.sink->add(i.c);
        items_.clear();
        shadows_.clear();
    }

private:
    struct Item {
        Contribution c;
        ContributionSink* sink;
        int ray;
    };
    std::vector<Item> items_;
    ShadowBatch shadows_;
};

}  // namespace pl
