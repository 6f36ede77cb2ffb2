// The built-in tours: assets/tours/NAME.json, found like the classroom scenes
// (scenes/asset_dir.cpp: $PATHLAB_ASSETS, ../assets next to the executable,
// the source tree's assets/).
#pragma once
#include <string>
#include <vector>
#include "tour_json.h"

namespace pl::app {

struct TourEntry {
    std::string name, file, title;
    size_t steps = 0;
};
// Sorted by name; a tour that does not load is listed with its error as title.
std::vector<TourEntry> builtinTours();
// NAME (assets/tours/NAME.json) or a file. Throws std::runtime_error with one line.
std::string tourPath(const std::string& nameOrFile);
Tour findTour(const std::string& nameOrFile, const StateCheck& extra = {});

}  // namespace pl::app
