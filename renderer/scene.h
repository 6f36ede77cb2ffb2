// The renderer's scene: triangle meshes and analytic spheres (Embree for
// every ray query), materials, lights and the camera. Built by scenes/ (code
// or glTF); call commit() once before rendering.
#pragma once
#include <memory>
#include <string>
#include <vector>
#include <glm/gtc/type_precision.hpp>
#include "camera.h"
#include "light.h"
#include "material.h"

struct RTCSceneTy;   // Embree's scene (RTCScene in embree3/rtcore_geometry.h)
struct RTCDeviceTy;  // Embree's device (RTCDevice in embree3/rtcore_device.h)

namespace pl {

struct Texture {
    int width = 0, height = 0;
    std::vector<Rgb> texels;           // linear RGB, row 0 = top (v = 0)
    Rgb lookup(const Vec2& uv) const;  // bilinear, repeat
};

struct Mesh {
    std::string name;  // for tables; area lights made from it take it
    std::vector<Vec3> positions;
    std::vector<Vec3> normals;  // optional shading normals, per vertex
    std::vector<Vec2> uvs;      // optional
    std::vector<glm::uvec3> triangles;
    int material = 0;
    Rgb emission{0.f};  // > 0: every triangle is a one-sided area light (front = CCW)
};

struct Sphere {
    std::string name;
    Vec3 center{0.f};
    float radius = 1.f;
    int material = 0;
    bool inward = false;  // normals point inside (a furnace)
    Rgb emission{0.f};
};

struct Hit {
    float t = 0.f;
    Vec3 p{0.f}, ng{0.f}, ns{0.f};  // ng, ns: outward (front) normals
    Vec2 uv{0.f};
    int material = -1;
    int light = -1;  // index in Scene::lights when the surface emits
    int geomId = -1, primId = -1;
};

class Scene {
public:
    Scene();
    ~Scene();
    Scene(Scene&&) noexcept;
    Scene& operator=(Scene&&) noexcept;
    Scene(const Scene&) = delete;

    std::string name, description;
    std::vector<Material> materials;
    std::vector<Mesh> meshes;
    std::vector<Sphere> spheres;
    std::vector<Light> lights;  // point / directional / environment; area lights are added by commit()
    std::vector<Texture> textures;
    Camera camera;

    // Builds area lights from emissive geometry, bounds, light selection and the BVH.
    // Throws std::runtime_error on an invalid scene (no light, bad indices).
    void commit();

    // Rays start exactly at a vertex and ignore hits closer than tMin (rayEpsilon),
    // so that a ray's direction is exactly the direction between its two vertices.
    bool intersect(const Vec3& origin, const Vec3& dir, float tMin, float tMax, Hit& hit) const;
    // The same for a ray leaving a surface vertex with geometric normal n (0: not on a surface).
    // The vertex is off its surface by float rounding (up to about 1e-6 R + 4e-7 |p|), so a
    // ray leaving it at a grazing angle can meet that surface again beyond tMin: hits on the
    // vertex's own tangent plane (a surface parallel to it, through it) are skipped then.
    bool intersect(const Vec3& origin, const Vec3& n, const Vec3& dir, float tMin, float tMax, Hit& hit) const;
    bool occluded(const Vec3& origin, const Vec3& dir, float tMin, float tMax) const;
    // Visibility of the segment between two vertices.
    bool visible(const Vec3& a, const Vec3& b) const;
    // The same for vertices on surfaces with geometric normals na, nb (zero for points:
    // the camera, a point light), with the rule of intersect() above at both ends (no
    // shadow acne under grazing light); any other surface still blocks the segment.
    bool visible(const Vec3& a, const Vec3& na, const Vec3& b, const Vec3& nb) const;
    // visible()'s set-up of the segment a - b: Trivial (too short to hold anything: visible),
    // Ray (one occlusion ray decides: from a along dir over (tMin, tMax); ShadowBatch traces
    // these in packets) or Grazing (an end may meet its own surface: visible() itself).
    enum class Segment { Trivial, Ray, Grazing };
    Segment shadowSegment(const Vec3& a, const Vec3& na, const Vec3& b, const Vec3& nb, Vec3& dir, float& tMin,
                          float& tMax) const;
    // The ray from the surface point p (normal n) in the unit direction dir to infinity is
    // free (infinite lights), with the same rule at p.
    bool unoccluded(const Vec3& p, const Vec3& n, const Vec3& dir) const;
    // Self-intersection distance at p: relative to the scene size and to |p|.
    float rayEpsilon(const Vec3& p) const;

