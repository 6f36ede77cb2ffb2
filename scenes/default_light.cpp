// The default light of a scene that brings none: glTF models are usually
// exported without lamps. A constant white environment of radiance
// Le = kDefaultLightRadiance lights every surface the camera can see from
// every side it can be seen from, adds no geometry that could block or frame
// the view, and needs no camera to be placed: a diffuse surface of albedo rho
// under it shows at most rho * Le (all of it where nothing occludes the sky).
#include <cstdio>
#include "scene_builder.h"
#include "scene_library.h"

namespace pl::scenes {

bool emitsLight(const Scene& scene) {
    if (!scene.lights.empty()) return true;
    for (const Mesh& m : scene.meshes)
        if (!m.triangles.empty() && maxComponent(m.emission) > 0.f) return true;
    for (const Sphere& s : scene.spheres)
        if (maxComponent(s.emission) > 0.f) return true;
    return false;
}

std::string addDefaultLight(Scene& scene) {
    scene.lights.push_back(environmentLight(Rgb(kDefaultLightRadiance)));
    char text[160];
    std::snprintf(text, sizeof text,
                  "the scene has no light: rendering under the default light, a constant white environment of "
                  "radiance %g (--no-default-light refuses instead)",
                  double(kDefaultLightRadiance));
    return text;
}

}  // namespace pl::scenes
