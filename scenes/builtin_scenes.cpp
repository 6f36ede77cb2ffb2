// Built-in classroom scenes, exact to the numbers in docs/notation.md ("Canonical scenes").
#include <stdexcept>
#include "scene_builder.h"
#include "scene_library.h"

namespace pl::scenes {

// SmallVCM's Cornell box (z up, no front wall), light box under the ceiling
// emitting 25.03329895614464 downward from its bottom face.
Scene cornellSmallVcm(bool glossyFloor, bool largeMirrorSphere) {
    Scene sc;
    sc.name = glossyFloor ? "cornell-smallvcm" : "cornell-smallvcm-diffuse";
    sc.description =
        glossyFloor
            ? "SmallVCM's Cornell box, scene 1: glossy Phong floor (0.1 diffuse + 0.7 Phong, n=90), blue back wall, "
              "large mirror sphere under a small light box. Caustics and glossy reflections of the light: "
              "the case for bidirectional techniques."
            : "SmallVCM's Cornell box with diffuse walls and floor, no sphere, under the light box: every technique "
              "can sample every path, so PT, LT and BPT must agree.";
    sc.camera = Camera(Vec3(-0.0439815f, -4.12529f, 0.222539f), Vec3(0.00688625f, 0.998505f, -0.0542161f),
                       Vec3(3.73896e-4f, 0.0542148f, 0.998529f), 45.f, 512, 512);
    const int emitter = addMaterial(sc, diffuse("light (emits only)", Rgb(0.f)));
    const int floorM = glossyFloor ? addMaterial(sc, phong("glossy floor", Rgb(0.1f), Rgb(0.7f), 90.f)) : -1;
    const int green = addMaterial(sc, diffuse("green left wall", Rgb(0.156863f, 0.803922f, 0.172549f)));
    const int red = addMaterial(sc, diffuse("red right wall", Rgb(0.803922f, 0.152941f, 0.152941f)));
    const int white = addMaterial(sc, diffuse("white", Rgb(0.803922f)));
    const int blue = addMaterial(sc, diffuse("blue back wall", Rgb(0.156863f, 0.172549f, 0.803922f)));
    const int mirrorM = addMaterial(sc, mirror("mirror"));

    const Vec3 cb[8] = {{-1.27029f, 1.30455f, -1.28002f},  {1.28975f, 1.30455f, -1.28002f},
                        {1.28975f, 1.30455f, 1.28002f},    {-1.27029f, 1.30455f, 1.28002f},
                        {-1.27029f, -1.25549f, -1.28002f}, {1.28975f, -1.25549f, -1.28002f},
                        {1.28975f, -1.25549f, 1.28002f},   {-1.27029f, -1.25549f, 1.28002f}};
    addTriangles(sc, {{cb[0], cb[4], cb[5]}, {cb[5], cb[1], cb[0]}}, glossyFloor ? floorM : white);  // floor
    addTriangles(sc, {{cb[0], cb[1], cb[2]}, {cb[2], cb[3], cb[0]}}, glossyFloor ? blue : white);    // back wall
    addTriangles(sc, {{cb[2], cb[6], cb[7]}, {cb[7], cb[3], cb[2]}}, white);                         // ceiling
    addTriangles(sc, {{cb[3], cb[7], cb[4]}, {cb[4], cb[0], cb[3]}}, green);                         // left wall
    addTriangles(sc, {{cb[1], cb[5], cb[6]}, {cb[6], cb[2], cb[1]}}, red);                           // right wall
    if (largeMirrorSphere) {
        const float r = 0.8f;
        sc.spheres.push_back(sphere((cb[0] + cb[1] + cb[4] + cb[5]) * 0.25f + Vec3(0.f, 0.f, r), r, mirrorM));
    }
    const Vec3 lb[8] = {{-0.25f, 0.25f, 1.26002f}, {0.25f, 0.25f, 1.26002f},   {0.25f, 0.25f, 1.28002f},
                        {-0.25f, 0.25f, 1.28002f}, {-0.25f, -0.25f, 1.26002f}, {0.25f, -0.25f, 1.26002f},
                        {0.25f, -0.25f, 1.28002f}, {-0.25f, -0.25f, 1.28002f}};
    addTriangles(sc,
                 {{lb[0], lb[2], lb[1]},
                  {lb[2], lb[0], lb[3]},  // back
                  {lb[3], lb[4], lb[7]},
                  {lb[4], lb[3], lb[0]},  // left
                  {lb[1], lb[6], lb[5]},
                  {lb[6], lb[1], lb[2]},  // right
                  {lb[4], lb[5], lb[6]},
                  {lb[6], lb[7], lb[4]}},  // front
                 white);
    sc.meshes.back().name = "light box sides";
    addTriangles(sc, {{lb[0], lb[5], lb[4]}, {lb[5], lb[0], lb[1]}}, emitter, Rgb(25.03329895614464f));
    sc.meshes.back().name = "light box";
    return sc;
}

// Inside a closed diffuse sphere of albedo rho emitting Le everywhere:
// L = Le (1 - rho^K) / (1 - rho) for paths up to K segments (docs/notation.md, "Closed-form checks").
Scene furnace(float albedo, float emission, float radius, float lensRadius) {
    if (!(albedo >= 0.f && albedo < 1.f)) throw std::runtime_error("furnace: albedo must be in [0, 1)");
    if (!(emission > 0.f)) throw std::runtime_error("furnace: emission must be > 0");
    Scene sc;
    sc.name = "furnace";
    sc.description =
        "White furnace: the camera inside a closed diffuse sphere (albedo rho) that emits Le everywhere; "
        "L = Le (1 - rho^K) / (1 - rho). Every technique with t >= 2 has zero variance in every pixel "
        "(noise there is a pdf bug); light tracing's splats (t = 1) land on random pixels.";
    addFurnaceSphere(sc, Vec3(0.f), radius, albedo, emission);
    // lens > 0: a thin lens focused on the far wall; light subpaths can hit it (t = 0).
    if (!(lensRadius >= 0.f && lensRadius < 0.5f * radius))
        throw std::runtime_error("furnace: lens must be in [0, radius/2)");
    sc.camera = Camera(Vec3(0.f), Vec3(0.f, 1.f, 0.f), Vec3(0.f, 0.f, 1.f), 60.f, 64, 64, lensRadius, radius);
    return sc;
}

// Point light of intensity I at height h over a diffuse plane of albedo rho:
// E = I h / (h^2 + x^2)^(3/2), L = rho E / pi (docs/notation.md, "Closed-form checks").
Scene pointOverPlane(float intensity, float height, float albedo) {
    Scene sc;
    sc.name = "point-over-plane";
    sc.description =
        "A point light of intensity I at height h over a diffuse plane: L(x) = rho I h / (pi (h^2 + x^2)^1.5). "
        "Only k = 2 light; s = 0 is impossible (delta light).";
    const int m = addMaterial(sc, diffuse("plane", Rgb(albedo)));
    const float e = 50.f;
    addQuad(sc, {-e, -e, 0.f}, {e, -e, 0.f}, {e, e, 0.f}, {-e, e, 0.f}, m);
    sc.lights.push_back(pointLight(Vec3(0.f, 0.f, height), Rgb(intensity)));
    sc.camera = Camera(Vec3(0.f, 0.f, 4.f), Vec3(0.f, 0.f, -1.f), Vec3(0.f, 1.f, 0.f), 90.f, 64, 64);
    return sc;
}

}  // namespace pl::scenes
