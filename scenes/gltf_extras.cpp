#include "gltf_extras.h"
#include <cmath>

namespace pl::scenes::gltf {

namespace {
const tinygltf::Value kNull;
}

const tinygltf::Value& pathlabExtras(const tinygltf::Value& extras, const std::string& what) {
    if (!extras.IsObject() || !extras.Has("pathlab")) return kNull;
    const tinygltf::Value& v = extras.Get("pathlab");
    if (!v.IsObject()) throw GltfError(what + ": extras.pathlab must be an object");
    return v;
}

std::optional<double> extraNumber(const tinygltf::Value& obj, const char* key, const std::string& what) {
    if (!obj.IsObject() || !obj.Has(key)) return std::nullopt;
    const tinygltf::Value& v = obj.Get(key);
    if (!v.IsNumber() || !std::isfinite(v.GetNumberAsDouble()))
        throw GltfError(what + ": extras.pathlab." + key + " must be a finite number");
    return v.GetNumberAsDouble();
}

std::optional<Vec3> extraVec3(const tinygltf::Value& obj, const char* key, const std::string& what) {
    if (!obj.IsObject() || !obj.Has(key)) return std::nullopt;
    const tinygltf::Value& v = obj.Get(key);
    bool ok = v.IsArray() && v.ArrayLen() == 3;
    Vec3 out(0.f);
    for (int i = 0; ok && i < 3; ++i) {
        ok = v.Get(i).IsNumber() && std::isfinite(v.Get(i).GetNumberAsDouble());
        if (ok) out[i] = float(v.Get(i).GetNumberAsDouble());
    }
    if (!ok) throw GltfError(what + ": extras.pathlab." + key + " must be an array of 3 finite numbers");
    return out;
}

std::optional<std::string> extraString(const tinygltf::Value& obj, const char* key, const std::string& what) {
    if (!obj.IsObject() || !obj.Has(key)) return std::nullopt;
    const tinygltf::Value& v = obj.Get(key);
    if (!v.IsString()) throw GltfError(what + ": extras.pathlab." + key + " must be a string");
    return v.Get<std::string>();
}

std::optional<bool> extraBool(const tinygltf::Value& obj, const char* key, const std::string& what) {
    if (!obj.IsObject() || !obj.Has(key)) return std::nullopt;
    const tinygltf::Value& v = obj.Get(key);
    if (!v.IsBool()) throw GltfError(what + ": extras.pathlab." + key + " must be true or false");
    return v.Get<bool>();
}

const tinygltf::Value& extension(const tinygltf::ExtensionMap& ext, const char* name) {
    auto it = ext.find(name);
    return it == ext.end() ? kNull : it->second;
}

}  // namespace pl::scenes::gltf
