// Deterministic splatting. In one iteration the rows of the image are cut
// into fixed tiles that threads render in any order; the splats (t <= 1) a
// tile makes are kept in the order they were made and added to the film
// after the pass, tile by tile. Each pixel then sums its splats in the same
// order whatever the number of threads: the image is a pure function of
// scene, settings, seed and samples per pixel.
// Cost: one Splat (36 bytes) per splat of an iteration (at 512x512 about
// three per pixel, 30 MB), and the splats are read once per worker thread
// when they are added (each thread adds those of its own band of pixels).
#pragma once
#include <vector>
#include "contribution.h"
#include "film.h"

#include <tbb/task_arena.h>

namespace pl {

class SplatTiles {
public:
    static constexpr int kRows = 4;  // rows per tile, at least
    // `rowBlock`: tiles start at multiples of it (Film::techniqueRowBlock), so
    // that no two threads add to the same thumbnail row.
    explicit SplatTiles(int height, int rowBlock = 1);

    int count() const { return int(tiles_.size()); }
    int firstRow(int tile) const { return tile * rows_; }
    int rowBlock() const { return rowBlock_; }
    int endRow(int tile) const;
    std::vector<Splat>& splats(int tile) { return tiles_[size_t(tile)]; }

    // Adds every tile's splats to the film in tile order, in parallel over
    // bands of rows (starting at multiples of the film's technique row
    // block), and empties the tiles (keeping their memory).
    void deposit(Film& film, tbb::task_arena& arena);
    void clear();
    size_t bytes() const;

private:
    int height_, rowBlock_, rows_;
    std::vector<std::vector<Splat>> tiles_;
};

// The sink a tile renders into: own-pixel contributions go to the film at
// once, splats into the tile's list.
class TileSink final : public ContributionSink {
public:
    TileSink(Film& film, std::vector<Splat>& splats) : film_(film), splats_(splats) {}
    void add(const Contribution& c) override {
        if (!film_.accept(c)) return;
        if (c.splat)
            film_.toSplat(c, splats_.emplace_back());
        else
            film_.addOwnPixel(c);
    }

private:
    Film& film_;
    std::vector<Splat>& splats_;
};

}  // namespace pl
