#include "scene_library.h"
#include <map>
#include <sstream>
#include <stdexcept>

namespace pl::scenes {

Scene loadGltf(const std::string& path);  // gltf_loader.cpp

std::vector<SceneEntry> builtinScenes() {
    return {
        {"cornell-smallvcm", "SmallVCM Cornell box scene 1: glossy floor, large mirror sphere, light box (caustics)"},
        {"cornell-smallvcm-diffuse", "SmallVCM Cornell box, diffuse floor, no sphere: PT, LT and BPT must agree"},
        {"furnace", "closed emitting diffuse sphere, L = Le (1-rho^K)/(1-rho); params albedo=, emission=, radius="},
        {"point-over-plane", "point light over a diffuse plane, L = rho I h / (pi (h^2+x^2)^1.5); params intensity=, height=, albedo="},
    };
}

namespace {
std::map<std::string, float> parseParams(const std::string& name, const std::string& text) {
    std::map<std::string, float> out;
    std::stringstream ss(text);
    std::string item;
    while (std::getline(ss, item, ',')) {
        auto eq = item.find('=');
        if (eq == std::string::npos) throw std::runtime_error(name + ": bad parameter '" + item + "' (use key=value)");
        try {
            size_t used;
            float v = std::stof(item.substr(eq + 1), &used);
            if (used != item.size() - eq - 1) throw std::invalid_argument("");
            out[item.substr(0, eq)] = v;
        } catch (const std::exception&) {
            throw std::runtime_error(name + ": parameter '" + item + "' is not a number");
        }
    }
    return out;
}
float take(std::map<std::string, float>& p, const std::string& key, float def) {
    auto it = p.find(key);
    if (it == p.end()) return def;
    float v = it->second;
    p.erase(it);
    return v;
}
bool endsWith(const std::string& s, const std::string& e) {
    return s.size() >= e.size() && std::equal(e.rbegin(), e.rend(), s.rbegin(),
                                              [](char a, char b) { return std::tolower(a) == std::tolower(b); });
}
}  // namespace

Scene loadScene(const std::string& spec, int width, int height) {
    Scene sc;
    if (endsWith(spec, ".gltf") || endsWith(spec, ".glb")) {
        sc = loadGltf(spec);
    } else {
        auto colon = spec.find(':');
        std::string name = spec.substr(0, colon);
        auto params = parseParams(name, colon == std::string::npos ? "" : spec.substr(colon + 1));
        if (name == "cornell-smallvcm") sc = cornellSmallVcm(true, true);
        else if (name == "cornell-smallvcm-diffuse") sc = cornellSmallVcm(false, false);
        else if (name == "furnace") {
            float a = take(params, "albedo", 0.5f), e = take(params, "emission", 1.f), r = take(params, "radius", 1.f);
            sc = furnace(a, e, r);
        } else if (name == "point-over-plane") {
            float i = take(params, "intensity", 10.f), h = take(params, "height", 1.f), a = take(params, "albedo", 0.5f);
            sc = pointOverPlane(i, h, a);
        } else {
            throw std::runtime_error("unknown scene '" + spec + "' (see 'pathlab scenes'; files must end in .gltf or .glb)");
        }
        if (!params.empty()) throw std::runtime_error(name + ": unknown parameter '" + params.begin()->first + "'");
    }
    if (width > 0 && height > 0) sc.camera = sc.camera.withSize(width, height);
    try {
        sc.commit();
    } catch (const std::exception& e) {
        throw std::runtime_error(spec + ": " + e.what());
    }
    return sc;
}

}  // namespace pl::scenes
