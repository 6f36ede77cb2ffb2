#include "scene_library.h"
#include <algorithm>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <stdexcept>
#include <nlohmann/json.hpp>
#include "gltf_loader.h"

namespace pl::scenes {

namespace {

const std::vector<SceneEntry>& codeScenes() {
    static const std::vector<SceneEntry> entries = {
        {"cornell-smallvcm", "SmallVCM Cornell box scene 1: glossy floor, large mirror sphere, light box (caustics)",
         ""},
        {"cornell-smallvcm-diffuse", "SmallVCM Cornell box, diffuse floor, no sphere: PT, LT and BPT must agree", ""},
        {"furnace",
         "closed emitting diffuse sphere, L = Le (1-rho^K)/(1-rho); params albedo=, emission=, radius=, lens=", ""},
        {"point-over-plane",
         "point light over a diffuse plane, L = rho I h / (pi (h^2+x^2)^1.5); params intensity=, height=, albedo=", ""},
    };
    return entries;
}

bool isCodeScene(const std::string& name) {
    for (const SceneEntry& e : codeScenes())
        if (e.name == name) return true;
    return false;
}

// The JSON of a .gltf, or the JSON chunk of a .glb (glTF 2.0 section 4.4).
nlohmann::json readGltfJson(const std::filesystem::path& p) {
    std::ifstream f(p, std::ios::binary);
    std::string bytes((std::istreambuf_iterator<char>(f)), std::istreambuf_iterator<char>());
    if (bytes.size() >= 20 && bytes.compare(0, 4, "glTF") == 0) {
        uint32_t len = 0;
        std::memcpy(&len, bytes.data() + 12, 4);
        bytes = bytes.substr(20, std::min<size_t>(len, bytes.size() - 20));
    }
    return nlohmann::json::parse(bytes, nullptr, false);
}

// extras.pathlab.description of the file's default scene (without loading its buffers).
std::string describe(const std::filesystem::path& p) {
    const nlohmann::json j = readGltfJson(p);
    if (j.is_discarded() || !j.is_object()) return "(cannot read " + p.filename().string() + ")";
    size_t si = j.value("scene", 0);
    const auto& scenes = j.contains("scenes") ? j["scenes"] : nlohmann::json::array();
    if (!scenes.is_array() || si >= scenes.size()) return "glTF scene";
    const nlohmann::json& s = scenes[si];
    if (s.contains("extras") && s["extras"].contains("pathlab") && s["extras"]["pathlab"].contains("description") &&
        s["extras"]["pathlab"]["description"].is_string())
        return s["extras"]["pathlab"]["description"].get<std::string>();
    return "glTF scene";
}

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

Scene loadCodeScene(const std::string& spec) {
    auto colon = spec.find(':');
    std::string name = spec.substr(0, colon);
    auto params = parseParams(name, colon == std::string::npos ? "" : spec.substr(colon + 1));
    Scene sc;
    if (name == "cornell-smallvcm")
        sc = cornellSmallVcm(true, true);
    else if (name == "cornell-smallvcm-diffuse")
        sc = cornellSmallVcm(false, false);
    else if (name == "furnace") {
        float a = take(params, "albedo", 0.5f), e = take(params, "emission", 1.f), r = take(params, "radius", 1.f);
        sc = furnace(a, e, r, take(params, "lens", 0.f));
    } else if (name == "point-over-plane") {
        float i = take(params, "intensity", 10.f), h = take(params, "height", 1.f), a = take(params, "albedo", 0.5f);
        sc = pointOverPlane(i, h, a);
    }
    if (!params.empty()) throw std::runtime_error(name + ": unknown parameter '" + params.begin()->first + "'");
    return sc;
}

}  // namespace

std::vector<SceneEntry> builtinScenes() {
    std::vector<SceneEntry> out = codeScenes();
    const std::string dir = assetsDir();
    std::error_code ec;
    if (dir.empty() || !std::filesystem::is_directory(std::filesystem::path(dir) / "scenes", ec)) return out;
    std::vector<std::filesystem::path> files;
    for (const auto& e : std::filesystem::directory_iterator(std::filesystem::path(dir) / "scenes", ec))
        if (e.path().extension() == ".gltf" || e.path().extension() == ".glb") files.push_back(e.path());
    std::sort(files.begin(), files.end());
    for (const auto& p : files) {
        const std::string stem = p.stem().string();
        out.push_back({isCodeScene(stem) ? p.filename().string() : stem, describe(p), p.string()});
    }
    return out;
}

Scene loadScene(const std::string& spec, const LoadOptions& o) {
    std::vector<std::string> own;
    std::vector<std::string>& warnings = o.warnings ? *o.warnings : own;
    Scene sc;
    bool gltf = true;
    const std::string base = spec.substr(0, spec.find(':'));
    if (endsWith(spec, ".gltf") || endsWith(spec, ".glb")) {
        std::error_code ec;
        std::string path = spec;
        if (!std::filesystem::exists(path, ec))
            if (std::string c = classroomScenePath(spec); !c.empty()) path = c;
        sc = loadGltf(path, o.camera, warnings);
    } else if (isCodeScene(base)) {
        if (!o.camera.empty()) throw std::runtime_error(base + ": --camera applies to glTF scenes only");
        sc = loadCodeScene(spec);
        gltf = false;
    } else if (std::string path = classroomScenePath(spec); !path.empty()) {
        sc = loadGltf(path, o.camera, warnings);
    } else {
        throw std::runtime_error("unknown scene '" + spec +
                                 "' (see 'pathlab scenes'; files must end in .gltf or .glb)");
    }
    if (gltf && o.defaultLight && !emitsLight(sc)) warnings.push_back(spec + ": " + addDefaultLight(sc));
    if (o.width > 0 && o.height > 0) sc.camera = sc.camera.withSize(o.width, o.height);
    try {
        sc.commit();
    } catch (const std::exception& e) {
        throw std::runtime_error(spec + ": " + e.what());
    }
    if (std::string w = cameraInsideWarning(sc); !w.empty()) warnings.push_back(spec + ": " + w);
    if (!o.warnings)
        for (const std::string& w : own) std::fprintf(stderr, "pathlab: warning: %s\n", w.c_str());
    return sc;
}

Scene loadScene(const std::string& spec, int width, int height) {
    LoadOptions o;
    o.width = width;
    o.height = height;
    return loadScene(spec, o);
}

}  // namespace pl::scenes
