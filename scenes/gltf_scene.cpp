#include "gltf_scene.h"
#include <cmath>
#include <map>
#include <glm/gtc/quaternion.hpp>
#include <glm/gtc/type_ptr.hpp>
#include "gltf_material.h"
#include "gltf_primitive.h"

namespace pl::scenes::gltf {

namespace {

constexpr int kMaxDepth = 256;
constexpr size_t kMaxNodeVisits = size_t(1) << 20;
constexpr size_t kMaxTriangles = size_t(50) << 20;
const char* const kSupportedExtensions[] = {"KHR_lights_punctual", "KHR_materials_transmission", "KHR_materials_ior",
                                            "KHR_materials_emissive_strength"};

std::string nodeName(const tinygltf::Model& model, int i) {
    const std::string& n = model.nodes[size_t(i)].name;
    return "node " + std::to_string(i) + (n.empty() ? "" : " '" + n + "'");
}

std::vector<double> checked(const std::vector<double>& v, size_t size, const std::string& what, const char* field) {
    if (v.empty()) return v;
    if (v.size() != size) throw GltfError(what + ": " + field + " must have " + std::to_string(size) + " numbers");
    for (double x : v)
        if (!std::isfinite(x)) throw GltfError(what + ": " + field + " is not finite");
    return v;
}

// The node's local transform: its matrix, or T R S (glTF 2.0 section 3.5.2).
glm::dmat4 localTransform(const tinygltf::Node& n, const std::string& what) {
    if (!n.matrix.empty()) {
        const auto m = checked(n.matrix, 16, what, "matrix");
        return glm::make_mat4(m.data());  // column-major, as glTF stores it
    }
    glm::dmat4 t(1.0), r(1.0), s(1.0);
    if (auto v = checked(n.translation, 3, what, "translation"); !v.empty())
        t = glm::translate(glm::dmat4(1.0), glm::dvec3(v[0], v[1], v[2]));
    if (auto v = checked(n.rotation, 4, what, "rotation"); !v.empty()) {
        glm::dquat q(v[3], v[0], v[1], v[2]);  // glTF: x, y, z, w
        const double len = glm::length(q);
        if (!(len > 0.0)) throw GltfError(what + ": rotation is a zero quaternion");
        r = glm::mat4_cast(q / len);
    }
    if (auto v = checked(n.scale, 3, what, "scale"); !v.empty())
        s = glm::scale(glm::dmat4(1.0), glm::dvec3(v[0], v[1], v[2]));
    return t * r * s;
}

struct CameraInstance {
    int node = -1, camera = -1;
    glm::dmat4 world{1.0};
};

struct Builder {
    const tinygltf::Model& model;
    std::vector<std::string>& warnings;
    Scene scene;
    std::vector<Rgb> emission;  // per material
    std::vector<CameraInstance> cameras;
    std::vector<char> onPath;
    size_t visits = 0, triangles = 0;
    int defaultMaterial = -1;
    std::map<std::string, size_t> zeroArea;

    Builder(const tinygltf::Model& m, std::vector<std::string>& w) : model(m), warnings(w) {}

    int materialFor(int gltfMaterial, const std::string& what) {
        if (gltfMaterial >= 0) {
            if (size_t(gltfMaterial) >= model.materials.size())
                throw GltfError(what + ": material " + std::to_string(gltfMaterial) + " does not exist");
            return gltfMaterial;
        }
        if (defaultMaterial < 0) {
            Material m;
            m.name = "default (primitive without material)";
            m.diffuse = Rgb(0.8f);
            scene.materials.push_back(m);
            emission.push_back(Rgb(0.f));
            defaultMaterial = int(scene.materials.size()) - 1;
            warnings.push_back(what + ": primitive without material: diffuse 0.8");
        }
        return defaultMaterial;
    }

    void visit(int index, const glm::dmat4& parent, int depth) {
        if (index < 0 || size_t(index) >= model.nodes.size())
            throw GltfError("node " + std::to_string(index) + " does not exist");
        const std::string what = nodeName(model, index);
        if (onPath[size_t(index)]) throw GltfError(what + " is its own ancestor (a cycle in 'children')");
        if (depth > kMaxDepth)
            throw GltfError(what + ": the node hierarchy is deeper than " + std::to_string(kMaxDepth));
        if (++visits > kMaxNodeVisits)
            throw GltfError("more than " + std::to_string(kMaxNodeVisits) + " node instances");
        const tinygltf::Node& n = model.nodes[size_t(index)];
        const glm::dmat4 world = parent * localTransform(n, what);
        if (n.mesh >= 0) addMesh(n, world, what);
        if (n.camera >= 0) {
            if (size_t(n.camera) >= model.cameras.size())
                throw GltfError(what + ": camera " + std::to_string(n.camera) + " does not exist");
            cameras.push_back({index, n.camera, world});
        }
        if (auto& l = extension(n.extensions, "KHR_lights_punctual"); l.IsObject()) addLight(l, world, what);
        onPath[size_t(index)] = 1;
        for (int c : n.children) visit(c, world, depth + 1);
        onPath[size_t(index)] = 0;
    }

