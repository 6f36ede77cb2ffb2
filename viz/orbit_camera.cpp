#include "orbit_camera.h"
#include <algorithm>
#include <cmath>
#include <glm/gtc/matrix_transform.hpp>

namespace pl::viz {

namespace {
// Two unit vectors spanning the plane perpendicular to `up`.
void horizon(const Vec3& up, Vec3& a, Vec3& b) {
    Frame f(glm::normalize(up));
    a = f.s;
    b = f.t;
}
}  // namespace

Vec3 OrbitCamera::eye() const {
    Vec3 a, b;
    horizon(up, a, b);
    Vec3 dir = std::cos(pitch) * (std::cos(yaw) * a + std::sin(yaw) * b) + std::sin(pitch) * glm::normalize(up);
    return target + distance * dir;
}

glm::mat4 OrbitCamera::view() const { return glm::lookAt(eye(), target, up); }

glm::mat4 OrbitCamera::projection(float aspect) const {
    return glm::perspective(glm::radians(fovY), aspect, distance * 0.01f, distance * 100.f);
}

void OrbitCamera::orbit(float dx, float dy) {
    yaw -= dx * 0.008f;
    pitch = std::clamp(pitch + dy * 0.008f, -1.55f, 1.55f);
}

void OrbitCamera::pan(float dx, float dy, float viewportHeight) {
    Vec3 e = eye();
    Vec3 f = glm::normalize(target - e);
    Vec3 r = glm::normalize(glm::cross(f, up));
    Vec3 u = glm::cross(r, f);
    float perPixel = 2.f * distance * std::tan(glm::radians(fovY) * 0.5f) / std::max(viewportHeight, 1.f);
    target += (-dx * r + dy * u) * perPixel;
}

void OrbitCamera::zoom(float steps) { distance = std::clamp(distance * std::pow(0.88f, steps), 1e-3f, 1e6f); }

OrbitCamera defaultOrbit(const Scene& scene) {
    OrbitCamera o;
    const Camera& cam = scene.camera;
    o.up = glm::normalize(cam.up());
    const BoundingSphere& b = scene.bounds();
    // Frame both the scene and the render camera: look at a point between
    // them from behind the camera, turned 40 degrees and raised 30 degrees.
    float radius = std::isfinite(b.radius) && b.radius > 0.f ? b.radius : 1.f;
    Vec3 toCam = cam.position() - b.center;
    float camDist = glm::length(toCam);
    o.target = camDist < 20.f * radius ? b.center + 0.3f * toCam : b.center;
    Vec3 a, bb;
    horizon(o.up, a, bb);
    Vec3 back = -cam.forward();
    float yaw0 = std::atan2(glm::dot(back, bb), glm::dot(back, a));
    o.yaw = yaw0 + 0.7f;
    o.pitch = 0.5f;
    o.distance = std::max(2.8f * radius, camDist < 20.f * radius ? 1.1f * camDist + 1.2f * radius : 0.f);
    return o;
}

}  // namespace pl::viz
