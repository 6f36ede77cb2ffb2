#include "gltf_writer.h"
#include <cstring>
#include <map>
#include <stb_image_write.h>
#include <tiny_gltf.h>
#include "gltf_material.h"
#include "gltf_scene.h"

namespace pl::scenes {

CameraSpec CameraSpec::of(const Camera& c) {
    CameraSpec s;
    s.position = c.position();
    s.forward = c.forward();
    s.up = c.up();
    s.fovX = c.fovX();
    s.width = c.width();
    s.height = c.height();
    s.lensRadius = c.lensRadius();
    s.focusDistance = c.focusDistance();
    return s;
}

namespace {

using tinygltf::Value;

Value number(double x) { return Value(x); }
Value vec3(const Vec3& v) { return Value(Value::Array{number(v.x), number(v.y), number(v.z)}); }
std::vector<double> matrix(const glm::dvec3& c0, const glm::dvec3& c1, const glm::dvec3& c2, const glm::dvec3& c3) {
    return {c0.x, c0.y, c0.z, 0, c1.x, c1.y, c1.z, 0, c2.x, c2.y, c2.z, 0, c3.x, c3.y, c3.z, 1};
}
Value pathlab(Value::Object o) { return Value(Value::Object{{"pathlab", Value(std::move(o))}}); }

struct Writer {
    tinygltf::Model m;
    std::vector<unsigned char>& bytes() { return m.buffers[0].data; }

    Writer() {
        m.asset.version = "2.0";
        m.asset.generator = "PathLab scenes/gltf_writer.cpp";
        m.buffers.resize(1);
        m.scenes.resize(1);
        m.defaultScene = 0;
    }

    int view(const void* data, size_t size, int target) {
        while (bytes().size() % 4) bytes().push_back(0);
        tinygltf::BufferView v;
        v.buffer = 0;
        v.byteOffset = bytes().size();
        v.byteLength = size;
        v.target = target;
        const auto* p = static_cast<const unsigned char*>(data);
        bytes().insert(bytes().end(), p, p + size);
        m.bufferViews.push_back(v);
        return int(m.bufferViews.size()) - 1;
    }
    int accessor(const void* data, size_t count, int componentType, int type, int comps, bool minMax = false) {
        tinygltf::Accessor a;
        const size_t cs =
            componentType == TINYGLTF_COMPONENT_TYPE_FLOAT || componentType == TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT ? 4
                                                                                                                    : 2;
        a.bufferView =
            view(data, count * cs * size_t(comps),
                 type == TINYGLTF_TYPE_SCALAR ? TINYGLTF_TARGET_ELEMENT_ARRAY_BUFFER : TINYGLTF_TARGET_ARRAY_BUFFER);
        a.componentType = componentType;
        a.type = type;
        a.count = count;
        if (minMax) {  // POSITION must state its bounds (glTF 2.0 section 3.7.2.1)
            const float* f = static_cast<const float*>(data);
            a.minValues.assign(size_t(comps), INFINITY);
            a.maxValues.assign(size_t(comps), -INFINITY);
            for (size_t i = 0; i < count; ++i)
                for (int c = 0; c < comps; ++c) {
                    a.minValues[size_t(c)] = std::min(a.minValues[size_t(c)], double(f[i * size_t(comps) + size_t(c)]));
                    a.maxValues[size_t(c)] = std::max(a.maxValues[size_t(c)], double(f[i * size_t(comps) + size_t(c)]));
                }
        }
        m.accessors.push_back(a);
        return int(m.accessors.size()) - 1;
    }
    int node(tinygltf::Node n) {
        m.nodes.push_back(std::move(n));
        m.scenes[0].nodes.push_back(int(m.nodes.size()) - 1);
        return int(m.nodes.size()) - 1;
    }
    void use(const std::string& ext) {
        if (std::find(m.extensionsUsed.begin(), m.extensionsUsed.end(), ext) == m.extensionsUsed.end())
            m.extensionsUsed.push_back(ext);
    }