    void addMesh(const tinygltf::Node& n, const glm::dmat4& world, const std::string& what) {
        if (size_t(n.mesh) >= model.meshes.size())
            throw GltfError(what + ": mesh " + std::to_string(n.mesh) + " does not exist");
        const tinygltf::Mesh& gm = model.meshes[size_t(n.mesh)];
        const std::string meshWhat = "mesh " + std::to_string(n.mesh) + (gm.name.empty() ? "" : " '" + gm.name + "'");
        // An analytic sphere: extras.pathlab.sphere replaces the node's (tessellated) mesh.
        const tinygltf::Value& x = pathlabExtras(n.extras, what);
        if (x.IsObject() && x.Has("sphere")) {
            const tinygltf::Value& s = x.Get("sphere");
            if (!s.IsObject()) throw GltfError(what + ": extras.pathlab.sphere must be an object");
            const Vec3 c = extraVec3(s, "center", what).value_or(Vec3(0.f));
            const double r = extraNumber(s, "radius", what).value_or(1.0);
            // Uniform scale only: the three axes' lengths must agree.
            const double sx = glm::length(glm::dvec3(world[0])), sy = glm::length(glm::dvec3(world[1])),
                         sz = glm::length(glm::dvec3(world[2]));
            if (!(sx > 0.0) || std::abs(sy - sx) > 1e-5 * sx || std::abs(sz - sx) > 1e-5 * sx)
                throw GltfError(what + ": an analytic sphere needs a uniform, non-zero scale");
            Sphere sp;
            sp.name = n.name.empty() ? gm.name : n.name;
            sp.center = Vec3(world * glm::dvec4(glm::dvec3(c), 1.0));
            sp.radius = float(r * sx);
            sp.inward = extraBool(s, "inward", what).value_or(false);
            if (!(sp.radius > 0.f) || !std::isfinite(sp.radius))
                throw GltfError(what + ": the sphere radius must be > 0");
            sp.material = materialFor(gm.primitives.empty() ? -1 : gm.primitives[0].material, meshWhat);
            sp.emission = emission[size_t(sp.material)];
            scene.spheres.push_back(sp);
            return;
        }
        for (size_t pi = 0; pi < gm.primitives.size(); ++pi) {
            const tinygltf::Primitive& p = gm.primitives[pi];
            const std::string pw = meshWhat + " primitive " + std::to_string(pi);
            Mesh m;
            m.name = n.name.empty() ? gm.name : n.name;
            PrimitiveResult r = convertPrimitive(model, p, world, pw, m);
            if (!r.triangles) {
                warnings.push_back(pw + ": mode " + std::to_string(p.mode) +
                                   " is points or lines, not triangles; skipped");
                continue;
            }
            if (r.leftoverIndices)
                warnings.push_back(pw + ": " + std::to_string(r.leftoverIndices) +
                                   " indices after the last whole triangle ignored");
            if (r.zeroArea) zeroArea[pw] += r.zeroArea;
            if (m.triangles.empty()) continue;
            triangles += m.triangles.size();
            if (triangles > kMaxTriangles)
                throw GltfError("more than " + std::to_string(kMaxTriangles) + " triangles (with instances)");
            m.material = materialFor(p.material, pw);
            m.emission = emission[size_t(m.material)];
            scene.meshes.push_back(std::move(m));
        }
    }

