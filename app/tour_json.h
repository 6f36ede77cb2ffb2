// Tours as JSON files (the format: README, "Tours"). A broken tour is one
// line naming the file, the step (number from 1 and title) and the field:
//   "lecture.json: step 3 'Local path sampling': 'claims[0].below': expected a number"
#pragma once
#include <functional>
#include <nlohmann/json.hpp>
#include <string>
#include "tour.h"

namespace pl::app {

// An extra check of each step's resolved state (e.g. the window's full
// stateFromJson); throws std::runtime_error("'field': reason").
using StateCheck = std::function<void(const nlohmann::json& state)>;

// Throws std::runtime_error("step N 'title': 'field': reason") or "'field': reason".
Tour tourFromJson(const nlohmann::json& j, const StateCheck& extra = {});
nlohmann::json tourToJson(const Tour& tour);
// Throws std::runtime_error("FILE: ...").
Tour loadTour(const std::string& path, const StateCheck& extra = {});
void saveTour(const std::string& path, const Tour& tour);

}  // namespace pl::app
