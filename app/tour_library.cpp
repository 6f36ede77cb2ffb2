#include "tour_library.h"
#include <algorithm>
#include <filesystem>
#include "scenes/scene_library.h"

namespace pl::app {

namespace fs = std::filesystem;

std::vector<TourEntry> builtinTours() {
    std::vector<TourEntry> out;
    const std::string dir = scenes::assetsDir();
    std::error_code ec;
    if (dir.empty() || !fs::is_directory(fs::path(dir) / "tours", ec)) return out;
    for (const auto& e : fs::directory_iterator(fs::path(dir) / "tours", ec)) {
        if (e.path().extension() != ".json") continue;
        TourEntry t{e.path().stem().string(), e.path().string(), "", 0};
        try {
            Tour tour = loadTour(t.file);
            t.title = tour.title;
            t.steps = tour.steps.size();
        } catch (const std::exception& ex) {
            t.title = std::string("(broken: ") + ex.what() + ")";
        }
        out.push_back(t);
    }
    std::sort(out.begin(), out.end(), [](const TourEntry& a, const TourEntry& b) { return a.name < b.name; });
    return out;
}

std::string tourPath(const std::string& nameOrFile) {
    std::error_code ec;
    if (fs::is_regular_file(nameOrFile, ec)) return nameOrFile;
    const std::string dir = scenes::assetsDir();
    if (!dir.empty() && nameOrFile.find('/') == std::string::npos) {
        for (const char* ext : {"", ".json"}) {
            const fs::path p = fs::path(dir) / "tours" / (nameOrFile + ext);
            if (fs::is_regular_file(p, ec)) return p.string();
        }
    }
    std::string names;
    for (const TourEntry& t : builtinTours()) names += (names.empty() ? "" : ", ") + t.name;
    throw std::runtime_error("unknown tour '" + nameOrFile +
                             "' (not a file; built-in tours: " + (names.empty() ? "none found" : names) + ")");
}

Tour findTour(const std::string& nameOrFile, const StateCheck& extra) { return loadTour(tourPath(nameOrFile), extra); }

}  // namespace pl::app