    void addLight(const tinygltf::Value& ext, const glm::dmat4& world, const std::string& what) {
        if (!ext.Has("light") || !ext.Get("light").IsInt())
            throw GltfError(what + ": KHR_lights_punctual needs a light index");
        const int li = ext.Get("light").Get<int>();
        if (li < 0 || size_t(li) >= model.lights.size())
            throw GltfError(what + ": light " + std::to_string(li) + " does not exist");
        const tinygltf::Light& gl = model.lights[size_t(li)];
        const std::string lw = "light " + std::to_string(li) + (gl.name.empty() ? "" : " '" + gl.name + "'");
        glm::dvec3 color(1.0);
        if (!gl.color.empty()) {
            if (gl.color.size() != 3) throw GltfError(lw + ": color must have 3 numbers");
            color = glm::dvec3(gl.color[0], gl.color[1], gl.color[2]);
        }
        if (!(std::isfinite(gl.intensity) && gl.intensity >= 0.0) || !std::isfinite(color.x + color.y + color.z) ||
            std::min(color.x, std::min(color.y, color.z)) < 0.0)
            throw GltfError(lw + ": color and intensity must be finite and >= 0");
        // Photometric -> radiometric at 683 lm/W (see header).
        const Rgb e = Rgb(color * (gl.intensity / kLumensPerWatt));
        if (gl.range > 0.0) warnings.push_back(lw + ": range ignored (intensity falls off as 1/d^2)");
        Light l;
        l.name = gl.name;
        l.emission = e;
        if (gl.type == "point" || gl.type == "spot") {
            if (gl.type == "spot")
                warnings.push_back(lw +
                                   ": spot light rendered as a point light of the same intensity (no spot lights yet)");
            l.type = LightType::Point;
            l.position = Vec3(world * glm::dvec4(0, 0, 0, 1));
        } else if (gl.type == "directional") {
            l.type = LightType::Directional;
            glm::dvec3 d = glm::dvec3(world * glm::dvec4(0, 0, -1, 0));  // travels along the node's -Z
            const double len = glm::length(d);
            if (!(len > 0.0) || !std::isfinite(len))
                throw GltfError(what + ": degenerate transform for a directional light");
            l.direction = std::abs(len - 1.0) > 1e-6 ? Vec3(d / len) : Vec3(d);
        } else {
            throw GltfError(lw + ": unknown light type '" + gl.type + "'");
        }
        if (!(std::isfinite(l.position.x) && std::isfinite(l.position.y) && std::isfinite(l.position.z)))
            throw GltfError(what + ": the light position is not finite");
        scene.lights.push_back(l);
    }

    Camera camera(const CameraInstance& ci) {
        const tinygltf::Camera& c = model.cameras[size_t(ci.camera)];
        const std::string what = "camera " + std::to_string(ci.camera) + (c.name.empty() ? "" : " '" + c.name + "'");
        if (c.type != "perspective")
            throw GltfError(what + ": only perspective cameras are supported (not '" + c.type + "')");
        const tinygltf::Value& x = pathlabExtras(c.extras, what);
        const double yfov = c.perspective.yfov, aspectRatio = c.perspective.aspectRatio;
        if (!(yfov > 0.0 && yfov < kPi)) throw GltfError(what + ": yfov must be in (0, pi)");
        if (!std::isfinite(aspectRatio) || aspectRatio < 0.0) throw GltfError(what + ": aspectRatio must be > 0");
        const double aspect0 = aspectRatio > 0.0 ? aspectRatio : 1.0;
        const double w = extraNumber(x, "width", what).value_or(512.0);
        const double h = extraNumber(x, "height", what).value_or(std::round(w / aspect0));
        if (!(w >= 1.0 && w <= 16384.0 && h >= 1.0 && h <= 16384.0 && w == std::floor(w) && h == std::floor(h)))
            throw GltfError(what + ": extras.pathlab width and height must be whole numbers in 1..16384");
        const double aspect = aspectRatio > 0.0 ? aspectRatio : w / h;
        // glTF gives the vertical field of view; the renderer's camera takes the horizontal one.
        const double fovX = 2.0 * std::atan(std::tan(0.5 * yfov) * aspect) * 180.0 / 3.14159265358979323846;
        if (!(fovX > 0.0 && fovX < 180.0))
            throw GltfError(what + ": the horizontal field of view must be below 180 degrees");
        const double lens = extraNumber(x, "lensRadius", what).value_or(0.0);
        const double focus = extraNumber(x, "focusDistance", what).value_or(1.0);
        if (!(lens >= 0.0) || !(focus > 0.0)) throw GltfError(what + ": lensRadius must be >= 0 and focusDistance > 0");
        // The camera looks along its node's -Z with +Y up (glTF 2.0 section 3.10).
        const Vec3 pos(ci.world * glm::dvec4(0, 0, 0, 1)), fwd(ci.world * glm::dvec4(0, 0, -1, 0)),
            up(ci.world * glm::dvec4(0, 1, 0, 0));
        const Vec3 right = glm::cross(fwd, up);
        if (!(glm::length(right) > 0.f) || !std::isfinite(glm::length(right)) || !std::isfinite(glm::length(pos)))
            throw GltfError(nodeName(model, ci.node) + ": degenerate transform for a camera");
        return Camera(pos, fwd, up, float(fovX), int(w), int(h), float(lens), float(focus));
    }

