// At which resolution the film accumulates each technique's images. A slot
// marked `full` keeps 8 floats per film pixel; with thumbnailFactor > 1 every
// slot also keeps 8 floats per thumbnail pixel, the sums over a
// thumbnailFactor x thumbnailFactor block of film pixels (a grid of
// thumbnails then costs 1/factor^2 of the full-resolution buffers). Slots are
// plain indices into the technique plan, whatever technique they stand for.
#pragma once
#include <vector>

namespace pl {

struct TechniqueResolution {
    int thumbnailFactor = 1;  // 1: no thumbnail buffers
    std::vector<bool> full;   // per slot; missing slots are not at full resolution

    static TechniqueResolution allFull(int slots) { return {1, std::vector<bool>(size_t(slots), true)}; }
    bool isFull(int slot) const { return slot >= 0 && size_t(slot) < full.size() && full[size_t(slot)]; }
    bool operator==(const TechniqueResolution&) const = default;
};

}  // namespace pl
