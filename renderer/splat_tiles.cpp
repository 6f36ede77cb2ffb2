#include "splat_tiles.h"
#include <tbb/parallel_for.h>

namespace pl {

SplatTiles::SplatTiles(int height, int rowBlock)
    : height_(height),
      rowBlock_(std::max(1, rowBlock)),
      rows_(rowBlock_ * ((kRows + rowBlock_ - 1) / rowBlock_)),
      tiles_(size_t((height + rows_ - 1) / rows_)) {}

int SplatTiles::endRow(int tile) const { return std::min(height_, (tile + 1) * rows_); }

void SplatTiles::deposit(Film& film, tbb::task_arena& arena) {
    const int block = film.techniqueRowBlock(), blocks = (film.height() + block - 1) / block;
    const int bands = std::max(1, std::min(arena.max_concurrency(), blocks));
    auto start = [&](int b) { return size_t(std::min(film.height(), blocks * b / bands * block)) * film.width(); };
    arena.execute([&] {
        tbb::parallel_for(0, bands, [&](int b) {
            const size_t begin = start(b), end = start(b + 1);
            for (const std::vector<Splat>& tile : tiles_) film.addSplats(tile, begin, end);
        });
    });
    clear();
}

void SplatTiles::clear() {
    for (std::vector<Splat>& tile : tiles_) tile.clear();
}

size_t SplatTiles::bytes() const {
    size_t n = 0;
    for (const std::vector<Splat>& tile : tiles_) n += tile.capacity() * sizeof(Splat);
    return n;
}

}  // namespace pl
