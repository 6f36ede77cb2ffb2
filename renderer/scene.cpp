#include "scene.h"
#include <embree3/rtcore.h>
#include <cstdlib>
#include <stdexcept>
#include <string>
#include "sphere_intersect.h"

namespace pl {

struct Scene::Embree {
    RTCDevice device = nullptr;
    RTCScene scene = nullptr;
    std::vector<int> geomKind;                   // 0 mesh, 1 spheres
    std::vector<int> geomIndex;                  // index into meshes (kind 0)
    std::vector<std::vector<Vec3>> faceNormals;  // per mesh, per triangle: unit (b - a) x (c - a)
    // A few spheres are tested by intersect() and occluded() themselves, before
    // the BVH: cheaper than Embree's user-geometry callbacks, and a sphere hit
    // shortens the ray Embree then traverses.
    bool directSpheres = false;
    int occlusionWidth = 1;               // occlusion packets the devices trace natively: 16, 8 or 1
    RTCDevice occlusionDevice = nullptr;  // Embree's own choice of kernels (AVX-512), for 16-wide packets
    RTCScene occlusionScene = nullptr;    // the same geometry on it
    unsigned sphereGeomId = RTC_INVALID_GEOMETRY_ID;
    ~Embree() {
        if (occlusionScene) rtcReleaseScene(occlusionScene);
        if (occlusionDevice) rtcReleaseDevice(occlusionDevice);
        if (scene) rtcReleaseScene(scene);
        if (device) rtcReleaseDevice(device);
    }
};

Scene::Scene() = default;
Scene::~Scene() = default;
Scene::Scene(Scene&&) noexcept = default;
Scene& Scene::operator=(Scene&&) noexcept = default;

Rgb Texture::lookup(const Vec2& uv) const {
    if (width == 0 || height == 0) return Rgb(1.f);
    float x = (uv.x - std::floor(uv.x)) * width - 0.5f, y = (uv.y - std::floor(uv.y)) * height - 0.5f;
    int x0 = int(std::floor(x)), y0 = int(std::floor(y));
    float fx = x - x0, fy = y - y0;
    auto at = [&](int i, int j) {
        i = ((i % width) + width) % width;
        j = ((j % height) + height) % height;
        return texels[size_t(j) * width + i];
    };
    return (at(x0, y0) * (1 - fx) + at(x0 + 1, y0) * fx) * (1 - fy) +
           (at(x0, y0 + 1) * (1 - fx) + at(x0 + 1, y0 + 1) * fx) * fy;
}

Rgb Scene::diffuseAlbedo(const Material& m, const Vec2& uv) const {
    if (m.diffuseTexture < 0) return m.diffuse;
    return m.diffuse * textures[m.diffuseTexture].lookup(uv);
}

size_t Scene::triangleCount() const {
    size_t n = 0;
    for (auto& m : meshes) n += m.triangles.size();
    return n;
}

namespace {

// Up to this many spheres are tested directly (Scene::Embree::directSpheres).
constexpr size_t kDirectSpheres = 8;

using sphere::blocks;
using sphere::nearest;

// Ray-sphere in double precision (robust for large spheres and origins inside),
// for single rays and packets (the bench's stream queries): lane i of N.
void sphereIntersect(const RTCIntersectFunctionNArguments* args) {
    auto* spheres = static_cast<const Sphere*>(args->geometryUserPtr);
    const Sphere& s = spheres[args->primID];
    const unsigned N = args->N;
    RTCRayN* ray = RTCRayHitN_RayN(args->rayhit, N);
    RTCHitN* hit = RTCRayHitN_HitN(args->rayhit, N);
    for (unsigned i = 0; i < N; ++i) {
        if (!args->valid[i]) continue;
        const Vec3 o(RTCRayN_org_x(ray, N, i), RTCRayN_org_y(ray, N, i), RTCRayN_org_z(ray, N, i));
        const Vec3 d(RTCRayN_dir_x(ray, N, i), RTCRayN_dir_y(ray, N, i), RTCRayN_dir_z(ray, N, i));
        float& tfar = RTCRayN_tfar(ray, N, i);
        if (!nearest(s, o, d, RTCRayN_tnear(ray, N, i), tfar)) continue;
        glm::dvec3 n = glm::normalize(glm::dvec3(o) + glm::dvec3(d) * double(tfar) - glm::dvec3(s.center));
        RTCHitN_Ng_x(hit, N, i) = float(n.x);
        RTCHitN_Ng_y(hit, N, i) = float(n.y);
        RTCHitN_Ng_z(hit, N, i) = float(n.z);
        RTCHitN_u(hit, N, i) = RTCHitN_v(hit, N, i) = 0.f;
        RTCHitN_primID(hit, N, i) = args->primID;
        RTCHitN_geomID(hit, N, i) = args->geomID;
        RTCHitN_instID(hit, N, i, 0) = RTC_INVALID_GEOMETRY_ID;
    }
}

// For single rays and packets (ShadowBatch traces up to sixteen at a time): lane i of N.
void sphereOccluded(const RTCOccludedFunctionNArguments* args) {
    auto* spheres = static_cast<const Sphere*>(args->geometryUserPtr);
    const Sphere& s = spheres[args->primID];
    RTCRayN* ray = args->ray;
    const unsigned N = args->N;
    for (unsigned i = 0; i < N; ++i) {
        if (!args->valid[i]) continue;
        const Vec3 o(RTCRayN_org_x(ray, N, i), RTCRayN_org_y(ray, N, i), RTCRayN_org_z(ray, N, i));
        const Vec3 d(RTCRayN_dir_x(ray, N, i), RTCRayN_dir_y(ray, N, i), RTCRayN_dir_z(ray, N, i));
        if (blocks(s, o, d, RTCRayN_tnear(ray, N, i), RTCRayN_tfar(ray, N, i))) RTCRayN_tfar(ray, N, i) = -INFINITY;
    }
}

void sphereBounds(const RTCBoundsFunctionArguments* args) {
    auto* spheres = static_cast<const Sphere*>(args->geometryUserPtr);
    const Sphere& s = spheres[args->primID];
    RTCBounds* b = args->bounds_o;
    b->lower_x = s.center.x - s.radius;
    b->lower_y = s.center.y - s.radius;
    b->lower_z = s.center.z - s.radius;
    b->upper_x = s.center.x + s.radius;
    b->upper_y = s.center.y + s.radius;
    b->upper_z = s.center.z + s.radius;
}

bool finite(const Vec3& v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }

// Checks a mesh and grows the bounds by its vertices.
void checkMesh(const Mesh& m, size_t mi, size_t materialCount, Vec3& lo, Vec3& hi) {
    if (m.material < 0 || size_t(m.material) >= materialCount)
        throw std::runtime_error("mesh " + std::to_string(mi) + " has no valid material");
    for (const Vec3& p : m.positions) {
        if (!finite(p)) throw std::runtime_error("mesh " + std::to_string(mi) + " has a non-finite vertex");
        lo = glm::min(lo, p);
        hi = glm::max(hi, p);
    }
    for (const auto& t : m.triangles)
        if (t.x >= m.positions.size() || t.y >= m.positions.size() || t.z >= m.positions.size())
            throw std::runtime_error("mesh " + std::to_string(mi) + " has a vertex index out of range");
    if (!m.normals.empty() && m.normals.size() != m.positions.size())
        throw std::runtime_error("mesh " + std::to_string(mi) + " has normals for only some vertices");
    if (!m.uvs.empty() && m.uvs.size() != m.positions.size())
        throw std::runtime_error("mesh " + std::to_string(mi) + " has texture coordinates for only some vertices");
}

// The triangle light of one emitting triangle; false when it is degenerate
// (never hit, never sampled).
bool triangleLight(const Mesh& m, size_t mi, size_t ti, Light& l) {
    const auto& t = m.triangles[ti];
    l.type = LightType::Triangle;
    l.emission = m.emission;
    l.p0 = m.positions[t.x];
    l.e1 = m.positions[t.y] - l.p0;
    l.e2 = m.positions[t.z] - l.p0;
    Vec3 c = glm::cross(l.e1, l.e2);
    float len = glm::length(c);
    if (!(len > 0.f)) return false;
    l.normal = c / len;
    l.area = 0.5f * len;
    l.meshId = int(mi);
    l.primId = int(ti);
    return true;
}

Light sphereLight(const Sphere& s, size_t si) {
    Light l;
    l.type = LightType::Sphere;
    l.emission = s.emission;
    l.center = s.center;
    l.radius = s.radius;
    l.inward = s.inward;
    l.meshId = -1;
    l.primId = int(si);
    return l;
}

}  // namespace

void Scene::commit() {
    // Area lights from emissive geometry (one light per triangle / sphere).
    std::vector<Light> area;
    for (const Light& l : lights)
        if (!l.isArea()) area.push_back(l);
    lights = std::move(area);
    Vec3 lo(INFINITY), hi(-INFINITY);
    addMeshLights(lo, hi);
    addSphereLights(lo, hi);
    nameLights();
    for (const Light& l : lights)
        if (l.type == LightType::Point) {
            lo = glm::min(lo, l.position);
            hi = glm::max(hi, l.position);
        }
    if (!(lo.x <= hi.x)) lo = hi = Vec3(0.f);
    bounds_.center = 0.5f * (lo + hi);
    bounds_.radius = std::max(0.5f * glm::length(hi - lo), 1e-6f) * 1.01f;
    rayEpsilon_ = 1e-5f * bounds_.radius;

    environment_ = -1;
    for (size_t i = 0; i < lights.size(); ++i)
        if (lights[i].type == LightType::Environment) environment_ = int(i);
    buildLightSelection();
    buildBvh();
    if (camera.width() <= 0 || camera.height() <= 0) throw std::runtime_error("the camera has no image size");
}

void Scene::nameLights() {
    for (Light& l : lights) {
        if (!l.name.empty()) continue;
        const bool mesh = l.type == LightType::Triangle && l.meshId >= 0 && size_t(l.meshId) < meshes.size();
        const bool sphere = l.type == LightType::Sphere && l.primId >= 0 && size_t(l.primId) < spheres.size();
        const std::string& own = mesh     ? meshes[size_t(l.meshId)].name
                                 : sphere ? spheres[size_t(l.primId)].name
                                          : l.name;
        const int m = mesh ? meshes[size_t(l.meshId)].material : sphere ? spheres[size_t(l.primId)].material : -1;
        if (!own.empty())
            l.name = own;
        else if (m >= 0 && size_t(m) < materials.size())
            l.name = materials[size_t(m)].name;
        else
            l.name = l.type == LightType::Point         ? "point light"
                     : l.type == LightType::Directional ? "directional light"
                     : l.type == LightType::Environment ? "environment"
                                                        : "area light";
    }
}

void Scene::addMeshLights(Vec3& lo, Vec3& hi) {
    triangleLight_.assign(meshes.size(), {});
    for (size_t mi = 0; mi < meshes.size(); ++mi) {
        const Mesh& m = meshes[mi];
        checkMesh(m, mi, materials.size(), lo, hi);
        if (!(maxComponent(m.emission) > 0.f)) continue;
        triangleLight_[mi].assign(m.triangles.size(), -1);
        for (size_t ti = 0; ti < m.triangles.size(); ++ti) {
            Light l;
            if (!triangleLight(m, mi, ti, l)) continue;
            triangleLight_[mi][ti] = int(lights.size());
            lights.push_back(l);
        }
    }
}

void Scene::addSphereLights(Vec3& lo, Vec3& hi) {
    sphereLight_.assign(spheres.size(), -1);
    for (size_t si = 0; si < spheres.size(); ++si) {
        const Sphere& s = spheres[si];
        if (s.material < 0 || size_t(s.material) >= materials.size())
            throw std::runtime_error("sphere " + std::to_string(si) + " has no valid material");
        if (!finite(s.center) || !(s.radius > 0.f) || !std::isfinite(s.radius))
            throw std::runtime_error("sphere " + std::to_string(si) + " has an invalid centre or radius");
        lo = glm::min(lo, s.center - Vec3(s.radius));
        hi = glm::max(hi, s.center + Vec3(s.radius));
        if (maxComponent(s.emission) > 0.f) {
            sphereLight_[si] = int(lights.size());
            lights.push_back(sphereLight(s, si));
        }
    }
}

// Light selection proportional to power.
void Scene::buildLightSelection() {
    lightPick_.assign(lights.size(), 0.f);
    lightCdf_.assign(lights.size() + 1, 0.f);
    double total = 0;
    for (const Light& l : lights) total += std::max(0.f, l.power(bounds_));
    if (lights.empty() || !(total > 0)) throw std::runtime_error("the scene has no light (nothing emits)");
    double acc = 0;
    for (size_t i = 0; i < lights.size(); ++i) {
        lightPick_[i] = float(std::max(0.f, lights[i].power(bounds_)) / total);
        acc += lightPick_[i];
        lightCdf_[i + 1] = float(acc);
    }
    lightCdf_.back() = 1.f;
}

// Embree's device configuration: its AVX2 kernels at most. On an AVX-512 CPU
// Embree would pick its AVX-512 ones, which trace these single rays no faster
// but round differently in the last bits: the same image would differ between
// AVX2 and AVX-512 machines (and under valgrind, which hides AVX-512).
// PATHLAB_EMBREE_CONFIG replaces it ("" for Embree's own choice).
namespace {
constexpr const char* kEmbreeConfig = "max_isa=avx2";

// A device for ShadowBatch's 16-wide packets: Embree's AVX-512 kernels, where
// the CPU has them (asked only when PathLab chose the kernels: no
// PATHLAB_EMBREE_CONFIG). Their rounding differs from the AVX2 kernels', but a
// yes-or-no occlusion answer is the same in every test (test_shadow_batch,
// test_image_hashes); the closest hits, whose last bits would differ, stay on
// the AVX2 device.
RTCDevice newOcclusionDevice16() {
    RTCDevice d = rtcNewDevice(nullptr);
    if (d && !rtcGetDeviceProperty(d, RTC_DEVICE_PROPERTY_NATIVE_RAY16_SUPPORTED)) {
        rtcReleaseDevice(d);
        return nullptr;
    }
    return d;
}
}  // namespace

// The Embree BVH over the triangle meshes and the analytic spheres (and its
// copy for 16-wide occlusion packets, where there is a device for them).
void Scene::buildBvh() {
    embree_ = std::make_unique<Embree>();
    const char* userConfig = std::getenv("PATHLAB_EMBREE_CONFIG");
    const std::string config = userConfig ? userConfig : kEmbreeConfig;
    embree_->device = rtcNewDevice(config.empty() ? nullptr : config.c_str());
    if (!embree_->device) throw std::runtime_error("Embree rejected its device configuration '" + config + "'");
    if (rtcGetDeviceProperty(embree_->device, RTC_DEVICE_PROPERTY_NATIVE_RAY8_SUPPORTED)) embree_->occlusionWidth = 8;
    embree_->faceNormals.assign(meshes.size(), {});
    for (size_t mi = 0; mi < meshes.size(); ++mi)
        for (const glm::uvec3& tri : meshes[mi].triangles) {
            const Vec3 &a = meshes[mi].positions[tri.x], &b = meshes[mi].positions[tri.y],
                       &c = meshes[mi].positions[tri.z];
            embree_->faceNormals[mi].push_back(glm::normalize(glm::cross(b - a, c - a)));
        }
    embree_->directSpheres = !spheres.empty() && spheres.size() <= kDirectSpheres;
    embree_->scene = newEmbreeScene(embree_->device, true);
    if (embree_->directSpheres) {  // no Embree geometry: the id it would have
        embree_->sphereGeomId = unsigned(embree_->geomKind.size());
        embree_->geomKind.push_back(1);
        embree_->geomIndex.push_back(-1);
    }
    if (!userConfig && (embree_->occlusionDevice = newOcclusionDevice16())) {
        try {
            embree_->occlusionScene = newEmbreeScene(embree_->occlusionDevice, false);
            embree_->occlusionWidth = 16;
        } catch (const std::exception&) {  // an optional copy: without it, packets of eight
            rtcReleaseDevice(embree_->occlusionDevice);
            embree_->occlusionDevice = nullptr;
        }
    }
}

// Embree's robust scene over the meshes and (unless tested directly) the
// spheres, on `device`; `record` notes what each geometry id stands for.
RTCScene Scene::newEmbreeScene(RTCDevice device, bool record) {
    std::unique_ptr<RTCSceneTy, void (*)(RTCScene)> owned(rtcNewScene(device), rtcReleaseScene);
    RTCScene scene = owned.get();
    if (!scene) throw std::runtime_error("Embree could not make a scene");
    rtcSetSceneFlags(scene, RTC_SCENE_FLAG_ROBUST);  // watertight edges: no leaks in corners
    rtcSetSceneBuildQuality(scene, RTC_BUILD_QUALITY_HIGH);
    auto attach = [&](RTCGeometry g, int kind, int index) {
        rtcCommitGeometry(g);
        unsigned id = rtcAttachGeometry(scene, g);
        rtcReleaseGeometry(g);
        if (!record) return;
        if (embree_->geomKind.size() <= id) embree_->geomKind.resize(id + 1), embree_->geomIndex.resize(id + 1);
        embree_->geomKind[id] = kind;
        embree_->geomIndex[id] = index;
    };
    for (size_t mi = 0; mi < meshes.size(); ++mi) {
        Mesh& m = meshes[mi];
        if (m.triangles.empty()) continue;
        // Embree reads the last float3 vertex with a 16-byte load: one spare vertex of storage behind it.
        m.positions.reserve(m.positions.size() + 1);
        RTCGeometry g = rtcNewGeometry(device, RTC_GEOMETRY_TYPE_TRIANGLE);
        rtcSetSharedGeometryBuffer(g, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3, m.positions.data(), 0, sizeof(Vec3),
                                   m.positions.size());
        rtcSetSharedGeometryBuffer(g, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3, m.triangles.data(), 0,
                                   sizeof(glm::uvec3), m.triangles.size());
        attach(g, 0, int(mi));
    }
    if (!embree_->directSpheres && !spheres.empty()) {
        RTCGeometry g = rtcNewGeometry(device, RTC_GEOMETRY_TYPE_USER);
        rtcSetGeometryUserPrimitiveCount(g, unsigned(spheres.size()));
        rtcSetGeometryUserData(g, spheres.data());
        rtcSetGeometryBoundsFunction(g, sphereBounds, nullptr);
        rtcSetGeometryIntersectFunction(g, sphereIntersect);
        rtcSetGeometryOccludedFunction(g, sphereOccluded);
        attach(g, 1, -1);
    }
    rtcCommitScene(scene);
    if (rtcGetDeviceError(device) != RTC_ERROR_NONE) throw std::runtime_error("Embree failed to build the scene");
    return owned.release();
}

bool Scene::intersect(const Vec3& o, const Vec3& d, float tMin, float tMax, Hit& hit) const {
    RTCIntersectContext ctx;
    rtcInitIntersectContext(&ctx);
    RTCRayHit rh;
    rh.ray.org_x = o.x;
    rh.ray.org_y = o.y;
    rh.ray.org_z = o.z;
    rh.ray.dir_x = d.x;
    rh.ray.dir_y = d.y;
    rh.ray.dir_z = d.z;
    rh.ray.tnear = tMin;
    rh.ray.tfar = tMax;
    rh.ray.mask = ~0u;
    rh.ray.flags = 0;
    rh.ray.time = 0.f;
    rh.hit.geomID = RTC_INVALID_GEOMETRY_ID;
    rh.hit.instID[0] = RTC_INVALID_GEOMETRY_ID;
    // The spheres first: Embree then skips what lies behind the nearest one.
    double sphereT = 0.0;
    const int sphere = nearestDirectSphere(o, d, tMin, rh.ray.tfar, sphereT);
    rtcIntersect1(embree_->scene, &ctx, &rh);
    // Embree keeps a triangle at the sphere's distance rounded to float; the sphere
    // wins if its exact distance is nearer (the answer of testing it after the BVH).
    if (sphere >= 0 && (rh.hit.geomID == RTC_INVALID_GEOMETRY_ID || sphereT < double(rh.ray.tfar))) {
        rh.ray.tfar = float(sphereT);
        rh.hit.geomID = embree_->sphereGeomId;
        rh.hit.primID = unsigned(sphere);
    }
    if (rh.hit.geomID == RTC_INVALID_GEOMETRY_ID) return false;
    hit.t = rh.ray.tfar;
    hit.p = o + d * hit.t;
    hit.geomId = int(rh.hit.geomID);
    hit.primId = int(rh.hit.primID);
    hit.light = -1;
    if (embree_->geomKind[rh.hit.geomID] == 1) {
        const Sphere& s = spheres[rh.hit.primID];
        Vec3 n = glm::normalize(hit.p - s.center);
        if (s.inward) n = -n;
        hit.ng = hit.ns = n;
        hit.p = s.center + (hit.p - s.center) * (s.radius / glm::length(hit.p - s.center));
        hit.uv = Vec2(0.f);
        hit.material = s.material;
        if (maxComponent(s.emission) > 0.f) hit.light = sphereLight_[rh.hit.primID];
        return true;
    }
    const int mi = embree_->geomIndex[rh.hit.geomID];
    const Mesh& m = meshes[mi];
    const glm::uvec3& tri = m.triangles[rh.hit.primID];
    float u = rh.hit.u, v = rh.hit.v, w = 1.f - u - v;
    const Vec3 &a = m.positions[tri.x], &b = m.positions[tri.y], &c = m.positions[tri.z];
    hit.p = w * a + u * b + v * c;  // barycentric point: more accurate than o + t d
    hit.ng = embree_->faceNormals[size_t(mi)][rh.hit.primID];
    if (!m.normals.empty()) {
        Vec3 ns = w * m.normals[tri.x] + u * m.normals[tri.y] + v * m.normals[tri.z];
        float len = glm::length(ns);
        hit.ns = len > 0.f ? ns / len : hit.ng;
        if (glm::dot(hit.ns, hit.ng) < 0.f) hit.ns = -hit.ns;
    } else {
        hit.ns = hit.ng;
    }
    hit.uv = m.uvs.empty() ? Vec2(u, v) : w * m.uvs[tri.x] + u * m.uvs[tri.y] + v * m.uvs[tri.z];
    hit.material = m.material;
    if (maxComponent(m.emission) > 0.f) hit.light = triangleLight_[mi][rh.hit.primID];
    return true;
}

bool Scene::occluded(const Vec3& o, const Vec3& d, float tMin, float tMax) const {
    if (embree_->directSpheres)
        for (const Sphere& s : spheres)
            if (blocks(s, o, d, tMin, tMax)) return true;
    RTCIntersectContext ctx;
    rtcInitIntersectContext(&ctx);
    RTCRay ray;
    ray.org_x = o.x;
    ray.org_y = o.y;
    ray.org_z = o.z;
    ray.dir_x = d.x;
    ray.dir_y = d.y;
    ray.dir_z = d.z;
    ray.tnear = tMin;
    ray.tfar = tMax;
    ray.mask = ~0u;
    ray.flags = 0;
    ray.time = 0.f;
    rtcOccluded1(embree_->scene, &ctx, &ray);
    return ray.tfar < 0.f;
}

RTCSceneTy* Scene::embreeScene() const { return embree_->scene; }

bool Scene::directSpheres() const { return embree_->directSpheres; }

int Scene::occlusionPacketWidth() const { return embree_->occlusionWidth; }

RTCSceneTy* Scene::occlusionScene() const { return embree_->occlusionScene ? embree_->occlusionScene : embree_->scene; }

int Scene::nearestDirectSphere(const Vec3& o, const Vec3& d, float tMin, float& tFar, double& tExact) const {
    int found = -1;
    for (size_t i = 0; embree_->directSpheres && i < spheres.size(); ++i)
        if (nearest(spheres[i], o, d, tMin, tFar, tExact)) found = int(i);
    return found;
}

bool Scene::directSphereNearest(const Vec3& o, const Vec3& d, float tMin, float& tFar) const {
    double tExact;
    return nearestDirectSphere(o, d, tMin, tFar, tExact) >= 0;
}

bool Scene::directSphereBlocks(const Vec3& o, const Vec3& d, float tMin, float tMax) const {
    for (size_t i = 0; embree_->directSpheres && i < spheres.size(); ++i)
        if (blocks(spheres[i], o, d, tMin, tMax)) return true;
    return false;
}

namespace {
// max |p_i|: the scale of p's rounding error.
float maxAbs(const Vec3& p) { return std::max(std::abs(p.x), std::max(std::abs(p.y), std::abs(p.z))); }
}  // namespace

float Scene::rayEpsilon(const Vec3& p) const { return rayEpsilonAt(maxAbs(p)); }

float Scene::surfaceTolerance(const Vec3& p) const { return surfaceToleranceAt(maxAbs(p)); }

// A ray at angle theta to the surface meets it again up to surfaceTolerance / sin(theta) away:
// beyond tMin = rayEpsilon when |cos(n, dir)| < surfaceTolerance / rayEpsilon (about 0.1).
bool Scene::grazing(float scale, const Vec3& n, const Vec3& dir) const {
    if (!(glm::dot(n, n) > 0.f)) return false;
    return std::abs(glm::dot(n, dir)) * rayEpsilonAt(scale) < surfaceToleranceAt(scale);
}

// Is `h` on p's own tangent plane: a surface parallel to p's, through p? Then it is p's
// surface met again (p is off it by rounding), not another one.
bool Scene::onOwnPlane(const Hit& h, const Vec3& p, const Vec3& n) const {
    return std::abs(glm::dot(h.ng, n)) > 0.9999f && std::abs(glm::dot(h.p - p, n)) <= surfaceTolerance(p);
}

// Spheres know their own origins (sphereRoots): the tangent-plane rule is for triangles.
bool Scene::onOwnTriangles(const Hit& h, const Vec3& p, const Vec3& n) const {
    return embree_->geomKind[size_t(h.geomId)] == 0 && onOwnPlane(h, p, n);
}

bool Scene::intersect(const Vec3& o, const Vec3& n, const Vec3& d, float tMin, float tMax, Hit& hit) const {
    if (!grazing(maxAbs(o), n, d)) return intersect(o, d, tMin, tMax, hit);
    for (int skip = 0; skip < 8; ++skip) {
        if (!intersect(o, d, tMin, tMax, hit)) return false;
        if (!onOwnTriangles(hit, o, n)) return true;
        tMin = std::nextafter(hit.t, INFINITY);
    }
    return false;
}

bool Scene::segmentClear(const Vec3& a, const Vec3& na, const Vec3& dir, float t0, float t1, const Vec3& b,
                         const Vec3& nb, bool grazingA, bool grazingB) const {
    for (int skip = 0; skip < 8; ++skip) {
        Hit h;
        if (!intersect(a, dir, t0, t1, h)) return true;
        if (grazingA && onOwnTriangles(h, a, na)) {
            t0 = std::nextafter(h.t, INFINITY);  // a's own surface: look further
            continue;
        }
        // The nearest hit is b's own surface: nothing stands in front of it.
        return grazingB && std::isfinite(t1) && onOwnPlane(h, b, nb);
    }
    return true;
}

// max |p_i| of each end once: for its ray epsilon and for its grazing test.
Scene::Segment Scene::shadowSegment(const Vec3& a, const Vec3& na, const Vec3& b, const Vec3& nb, Vec3& dir,
                                    float& tMin, float& tMax) const {
    Vec3 d = b - a;
    float len = glm::length(d);
    if (!(len > 0.f)) return Segment::Trivial;
    const float ma = maxAbs(a), mb = maxAbs(b);
    const float ea = rayEpsilonAt(ma), eb = rayEpsilonAt(mb);
    if (len <= ea + eb) return Segment::Trivial;
    dir = d / len;
    tMin = ea;
    tMax = len - eb;
    return grazing(ma, na, dir) || grazing(mb, nb, -dir) ? Segment::Grazing : Segment::Ray;
}

bool Scene::visible(const Vec3& a, const Vec3& na, const Vec3& b, const Vec3& nb) const {
    Vec3 dir;
    float t0, t1;
    switch (shadowSegment(a, na, b, nb, dir, t0, t1)) {
    case Segment::Trivial: return true;
    case Segment::Ray: return !occluded(a, dir, t0, t1);
    case Segment::Grazing: break;
    }
    const float ma = maxAbs(a), mb = maxAbs(b);
    return segmentClear(a, na, dir, t0, t1, b, nb, grazing(ma, na, dir), grazing(mb, nb, -dir));
}

bool Scene::unoccluded(const Vec3& p, const Vec3& n, const Vec3& dir) const {
    const float m = maxAbs(p), e = rayEpsilonAt(m);
    if (!grazing(m, n, dir)) return !occluded(p, dir, e, INFINITY);
    return segmentClear(p, n, dir, e, INFINITY, p, Vec3(0.f), true, false);
}

bool Scene::visible(const Vec3& a, const Vec3& b) const {
    Vec3 d = b - a;
    float len = glm::length(d);
    if (!(len > 0.f)) return true;
    float ea = rayEpsilon(a), eb = rayEpsilon(b);
    if (len <= ea + eb) return true;
    return !occluded(a, d / len, ea, len - eb);
}

int Scene::pickLight(float u, float& prob) const {
    auto it = std::upper_bound(lightCdf_.begin(), lightCdf_.end(), u);
    int i = std::clamp(int(it - lightCdf_.begin()) - 1, 0, int(lights.size()) - 1);
    while (lightPick_[i] == 0.f && i > 0) --i;
    prob = lightPick_[i];
    return i;
}

}  // namespace pl