    // Texture -> 8-bit sRGB PNG in the buffer.
    int texture(const Texture& t) {
        std::vector<unsigned char> px(size_t(t.width) * t.height * 3);
        for (size_t i = 0; i < t.texels.size(); ++i)
            for (int c = 0; c < 3; ++c) {
                const float l = std::clamp(t.texels[i][c], 0.f, 1.f);
                const float e = l <= 0.0031308f ? 12.92f * l : 1.055f * std::pow(l, 1.f / 2.4f) - 0.055f;
                px[i * 3 + size_t(c)] = (unsigned char)std::lround(e * 255.f);
            }
        std::vector<unsigned char> png;
        stbi_write_png_to_func(
            [](void* ctx, void* data, int size) {
                auto* out = static_cast<std::vector<unsigned char>*>(ctx);
                out->insert(out->end(), static_cast<unsigned char*>(data), static_cast<unsigned char*>(data) + size);
            },
            &png, t.width, t.height, 3, px.data(), t.width * 3);
        tinygltf::Image img;
        img.bufferView = view(png.data(), png.size(), 0);
        m.bufferViews.back().target = 0;
        img.mimeType = "image/png";
        m.images.push_back(img);
        tinygltf::Texture tex;
        tex.source = int(m.images.size()) - 1;
        m.textures.push_back(tex);
        return int(m.textures.size()) - 1;
    }

    tinygltf::Material material(const Material& pm, const Rgb& le, const std::vector<int>& textureIndex) {
        tinygltf::Material g;
        g.name = pm.name;
        const gltf::PbrFactors f = gltf::pbrFromMaterial(pm);
        g.pbrMetallicRoughness.baseColorFactor = {f.baseColor.x, f.baseColor.y, f.baseColor.z, 1.0};
        g.pbrMetallicRoughness.metallicFactor = f.metallic;
        g.pbrMetallicRoughness.roughnessFactor = f.roughness;
        g.doubleSided = pm.twoSided;
        if (f.transmission > 0) {
            g.extensions["KHR_materials_transmission"] =
                Value(Value::Object{{"transmissionFactor", number(f.transmission)}});
            g.extensions["KHR_materials_ior"] = Value(Value::Object{{"ior", number(f.ior)}});
            use("KHR_materials_transmission");
            use("KHR_materials_ior");
        }
        if (!f.exact)
            // "type" too: a sharp lobe (roughness <= kMirrorRoughness, metallic >= 0.5) would load as a mirror.
            g.extras = pathlab({{"type", Value(std::string("diffuse"))},
                                {"diffuse", vec3(pm.diffuse)},
                                {"phong", vec3(pm.phong)},
                                {"phongExponent", number(pm.phongExponent)}});
        if (pm.diffuseTexture >= 0 && size_t(pm.diffuseTexture) < textureIndex.size())
            g.pbrMetallicRoughness.baseColorTexture.index = textureIndex[size_t(pm.diffuseTexture)];
        // Le = emissiveFactor x emissive_strength, the factor in [0, 1].
        const double peak = maxComponent(le);
        if (peak > 0.0) {
            const double k = std::max(peak, 1.0);
            g.emissiveFactor = {le.x / k, le.y / k, le.z / k};
            if (k > 1.0) {
                g.extensions["KHR_materials_emissive_strength"] = Value(Value::Object{{"emissiveStrength", number(k)}});
                use("KHR_materials_emissive_strength");
            }
        }
        return g;
    }