    const BoundingSphere& bounds() const { return bounds_; }
    int environmentLight() const { return environment_; }
    // Light selection by power (discrete density).
    int pickLight(float u, float& prob) const;
    float lightPickProb(int light) const { return lightPick_[light]; }
    Rgb diffuseAlbedo(const Material& m, const Vec2& uv) const;
    size_t triangleCount() const;
    // The Embree scene (robust mode) every query above runs on, for a bare ray loop to compare with.
    RTCSceneTy* embreeScene() const;
    // A few spheres are not in that scene: intersect() and occluded() test
    // them directly before the BVH. A bare loop does the same with these.
    bool directSpheres() const;
    // The widest packet of occlusion rays Embree traces natively here: 16 (its
    // AVX-512 kernels, on occlusionScene()), 8, or 1 (ShadowBatch casts single rays).
    int occlusionPacketWidth() const;
    // The scene ShadowBatch's 16-wide packets go to: a second BVH over the
    // same geometry on a device with Embree's AVX-512 kernels, where the CPU
    // has them and PATHLAB_EMBREE_CONFIG is unset; else embreeScene().
    RTCSceneTy* occlusionScene() const;
    bool directSphereNearest(const Vec3& o, const Vec3& d, float tMin, float& tFar) const;  // shortens tFar
    bool directSphereBlocks(const Vec3& o, const Vec3& d, float tMin, float tMax) const;

private:
    // The nearest of the directly tested spheres in (tMin, tFar), or -1; shortens tFar
    // and gives its distance unrounded in tExact.
    int nearestDirectSphere(const Vec3& o, const Vec3& d, float tMin, float& tFar, double& tExact) const;
    void addMeshLights(Vec3& lo, Vec3& hi);
    void nameLights();  // area lights after their geometry (or material), others after their type
    void addSphereLights(Vec3& lo, Vec3& hi);
    void buildLightSelection();
    void buildBvh();
    RTCSceneTy* newEmbreeScene(RTCDeviceTy* device, bool record);
    // The segment's ends known to be grazing (at least one): hits on their own planes are skipped.
    bool segmentClear(const Vec3& a, const Vec3& na, const Vec3& dir, float t0, float t1, const Vec3& b, const Vec3& nb,
                      bool grazingA, bool grazingB) const;
    float surfaceTolerance(const Vec3& p) const;  // how far a rounded vertex can be off its surface
    // rayEpsilon and surfaceTolerance of a vertex whose max |p_i| is `scale` (maxAbs in scene.cpp).
    float rayEpsilonAt(float scale) const { return rayEpsilon_ + 4e-7f * scale; }
    float surfaceToleranceAt(float scale) const { return 0.1f * rayEpsilon_ + 4e-7f * scale; }
    // Its own surface may lie beyond tMin; `scale` = max |p_i| of the vertex (maxAbs).
    bool grazing(float scale, const Vec3& n, const Vec3& dir) const;
    bool onOwnPlane(const Hit& h, const Vec3& p, const Vec3& n) const;
    bool onOwnTriangles(const Hit& h, const Vec3& p, const Vec3& n) const;
    struct Embree;
    std::unique_ptr<Embree> embree_;
    BoundingSphere bounds_;
    int environment_ = -1;
    std::vector<float> lightPick_, lightCdf_;
    std::vector<std::vector<int>> triangleLight_;  // [mesh][triangle] -> light or -1
    std::vector<int> sphereLight_;
    float rayEpsilon_ = 1e-4f;
};

}  // namespace pl
