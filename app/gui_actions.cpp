#include "gui_actions.h"
#include "json_fields.h"
#include <cmath>
#include <fstream>
#include <stdexcept>
#include <utility>

namespace pl::app {

using nlohmann::json;
using Kind = GuiAction::Kind;

namespace {

const std::pair<Kind, const char*> kNames[] = {{Kind::Scene, "scene"},
                                               {Kind::Algorithm, "algorithm"},
                                               {Kind::Heuristic, "heuristic"},
                                               {Kind::Techniques, "techniques"},
                                               {Kind::MaxLength, "maxLength"},
                                               {Kind::Seed, "seed"},
                                               {Kind::Exposure, "exposure"},
                                               {Kind::Display, "display"},
                                               {Kind::Pixel, "pixel"},
                                               {Kind::Sample, "sample"},
                                               {Kind::Step, "step"},
                                               {Kind::Grid, "grid"},
                                               {Kind::LightVertices, "lightVertices"},
                                               {Kind::LightVertexColour, "lightVertexColour"},
                                               {Kind::MergeRadius, "mergeRadius"},
                                               {Kind::Reset, "reset"},
                                               {Kind::Pause, "pause"},
                                               {Kind::Resume, "resume"},
                                               {Kind::Resize, "resize"},
                                               {Kind::LoadState, "loadState"},
                                               {Kind::SaveState, "saveState"},
                                               {Kind::Screenshot, "screenshot"},
                                               {Kind::Wait, "wait"},
                                               {Kind::WaitSpp, "waitSpp"},
                                               {Kind::Quit, "quit"}};

bool withoutArgument(Kind k) { return k == Kind::Reset || k == Kind::Pause || k == Kind::Resume || k == Kind::Quit; }

std::string allNames() {
    std::string list;
    for (const auto& [k, n] : kNames) list += (list.empty() ? "" : ", ") + std::string(n);
    return list;
}

// One action's argument, read with messages that name the action's field.
struct ArgumentReader {
    const std::string& name;
    const json& v;
    [[noreturn]] void fail(const std::string& what) const { throw std::runtime_error("'" + name + "': " + what); }
    std::string text() const {
        if (!v.is_string() || v.get<std::string>().empty()) fail("expected a non-empty string");
        return v.get<std::string>();
    }
    std::string oneOf(std::initializer_list<const char*> values) const {
        std::string s = text(), list;
        for (const char* x : values) {
            if (s == x) return s;
            list += (list.empty() ? "" : ", ") + std::string(x);
        }
        fail("unknown value '" + s + "' (use " + list + ")");
    }
    int64_t integer(double lo, double hi) const {
        if (!v.is_number_integer()) fail("expected an integer");
        const double d = v.get<double>();
        if (!(d >= lo && d <= hi)) fail("out of range [" + json(lo).dump() + ", " + json(hi).dump() + "]");
        return v.is_number_unsigned() ? int64_t(v.get<uint64_t>()) : v.get<int64_t>();
    }
    std::pair<int, int> pair(int lo, int hi, const char* what) const {
        if (!v.is_array() || v.size() != 2 || !v[0].is_number_integer() || !v[1].is_number_integer() ||
            v[0].get<int64_t>() < lo || v[1].get<int64_t>() < lo || v[0].get<int64_t>() > hi ||
            v[1].get<int64_t>() > hi)
            fail(std::string("expected ") + what + " with " + std::to_string(lo) + ".." + std::to_string(hi));
        return {v[0].get<int>(), v[1].get<int>()};
    }
};

void readArgument(GuiAction& a, const ArgumentReader& r) {
    switch (a.kind) {
    case Kind::Scene:
    case Kind::Techniques:
    case Kind::LoadState:
    case Kind::SaveState:
    case Kind::Screenshot: a.text = r.text(); break;
    case Kind::Algorithm: a.text = r.oneOf({"pt", "lt", "bpt", "ppm", "bpm", "vcm"}); break;
    case Kind::Heuristic: a.text = r.oneOf({"balance", "power", "uniform"}); break;
    case Kind::Display: a.text = r.oneOf({"srgb", "gamma2.2", "linear", "false-colour"}); break;
    case Kind::Grid: a.text = r.oneOf({"weighted", "unweighted", "weight"}); break;
    case Kind::LightVertexColour: a.text = r.oneOf({"depth", "throughput"}); break;
    case Kind::LightVertices:
    case Kind::MergeRadius:
        if (!r.v.is_boolean()) r.fail("expected true or false");
        a.flag = r.v.get<bool>();
        break;
    case Kind::MaxLength: a.integer = uint64_t(r.integer(1, 20)); break;  // the slider's range
    case Kind::Seed:
    case Kind::Sample: a.integer = uint64_t(r.integer(0, 9007199254740992.0)); break;
    case Kind::Step: a.step = r.integer(-1, 1 << 20); break;
    case Kind::Wait: a.integer = uint64_t(r.integer(1, 1e6)); break;
    case Kind::WaitSpp: a.integer = uint64_t(r.integer(1, 1e9)); break;
    case Kind::Exposure:
        if (!r.v.is_number() || !(r.v.get<double>() >= -12.0 && r.v.get<double>() <= 12.0))
            r.fail("expected a number of stops in [-12, 12]");  // the slider's range
        a.exposure = r.v.get<float>();
        break;
    case Kind::Pixel: std::tie(a.x, a.y) = r.pair(0, 16383, "[x, y]"); break;
    case Kind::Resize: std::tie(a.x, a.y) = r.pair(64, 8192, "[width, height]"); break;
    case Kind::Reset:
    case Kind::Pause:
    case Kind::Resume:
    case Kind::Quit:
        if (!r.v.is_null() && !(r.v.is_boolean() && r.v.get<bool>()))
            r.fail("takes no argument (write \"" + r.name + "\")");
        break;
    }
}

GuiAction actionFromJson(const json& item) {
    std::string name;
    const json* arg = nullptr;
    static const json none;
    if (item.is_string()) {
        name = item.get<std::string>();
        arg = &none;
    } else if (item.is_object() && item.size() == 1) {
        name = item.begin().key();
        arg = &item.begin().value();
    } else {
        throw std::runtime_error("expected {\"action\": argument} with one key, or an action name");
    }
    GuiAction a;
    bool known = false;
    for (const auto& [k, n] : kNames)
        if (name == n) {
            a.kind = k;
            known = true;
        }
    if (!known) throw std::runtime_error("'" + name + "': unknown action (use " + allNames() + ")");
    if (item.is_string() && !withoutArgument(a.kind)) throw std::runtime_error("'" + name + "': needs an argument");
    readArgument(a, ArgumentReader{name, *arg});
    return a;
}

}  // namespace

const char* actionName(Kind k) {
    for (const auto& [kind, n] : kNames)
        if (kind == k) return n;
    return "?";
}

std::string GuiAction::describe() const {
    std::string s = actionName(kind);
    switch (kind) {
    case Kind::MaxLength:
    case Kind::Seed:
    case Kind::Sample:
    case Kind::Wait:
    case Kind::WaitSpp: return s + " " + std::to_string(integer);
    case Kind::Step: return s + " " + std::to_string(step);
    case Kind::LightVertices:
    case Kind::MergeRadius: return s + (flag ? " true" : " false");
    case Kind::Exposure: return s + " " + json(exposure).dump();
    case Kind::Pixel:
    case Kind::Resize: return s + " " + std::to_string(x) + (kind == Kind::Pixel ? "," : "x") + std::to_string(y);
    case Kind::Reset:
    case Kind::Pause:
    case Kind::Resume:
    case Kind::Quit: return s;
    default: return s + " " + text;
    }
}

std::vector<GuiAction> actionsFromJson(const json& j) {
    if (!j.is_array()) throw std::runtime_error("expected a JSON array of actions");
    std::vector<GuiAction> out;
    for (size_t i = 0; i < j.size(); ++i) {
        try {
            out.push_back(actionFromJson(j[i]));
        } catch (const std::exception& e) {
            throw std::runtime_error("action " + std::to_string(i + 1) + ": " + e.what());
        }
    }
    if (out.empty()) throw std::runtime_error("no actions");
    return out;
}

std::vector<GuiAction> loadActions(const std::string& path) {
    const json j = readJsonFile(path, "the action file");
    try {
        return actionsFromJson(j);
    } catch (const std::exception& e) {
        throw std::runtime_error(path + ": " + e.what());
    }
}

}  // namespace pl::app