    // A UV sphere of radius 1 for viewers; the renderer uses the analytic one.
    int unitSphere(int material, bool inward) {
        const int rings = 16, segs = 32;
        std::vector<float> pos, nrm;
        std::vector<uint32_t> idx;
        for (int i = 0; i <= rings; ++i)
            for (int j = 0; j <= segs; ++j) {
                const double th = kPi * i / rings, ph = 2 * kPi * j / segs;
                const double x = std::sin(th) * std::cos(ph), y = std::cos(th), z = -std::sin(th) * std::sin(ph);
                pos.insert(pos.end(), {float(x), float(y), float(z)});
                const float s = inward ? -1.f : 1.f;
                nrm.insert(nrm.end(), {s * float(x), s * float(y), s * float(z)});
            }
        for (int i = 0; i < rings; ++i)
            for (int j = 0; j < segs; ++j) {
                const uint32_t a = uint32_t(i * (segs + 1) + j), b = a + uint32_t(segs + 1);
                if (inward)
                    idx.insert(idx.end(), {a, a + 1, b, a + 1, b + 1, b});
                else
                    idx.insert(idx.end(), {a, b, a + 1, a + 1, b, b + 1});
            }
        tinygltf::Primitive p;
        p.attributes["POSITION"] =
            accessor(pos.data(), pos.size() / 3, TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_TYPE_VEC3, 3, true);
        p.attributes["NORMAL"] =
            accessor(nrm.data(), nrm.size() / 3, TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_TYPE_VEC3, 3);
        p.indices = accessor(idx.data(), idx.size(), TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT, TINYGLTF_TYPE_SCALAR, 1);
        p.material = material;
        p.mode = TINYGLTF_MODE_TRIANGLES;
        tinygltf::Mesh mesh;
        mesh.name = std::string(inward ? "inward " : "") + "sphere (tessellated for viewers)";
        mesh.primitives.push_back(p);
        m.meshes.push_back(mesh);
        return int(m.meshes.size()) - 1;
    }
};

}  // namespace

void writeGltf(const Scene& sc, const std::string& path, const std::optional<CameraSpec>& camera) {
    Writer w;
    std::vector<int> textureIndex;
    for (const Texture& t : sc.textures) textureIndex.push_back(w.texture(t));

    // Materials: glTF material i = renderer material i, with the emission of its first
    // user; other (material, emission) pairs get their own glTF material.
    std::vector<std::optional<Rgb>> firstEmission(sc.materials.size());
    for (const Mesh& me : sc.meshes)
        if (me.material >= 0 && size_t(me.material) < sc.materials.size() && !firstEmission[size_t(me.material)])
            firstEmission[size_t(me.material)] = me.emission;
    for (const Sphere& s : sc.spheres)
        if (s.material >= 0 && size_t(s.material) < sc.materials.size() && !firstEmission[size_t(s.material)])
            firstEmission[size_t(s.material)] = s.emission;
    for (size_t i = 0; i < sc.materials.size(); ++i)
        w.m.materials.push_back(w.material(sc.materials[i], firstEmission[i].value_or(Rgb(0.f)), textureIndex));
    std::map<std::pair<int, std::array<float, 3>>, int> extra;
    auto materialFor = [&](int mat, const Rgb& le) {
        if (!firstEmission[size_t(mat)] || *firstEmission[size_t(mat)] == le) return mat;
        auto key = std::make_pair(mat, std::array<float, 3>{le.x, le.y, le.z});
        auto it = extra.find(key);
        if (it != extra.end()) return it->second;
        w.m.materials.push_back(w.material(sc.materials[size_t(mat)], le, textureIndex));
        return extra[key] = int(w.m.materials.size()) - 1;
    };

    for (size_t mi = 0; mi < sc.meshes.size(); ++mi) {
        const Mesh& me = sc.meshes[mi];
        tinygltf::Primitive p;
        p.attributes["POSITION"] = w.accessor(me.positions.data(), me.positions.size(), TINYGLTF_COMPONENT_TYPE_FLOAT,
                                              TINYGLTF_TYPE_VEC3, 3, true);
        if (!me.normals.empty())
            p.attributes["NORMAL"] =
                w.accessor(me.normals.data(), me.normals.size(), TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_TYPE_VEC3, 3);
        if (!me.uvs.empty())
            p.attributes["TEXCOORD_0"] =
                w.accessor(me.uvs.data(), me.uvs.size(), TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_TYPE_VEC2, 2);
        p.indices = w.accessor(me.triangles.data(), me.triangles.size() * 3, TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT,
                               TINYGLTF_TYPE_SCALAR, 1);
        p.material = materialFor(me.material, me.emission);
        p.mode = TINYGLTF_MODE_TRIANGLES;
        tinygltf::Mesh gm;
        gm.name = "mesh " + std::to_string(mi) + " (" + sc.materials[size_t(me.material)].name + ")";
        gm.primitives.push_back(p);
        w.m.meshes.push_back(gm);
        tinygltf::Node n;
        n.name = me.name.empty() ? gm.name : me.name;
        n.mesh = int(w.m.meshes.size()) - 1;
        w.node(n);
    }
    std::map<std::pair<int, bool>, int> sphereMesh;
    for (size_t si = 0; si < sc.spheres.size(); ++si) {
        const Sphere& s = sc.spheres[si];
        const int mat = materialFor(s.material, s.emission);
        auto key = std::make_pair(mat, s.inward);
        if (!sphereMesh.count(key)) sphereMesh[key] = w.unitSphere(mat, s.inward);
        tinygltf::Node n;
        n.name = s.name.empty() ? "sphere " + std::to_string(si) + " (" + sc.materials[size_t(s.material)].name + ")"
                                : s.name;
        n.mesh = sphereMesh[key];
        // Centre and radius in the matrix (exact: r x 1 and c + 0).
        const double r = s.radius;
        n.matrix = matrix({r, 0, 0}, {0, r, 0}, {0, 0, r}, glm::dvec3(s.center));
        n.extras = pathlab({{"sphere", Value(Value::Object{{"inward", Value(s.inward)}})}});
        w.node(n);
    }
    Value::Object sceneExtras{{"name", Value(sc.name)}, {"description", Value(sc.description)}};
    for (const Light& l : sc.lights) {
        if (l.isArea()) continue;  // made from emissive geometry by commit()
        if (l.type == LightType::Environment) {
            sceneExtras["environment"] = vec3(l.emission);
            continue;
        }
        // Renderer units -> photometric at 683 lm/W (gltf_scene.h).
        tinygltf::Light gl;
        const double peak = std::max(double(maxComponent(l.emission)), 1e-30);
        gl.color = {l.emission.x / peak, l.emission.y / peak, l.emission.z / peak};
        gl.intensity = peak * gltf::kLumensPerWatt;
        tinygltf::Node n;
        if (l.type == LightType::Point) {
            gl.type = "point";
            n.matrix = matrix({1, 0, 0}, {0, 1, 0}, {0, 0, 1}, glm::dvec3(l.position));
        } else {
            gl.type = "directional";
            // The light travels along the node's -Z: the third column is -direction, exactly.
            const Frame f(-l.direction);
            n.matrix = matrix(glm::dvec3(f.s), glm::dvec3(f.t), -glm::dvec3(l.direction), glm::dvec3(0.0));
        }
        gl.name = gl.type + " light";
        w.m.lights.push_back(gl);
        n.name = gl.name;
        n.extensions["KHR_lights_punctual"] = Value(Value::Object{{"light", Value(int(w.m.lights.size()) - 1)}});
        w.node(n);
    }
    w.m.scenes[0].name = sc.name;
    w.m.scenes[0].extras = pathlab(sceneExtras);

    // Camera: -Z forward, +Y up; the columns hold -forward and up as given.
    const CameraSpec cs = camera.value_or(CameraSpec::of(sc.camera));
    tinygltf::Camera gc;
    gc.type = "perspective";
    gc.name = "camera";
    const double aspect = double(cs.width) / double(cs.height);
    gc.perspective.aspectRatio = aspect;
    gc.perspective.yfov = 2.0 * std::atan(std::tan(double(cs.fovX) * 3.14159265358979323846 / 360.0) / aspect);
    gc.perspective.znear = 1e-3;
    gc.perspective.zfar = 1e5;
    Value::Object camExtras{{"width", Value(cs.width)}, {"height", Value(cs.height)}};
    if (cs.lensRadius > 0.f) {
        camExtras["lensRadius"] = number(cs.lensRadius);
        camExtras["focusDistance"] = number(cs.focusDistance);
    }
    gc.extras = pathlab(camExtras);
    w.m.cameras.push_back(gc);
    tinygltf::Node cn;
    cn.name = "camera";
    cn.camera = 0;
    const glm::dvec3 f(cs.forward), u(cs.up);
    cn.matrix = matrix(glm::normalize(glm::cross(f, u)), u, -f, glm::dvec3(cs.position));
    w.node(cn);

    const bool glb = path.size() >= 4 && path.compare(path.size() - 4, 4, ".glb") == 0;
    tinygltf::TinyGLTF io;
    if (!io.WriteGltfSceneToFile(&w.m, path, true, true, true, glb))
        throw std::runtime_error(path + ": cannot write the glTF file");
}

}  // namespace pl::scenes
