#include "tour.h"
#include <cstdio>

namespace pl::app {

using nlohmann::json;

const std::vector<std::string>& tourPanelNames() {
    static const std::vector<std::string> names{"render", "controls", "scene", "grid", "inspector", "error"};
    return names;
}

json resolvedState(const Tour& tour, size_t i) {
    size_t first = 0;
    for (size_t j = 0; j <= i && j < tour.steps.size(); ++j)
        if (!tour.steps[j].inherit) first = j;
    json state = json::object();
    for (size_t j = first; j <= i && j < tour.steps.size(); ++j) state.merge_patch(tour.steps[j].state);
    return state;
}

namespace {
// The last step at or before i that sets the list.
std::vector<std::string> inherited(const Tour& tour, size_t i, std::optional<std::vector<std::string>> TourStep::*field,
                                   std::vector<std::string> def) {
    for (size_t j = std::min(i + 1, tour.steps.size()); j-- > 0;)
        if (tour.steps[j].*field) return *(tour.steps[j].*field);
    return def;
}
}  // namespace

std::vector<std::string> resolvedPanels(const Tour& tour, size_t i) {
    return inherited(tour, i, &TourStep::panels, {"render", "controls", "grid", "inspector"});
}

std::vector<std::string> resolvedFocus(const Tour& tour, size_t i) {
    return inherited(tour, i, &TourStep::focus, {"render"});
}

CheckSettings checkSettings(const Tour& tour, size_t i) {
    return i < tour.steps.size() && tour.steps[i].check ? *tour.steps[i].check : tour.check;
}

json statePatch(const json& from, const json& to) {
    if (!from.is_object() || !to.is_object()) return to;
    json patch = json::object();
    for (auto it = from.begin(); it != from.end(); ++it)
        if (!to.contains(it.key())) patch[it.key()] = nullptr;
    for (auto it = to.begin(); it != to.end(); ++it) {
        if (!from.contains(it.key()))
            patch[it.key()] = it.value();
        else if (from.at(it.key()) != it.value())
            patch[it.key()] = it.value().is_object() && from.at(it.key()).is_object()
                                  ? statePatch(from.at(it.key()), it.value())
                                  : it.value();
    }
    return patch;
}

namespace {
std::string fmt(double v) {
    char b[32];
    std::snprintf(b, sizeof b, "%g", v);
    return b;
}
std::string st(const std::pair<int, int>& t) {
    return "(" + std::to_string(t.first) + "," + std::to_string(t.second) + ")";
}
std::string bound(const Claim& c) {
    if (c.below) return "below " + fmt(*c.below);
    if (c.above) return "above " + fmt(*c.above);
    return "";
}
}  // namespace

std::string claimText(const Claim& c) {
    if (!c.text.empty()) return c.text;
    if (c.kind == "regionMean") {
        std::string img =
            c.image.technique ? "the " + c.image.kind + " image of " + st(*c.image.technique) : "the image";
        return "mean luminance of " + img + " over [" + fmt(c.region.x0) + "," + fmt(c.region.y0) + "]-[" +
               fmt(c.region.x1) + "," + fmt(c.region.y1) + "] is " + bound(c);
    }
    if (c.kind == "contributes")
        return "technique " + st(c.technique) + (c.expect ? " contributes to the image" : " contributes nothing");
    if (c.kind == "weightedSum") return "the weighted technique images sum to the image";
    if (c.kind == "coverage") {
        std::string what = c.pathClass.empty() ? "path length k = " + std::to_string(c.length) : "paths " + c.pathClass;
        return what + (c.expect ? " are sampled by an active technique" : " are sampled by no active technique");
    }
    if (c.kind == "lowerError")
        return c.a.label + " (" + std::to_string(c.a.spp) + " spp) has a lower relMSE than " + c.b.label + " (" +
               std::to_string(c.b.spp) + " spp)";
    if (c.kind == "error")
        return "relMSE against the " + std::string(c.reference == "analytic" ? "closed form" : "converged render") +
               " is " + bound(c);
    return c.kind;
}

}  // namespace pl::app