    // No camera in the file: look at the scene's bounds from +Z (glTF's front), 45 degrees.
    Camera defaultCamera() {
        Vec3 lo(INFINITY), hi(-INFINITY);
        for (const Mesh& m : scene.meshes)
            for (const Vec3& p : m.positions) lo = glm::min(lo, p), hi = glm::max(hi, p);
        for (const Sphere& s : scene.spheres)
            lo = glm::min(lo, s.center - s.radius), hi = glm::max(hi, s.center + s.radius);
        if (!(lo.x <= hi.x)) lo = hi = Vec3(0.f);
        const Vec3 c = 0.5f * (lo + hi);
        const float r = std::max(0.5f * glm::length(hi - lo), 1e-3f);
        const float dist = r / std::tan(22.5f * kPi / 180.f) * 1.1f;
        return Camera(c + Vec3(0.f, 0.f, dist), Vec3(0.f, 0.f, -1.f), Vec3(0.f, 1.f, 0.f), 45.f, 512, 512);
    }
};

}  // namespace

Scene convertModel(const tinygltf::Model& model, const std::string& cameraName, const std::string& fileStem,
                   std::vector<std::string>& warnings) {
    for (const std::string& e : model.extensionsRequired) {
        bool ok = false;
        for (const char* s : kSupportedExtensions) ok = ok || e == s;
        if (!ok) throw GltfError("requires the extension " + e + ", which PathLab does not support");
    }
    Builder b(model, warnings);
    std::map<int, int> textureSlot;
    for (size_t i = 0; i < model.materials.size(); ++i) {
        ConvertedMaterial cm = convertMaterial(model, int(i), b.scene.textures, textureSlot, warnings);
        b.scene.materials.push_back(std::move(cm.material));
        b.emission.push_back(cm.emission);
    }

    // The scene's root nodes: the default scene, else scene 0, else every node that is nobody's child.
    std::vector<int> roots;
    const tinygltf::Value* sceneExtras = nullptr;
    if (!model.scenes.empty()) {
        int si = model.defaultScene;
        if (si < 0 || size_t(si) >= model.scenes.size()) {
            if (si >= 0) warnings.push_back("default scene " + std::to_string(si) + " does not exist; using scene 0");
            si = 0;
        }
        roots = model.scenes[size_t(si)].nodes;
        sceneExtras = &model.scenes[size_t(si)].extras;
    } else {
        std::vector<char> child(model.nodes.size(), 0);
        for (const auto& n : model.nodes)
            for (int c : n.children)
                if (c >= 0 && size_t(c) < child.size()) child[size_t(c)] = 1;
        for (size_t i = 0; i < child.size(); ++i)
            if (!child[i]) roots.push_back(int(i));
    }
    b.onPath.assign(model.nodes.size(), 0);
    for (int r : roots) b.visit(r, glm::dmat4(1.0), 0);
    for (auto& [what, n] : b.zeroArea)
        warnings.push_back(what + ": " + std::to_string(n) + " zero-area triangles dropped");

    // Scene extras: name, description, a constant environment.
    const tinygltf::Value& x =
        sceneExtras ? pathlabExtras(*sceneExtras, "scene") : pathlabExtras(tinygltf::Value(), "scene");
    b.scene.name = extraString(x, "name", "scene").value_or(fileStem);
    b.scene.description = extraString(x, "description", "scene").value_or("glTF scene " + fileStem);
    if (auto env = extraVec3(x, "environment", "scene")) {
        if (std::min(env->x, std::min(env->y, env->z)) < 0.f)
            throw GltfError("scene: extras.pathlab.environment is negative");
        Light l;
        l.type = LightType::Environment;
        l.emission = *env;
        b.scene.lights.push_back(l);
    }

    // The camera: the named one, else the first met in the node tree.
    const CameraInstance* chosen = nullptr;
    for (const CameraInstance& ci : b.cameras) {
        if (cameraName.empty()) {
            if (model.cameras[size_t(ci.camera)].type == "perspective") {
                chosen = &ci;
                break;
            }
            warnings.push_back("camera " + std::to_string(ci.camera) +
                               ": only perspective cameras are supported; skipped");
            continue;
        }
        if (model.cameras[size_t(ci.camera)].name == cameraName || model.nodes[size_t(ci.node)].name == cameraName) {
            chosen = &ci;
            break;
        }
    }
    if (!cameraName.empty() && !chosen) {
        std::string names;
        for (const CameraInstance& ci : b.cameras) {
            const std::string& n = model.cameras[size_t(ci.camera)].name;
            names += (names.empty() ? "" : ", ") + (n.empty() ? model.nodes[size_t(ci.node)].name : n);
        }
        throw GltfError("no camera named '" + cameraName + "' (cameras: " + (names.empty() ? "none" : names) + ")");
    }
    if (chosen) {
        b.scene.camera = b.camera(*chosen);
    } else {
        warnings.push_back("no camera in the scene: using a default view of the scene's bounds from +Z");
        b.scene.camera = b.defaultCamera();
    }
    return std::move(b.scene);
}

}  // namespace pl::scenes::gltf
