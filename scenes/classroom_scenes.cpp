// The classroom scene set. Numbers from docs/notation.md ("Canonical scenes")
// where it has them; every other choice is stated in the scene's description, which `pathlab scenes` prints.
#include "classroom_scenes.h"
#include <cmath>
#include "scene_builder.h"
#include "scene_library.h"

namespace pl::scenes {

namespace {

constexpr double kPiD = 3.14159265358979323846;

ClassroomScene finish(std::string file, Scene sc, const CameraSpec& cam) {
    sc.camera = cameraOf(cam);
    return {std::move(file), std::move(sc), cam};
}

// --- cornell: the measured Cornell box (Cornell University Program of Computer Graphics) ---
ClassroomScene cornell() {
    Scene sc;
    sc.name = "cornell";
    sc.description =
        "The Cornell box with the measured geometry published by the Cornell Program of Computer Graphics "
        "(in metres, y up; the light sits 0.1 mm under the ceiling instead of in it), every surface Lambertian with "
        "the common RGB approximations of the measured reflectances (white 0.725 0.71 0.68, red 0.63 0.065 0.05, "
        "green 0.14 0.45 0.091) and a one-sided area light of radiance (17, 12, 4). Pinhole camera of the original "
        "(35 mm focal length, 25 mm film: 39.31 degrees). Nothing is specular and the light has area, so every "
        "technique except t=0 (pinhole) is possible: PT, LT and BPT converge to the same image; compare their noise.";
    const float mm = 0.001f;
    auto P = [&](float x, float y, float z) { return Vec3(x, y, z) * mm; };
    const int white = addMaterial(sc, diffuse("white", Rgb(0.725f, 0.71f, 0.68f)));
    const int red = addMaterial(sc, diffuse("red (left wall)", Rgb(0.63f, 0.065f, 0.05f)));
    const int green = addMaterial(sc, diffuse("green (right wall)", Rgb(0.14f, 0.45f, 0.091f)));
    const int emitter = addMaterial(sc, diffuse("light (emits only)", Rgb(0.f)));
    const Vec3 inside = P(278.f, 274.4f, 279.6f);
    Mesh floor = mesh(white), ceiling = mesh(white), back = mesh(white), left = mesh(red), right = mesh(green);
    quadFacing(floor, P(552.8f, 0, 0), P(0, 0, 0), P(0, 0, 559.2f), P(549.6f, 0, 559.2f), inside);
    quadFacing(ceiling, P(556.f, 548.8f, 0), P(556.f, 548.8f, 559.2f), P(0, 548.8f, 559.2f), P(0, 548.8f, 0), inside);
    quadFacing(back, P(549.6f, 0, 559.2f), P(0, 0, 559.2f), P(0, 548.8f, 559.2f), P(556.f, 548.8f, 559.2f), inside);
    quadFacing(right, P(0, 0, 559.2f), P(0, 0, 0), P(0, 548.8f, 0), P(0, 548.8f, 559.2f), inside);
    quadFacing(left, P(552.8f, 0, 0), P(549.6f, 0, 559.2f), P(556.f, 548.8f, 559.2f), P(556.f, 548.8f, 0), inside);
    Mesh shortBlock = mesh(white), tallBlock = mesh(white);
    const Vec3 sc0 = P(186.f, 82.5f, 168.5f), tc0 = P(368.5f, 165.f, 351.5f);
    quadFacing(shortBlock, P(130, 165, 65), P(82, 165, 225), P(240, 165, 272), P(290, 165, 114), sc0, true);
    quadFacing(shortBlock, P(290, 0, 114), P(290, 165, 114), P(240, 165, 272), P(240, 0, 272), sc0, true);
    quadFacing(shortBlock, P(130, 0, 65), P(130, 165, 65), P(290, 165, 114), P(290, 0, 114), sc0, true);
    quadFacing(shortBlock, P(82, 0, 225), P(82, 165, 225), P(130, 165, 65), P(130, 0, 65), sc0, true);
    quadFacing(shortBlock, P(240, 0, 272), P(240, 165, 272), P(82, 165, 225), P(82, 0, 225), sc0, true);
    quadFacing(tallBlock, P(423, 330, 247), P(265, 330, 296), P(314, 330, 456), P(472, 330, 406), tc0, true);
    quadFacing(tallBlock, P(423, 0, 247), P(423, 330, 247), P(472, 330, 406), P(472, 0, 406), tc0, true);
    quadFacing(tallBlock, P(472, 0, 406), P(472, 330, 406), P(314, 330, 456), P(314, 0, 456), tc0, true);
    quadFacing(tallBlock, P(314, 0, 456), P(314, 330, 456), P(265, 330, 296), P(265, 0, 296), tc0, true);
    quadFacing(tallBlock, P(265, 0, 296), P(265, 330, 296), P(423, 330, 247), P(423, 0, 247), tc0, true);
    Mesh light = mesh(emitter, Rgb(17.f, 12.f, 4.f));
    light.name = "ceiling light";
    quad(light, P(343.f, 548.7f, 227.f), P(343.f, 548.7f, 332.f), P(213.f, 548.7f, 332.f), P(213.f, 548.7f, 227.f),
         Vec3(0, -1, 0));
    for (Mesh* m : {&floor, &ceiling, &back, &right, &left, &shortBlock, &tallBlock, &light})
        sc.meshes.push_back(std::move(*m));
    const double fov = 2.0 * std::atan(12.5 / 35.0) * 180.0 / kPiD;
    CameraSpec cam = lookAt(P(278.f, 273.f, -800.f), P(278.f, 273.f, 0.f), float(fov), 512, 512);
    cam.forward = Vec3(0.f, 0.f, 1.f);
    return finish("cornell.gltf", std::move(sc), cam);
}

// --- cornell-smallvcm-0..3: SmallVCM's four scenes (docs/notation.md, "Canonical scenes") ---
CameraSpec smallVcmCamera() {
    CameraSpec c;
    c.position = Vec3(-0.0439815f, -4.12529f, 0.222539f);
    c.forward = Vec3(0.00688625f, 0.998505f, -0.0542161f);
    c.up = Vec3(3.73896e-4f, 0.0542148f, 0.998529f);
    c.fovX = 45.f;
    return c;
}

ClassroomScene smallVcm(int variant) {
    static const char* const what[4] = {
        "0: a small mirror sphere (left) and a small glass sphere (IOR 1.6, right) lit by a directional sun whose "
        "light "
        "travels along (-1, 1.5, -1) with irradiance (10, 4, 0). Both ends are deltas for s=1,t=1 and s=0 "
        "(a sun cannot be hit); the sun's caustic through the glass sphere needs light tracing or s>=2",
        "1: a large mirror sphere (r 0.8) under the light box, whose bottom face emits 25.03329895614464. The light's "
        "reflections in the sphere and on the glossy floor are the case for bidirectional techniques. The same scene "
        "as the built-in cornell-smallvcm, number for number",
        "2: the small mirror and glass spheres lit by a point light at (0, -0.5, 1) of intensity 70/(4 pi): "
        "s=0 is impossible (delta light), so caustics come from light tracing and s>=2 only",
        "3: the small mirror and glass spheres under a constant environment of radiance (135, 206, 250)/255 "
        "that enters through the open front: every technique but t=0 is possible",
    };
    Scene sc = cornellSmallVcm(true, variant == 1);
    sc.name = "cornell-smallvcm-" + std::to_string(variant);
    sc.description =
        "SmallVCM's Cornell box (z up, no front wall, the exact numbers of SmallVCM, listed in docs/notation.md): "
        "glossy "
        "floor (diffuse 0.1 + Phong 0.7, n = 90), blue back wall, diffuse green and red side walls; scene " +
        std::string(what[variant]) + ". Pinhole camera: t=0 is impossible.";
    if (variant != 1) {
        sc.meshes.pop_back();  // the light box's emitting bottom face
        sc.meshes.pop_back();  // and its sides: no light box in these variants
        // Small spheres, r = 0.5, on the floor, 2/7 of the box width in from the side walls (SmallVCM).
        const float r = 0.5f;
        const Vec3 cb0(-1.27029f, 1.30455f, -1.28002f), cb1(1.28975f, 1.30455f, -1.28002f),
            cb4(-1.27029f, -1.25549f, -1.28002f), cb5(1.28975f, -1.25549f, -1.28002f);
        const Vec3 leftWall = (cb0 + cb4) * (1.f / 2.f) + Vec3(0, 0, r),
                   rightWall = (cb1 + cb5) * (1.f / 2.f) + Vec3(0, 0, r);
        const float xlen = rightWall.x - leftWall.x;
        int mirrorM = -1;
        for (size_t i = 0; i < sc.materials.size(); ++i)
            if (sc.materials[i].type == MaterialType::Mirror) mirrorM = int(i);
        if (mirrorM < 0) mirrorM = addMaterial(sc, mirror("mirror"));
        const int glassM = addMaterial(sc, glass("glass (IOR 1.6)", 1.6f));
        sc.spheres.push_back(sphere(leftWall + Vec3(2.f * xlen / 7.f, 0, 0), r, mirrorM));
        sc.spheres.push_back(sphere(rightWall - Vec3(2.f * xlen / 7.f, 0, 0), r, glassM));
        if (variant == 0)
            sc.lights.push_back(directionalLight(glm::normalize(Vec3(-1.f, 1.5f, -1.f)), Rgb(0.5f, 0.2f, 0.f) * 20.f));
        else if (variant == 2)
            sc.lights.push_back(pointLight(Vec3(0.f, -0.5f, 1.0f), Rgb(70.f * (0.25f / kPi))));
        else
            sc.lights.push_back(environmentLight(Rgb(135.f / 255.f, 206.f / 255.f, 250.f / 255.f)));
    }
    const std::string file = sc.name + ".gltf";
    return finish(file, std::move(sc), smallVcmCamera());
}

// --- veach-mis: Veach's MIS scene (thesis fig. 9.2; numbers of the Mitsuba version, docs/notation.md, "Canonical scenes") ---
ClassroomScene veachMis() {
    Scene sc;
    sc.name = "veach-mis";
    const float n[4] = {20.f, 100.f, 500.f, 5000.f};
    sc.description =
        "Veach's multiple importance sampling scene (thesis fig. 9.2): four sphere lights on a row at x = -3.75, "
        "-1.25, 1.25, 3.75 (y = z = 0) with radii 0.03333, 0.1, 0.3, 0.9 and radiance 901.803, 100, 11.1111, 1.23457 "
        "(equal power), reflected by four plates that get smoother towards the camera: Phong exponents n = 20, 100, "
        "500, 5000 (rho_d 0.05, rho_s 0.6), tilted so that each mirrors the lights into the camera at (0, 2, 15) "
        "looking at (0, -2, 2.5) (28 degrees vertical field of view, 768x512). BSDF sampling (s=0) wins on the "
        "smooth plates and the large lights, light sampling (s=1) on the rough plates and the small lights; MIS "
        "keeps the best of both. Try --techniques s0 and s1 with --algo pt.";
    const int backdrop = addMaterial(sc, diffuse("backdrop", Rgb(0.3f)));
    int plateM[4];
    for (int i = 0; i < 4; ++i)
        plateM[i] = addMaterial(sc, phong("plate n=" + std::to_string(int(n[i])), Rgb(0.05f), Rgb(0.6f), n[i]));
    const int emitter = addMaterial(sc, diffuse("light (emits only)", Rgb(0.f)));
    Mesh back = mesh(backdrop);
    quad(back, Vec3(-30, -5, -3), Vec3(30, -5, -3), Vec3(30, 15, -3), Vec3(-30, 15, -3), Vec3(0, 0, 1));
    quad(back, Vec3(-30, -5, -3), Vec3(30, -5, -3), Vec3(30, -5, 30), Vec3(-30, -5, 30), Vec3(0, 1, 0));
    sc.meshes.push_back(std::move(back));
    // Plate i: centre on a line below the lights; normal halfway between the
    // directions to the light row and to the camera (mirror condition).
    const glm::dvec3 eye(0, 2, 15), lights(0, 0, 0);
    for (int i = 0; i < 4; ++i) {
        const glm::dvec3 c(0.0, -0.75 - 0.55 * i, 0.9 + 1.15 * i);
        const glm::dvec3 nrm = glm::normalize(glm::normalize(lights - c) + glm::normalize(eye - c));
        const glm::dvec3 x(1, 0, 0), d = glm::normalize(glm::cross(nrm, x));
        const double hw = 4.5, hd = 0.5;
        Mesh m = mesh(plateM[i]);
        quad(m, Vec3(c - hw * x - hd * d), Vec3(c + hw * x - hd * d), Vec3(c + hw * x + hd * d),
             Vec3(c - hw * x + hd * d), Vec3(nrm));
        sc.meshes.push_back(std::move(m));
    }
    const float xs[4] = {-3.75f, -1.25f, 1.25f, 3.75f}, rs[4] = {0.03333f, 0.1f, 0.3f, 0.9f},
                le[4] = {901.803f, 100.f, 11.1111f, 1.23457f};
    for (int i = 0; i < 4; ++i) {
        sc.spheres.push_back(sphere(Vec3(xs[i], 0.f, 0.f), rs[i], emitter, Rgb(le[i])));
        sc.spheres.back().name = "sphere light " + std::to_string(i + 1);
    }
    const double fovX = 2.0 * std::atan(std::tan(14.0 * kPiD / 180.0) * 768.0 / 512.0) * 180.0 / kPiD;
    return finish("veach-mis.gltf", std::move(sc), lookAt(Vec3(0, 2, 15), Vec3(0, -2, 2.5f), float(fovX), 768, 512));
}

// --- veach-bidir: light that reaches the room indirectly, and glass (Veach's thesis fig. 10.3 in spirit) ---
ClassroomScene veachBidir() {
    Scene sc;
    sc.name = "veach-bidir";
    sc.description =
        "In the spirit of Veach's bidirectional test scene (thesis fig. 10.3): a closed room (6 x 3 x 6, diffuse 0.7) "
        "lit only by a small sphere lamp (r 0.06) inside an open-topped, two-sided diffuse shade on the floor, so its "
        "light reaches the room almost only after bouncing off the ceiling; a glass sphere (IOR 1.5) stands on the "
        "floor. Path tracing's light samples (s=1) from the room are almost always blocked by the shade and its "
        "eye paths rarely find the lamp: it is noisy. Light subpaths leave the shade by themselves, so s>=2 "
        "connections from the bright ceiling make BPT far better, and light tracing draws the glass sphere's caustic.";
    const int wall = addMaterial(sc, diffuse("walls", Rgb(0.7f)));
    const int floorM = addMaterial(sc, diffuse("floor", Rgb(0.55f, 0.45f, 0.35f)));
    const int shade = addMaterial(sc, diffuse("lamp shade (two-sided)", Rgb(0.8f), true));
    const int glassM = addMaterial(sc, glass("glass", 1.5f));
    const int emitter = addMaterial(sc, diffuse("lamp (emits only)", Rgb(0.f)));
    const Vec3 lo(-3, 0, -3), hi(3, 3, 3), mid = 0.5f * (lo + hi);
    Mesh room = mesh(wall), floor = mesh(floorM);
    quadFacing(floor, Vec3(lo.x, 0, lo.z), Vec3(hi.x, 0, lo.z), Vec3(hi.x, 0, hi.z), Vec3(lo.x, 0, hi.z), mid);
    quadFacing(room, Vec3(lo.x, hi.y, lo.z), Vec3(hi.x, hi.y, lo.z), Vec3(hi.x, hi.y, hi.z), Vec3(lo.x, hi.y, hi.z),
               mid);
    quadFacing(room, Vec3(lo.x, 0, lo.z), Vec3(hi.x, 0, lo.z), Vec3(hi.x, hi.y, lo.z), Vec3(lo.x, hi.y, lo.z), mid);
    quadFacing(room, Vec3(lo.x, 0, hi.z), Vec3(hi.x, 0, hi.z), Vec3(hi.x, hi.y, hi.z), Vec3(lo.x, hi.y, hi.z), mid);
    quadFacing(room, Vec3(lo.x, 0, lo.z), Vec3(lo.x, 0, hi.z), Vec3(lo.x, hi.y, hi.z), Vec3(lo.x, hi.y, lo.z), mid);
    quadFacing(room, Vec3(hi.x, 0, lo.z), Vec3(hi.x, 0, hi.z), Vec3(hi.x, hi.y, hi.z), Vec3(hi.x, hi.y, lo.z), mid);
    Mesh lampShade = mesh(shade);
    const Vec3 lamp(-1.6f, 0.f, -1.6f);
    box(lampShade, lamp + Vec3(-0.3f, 0.001f, -0.3f), lamp + Vec3(0.3f, 0.7f, 0.3f), true);
    for (Mesh* m : {&floor, &room, &lampShade}) sc.meshes.push_back(std::move(*m));
    sc.spheres.push_back(sphere(Vec3(0.7f, 0.45f, -0.8f), 0.45f, glassM));
    // Power 4 pi^2 r^2 Le = 100 (renderer units)
    const float r = 0.06f;
    sc.spheres.push_back(
        sphere(lamp + Vec3(0.f, 0.45f, 0.f), r, emitter, Rgb(float(100.0 / (4.0 * kPiD * kPiD * r * r)))));
    sc.spheres.back().name = "lamp bulb";
    return finish("veach-bidir.gltf", std::move(sc),
                  lookAt(Vec3(1.8f, 1.6f, 2.7f), Vec3(-0.6f, 0.7f, -1.2f), 70.f, 512, 384));
}

// --- caustic ---
ClassroomScene caustic() {
    Scene sc;
    sc.name = "caustic";
    sc.description =
        "A glass sphere (r 0.5, IOR 1.5) on a diffuse floor (0.6) in front of a diffuse wall, lit from the side by a "
        "small one-sided area light (0.25 x 0.25, radiance 300) that points at the sphere: the sphere focuses the "
        "light into a bright caustic on the floor beside it. Caustic paths (light, glass, glass, floor, eye) can only "
        "be sampled by s=0 (the eye path must hit the tiny light through the glass by chance) and by light tracing and "
        "s>=2 (the light path goes through the glass, then connects at the floor). Path tracing is very noisy there; "
        "light tracing and BPT show a clean caustic.";
    const int floorM = addMaterial(sc, diffuse("floor", Rgb(0.6f)));
    const int glassM = addMaterial(sc, glass("glass", 1.5f));
    const int emitter = addMaterial(sc, diffuse("light (emits only)", Rgb(0.f)));
    Mesh floor = mesh(floorM);
    quad(floor, Vec3(-5, 0, -2), Vec3(5, 0, -2), Vec3(5, 0, 6), Vec3(-5, 0, 6), Vec3(0, 1, 0));
    quad(floor, Vec3(-5, 0, -2), Vec3(5, 0, -2), Vec3(5, 5, -2), Vec3(-5, 5, -2), Vec3(0, 0, 1));
    sc.meshes.push_back(std::move(floor));
    sc.spheres.push_back(sphere(Vec3(0.f, 0.5f, 0.f), 0.5f, glassM));
    // The light faces the sphere's centre from up and to the left.
    const Vec3 lc(-2.5f, 2.f, 0.f), toSphere = glm::normalize(Vec3(0.f, 0.5f, 0.f) - lc);
    const Frame f(toSphere);
    const float h = 0.125f;
    Mesh light = mesh(emitter, Rgb(300.f));
    light.name = "small area light";
    quad(light, lc - h * f.s - h * f.t, lc + h * f.s - h * f.t, lc + h * f.s + h * f.t, lc - h * f.s + h * f.t,
         toSphere);
    sc.meshes.push_back(std::move(light));
    return finish("caustic.gltf", std::move(sc),
                  lookAt(Vec3(0.6f, 2.4f, 4.5f), Vec3(0.3f, 0.25f, 0.f), 40.f, 512, 384));
}

// --- glass-sphere-black ---
ClassroomScene glassSphereBlack() {
    Scene sc;
    sc.name = "glass-sphere-black";
    sc.description =
        "A glass sphere (r 0.6, IOR 1.5) on a checkered diffuse floor in front of a wall, under a small area light "
        "(0.5 x 0.5 at height 3.5). The scene of the lecture's light tracing quiz: compare light tracing (--algo lt) "
        "with path tracing and BPT.";
    sc.textures.push_back(checker(64, 8, Rgb(0.7f), Rgb(0.15f)));
    Material floorMat = diffuse("checkered floor", Rgb(1.f));
    floorMat.diffuseTexture = 0;
    const int floorM = addMaterial(sc, floorMat);
    const int wall = addMaterial(sc, diffuse("wall", Rgb(0.5f, 0.55f, 0.6f)));
    const int glassM = addMaterial(sc, glass("glass", 1.5f));
    const int emitter = addMaterial(sc, diffuse("light (emits only)", Rgb(0.f)));
    Mesh floor = mesh(floorM);
    quad(floor, Vec3(-4, 0, -3), Vec3(4, 0, -3), Vec3(4, 0, 5), Vec3(-4, 0, 5), Vec3(0, 1, 0));
    floor.uvs = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
    if (glm::dot(glm::cross(floor.positions[1] - floor.positions[0], floor.positions[2] - floor.positions[0]),
                 Vec3(0, 1, 0)) < 0.f)
        floor.uvs = {{0, 0}, {0, 1}, {1, 1}, {1, 0}};  // quad() swapped b and d
    Mesh back = mesh(wall);
    quad(back, Vec3(-4, 0, -3), Vec3(4, 0, -3), Vec3(4, 4, -3), Vec3(-4, 4, -3), Vec3(0, 0, 1));
    Mesh light = mesh(emitter, Rgb(40.f));
    light.name = "area light";
    quad(light, Vec3(-0.5f, 3.5f, -0.5f), Vec3(0.5f, 3.5f, -0.5f), Vec3(0.5f, 3.5f, 0.5f), Vec3(-0.5f, 3.5f, 0.5f),
         Vec3(0, -1, 0));
    for (Mesh* m : {&floor, &back, &light}) sc.meshes.push_back(std::move(*m));
    sc.spheres.push_back(sphere(Vec3(0.f, 0.6f, 0.f), 0.6f, glassM));
    return finish("glass-sphere-black.gltf", std::move(sc),
                  lookAt(Vec3(0.f, 1.6f, 4.f), Vec3(0.f, 0.5f, 0.f), 45.f, 512, 384));
}

// --- sds ---
ClassroomScene sds() {
    Scene sc;
    sc.name = "sds";
    sc.description =
        "Specular-diffuse-specular: a point light above a glass sphere (r 0.5, IOR 1.5) focuses a caustic onto a "
        "diffuse floor, and a mirror on the left wall shows that floor to the pinhole camera. The caustic seen "
        "directly (light, glass, glass, floor, eye) comes from light tracing and s>=2. Its reflection in the mirror "
        "(light, S, S, floor, mirror, eye) cannot be sampled by any (s,t): s=0 needs to hit the point light "
        "(a delta), t=0 to hit the pinhole (a delta), and every other technique would connect at a specular vertex "
        "(the glass or the mirror). The mirror shows the floor but no caustic under PT, LT and BPT; vertex merging "
        "(ppm, bpm, vcm) finds it; "
        "`pathlab scenes --techniques sds` lists L S S D S E among the path classes no technique can sample.";
    const int floorM = addMaterial(sc, diffuse("floor", Rgb(0.6f)));
    const int wall = addMaterial(sc, diffuse("back wall", Rgb(0.5f)));
    const int glassM = addMaterial(sc, glass("glass", 1.5f));
    const int mirrorM = addMaterial(sc, mirror("mirror"));
    Mesh floor = mesh(floorM), back = mesh(wall), mir = mesh(mirrorM);
    quad(floor, Vec3(-3, 0, -3), Vec3(3, 0, -3), Vec3(3, 0, 5), Vec3(-3, 0, 5), Vec3(0, 1, 0));
    quad(back, Vec3(-3, 0, -3), Vec3(3, 0, -3), Vec3(3, 4, -3), Vec3(-3, 4, -3), Vec3(0, 0, 1));
    quad(mir, Vec3(-1.6f, 0, -3), Vec3(-1.6f, 0, 2), Vec3(-1.6f, 2.5f, 2), Vec3(-1.6f, 2.5f, -3), Vec3(1, 0, 0));
    for (Mesh* m : {&floor, &back, &mir}) sc.meshes.push_back(std::move(*m));
    sc.spheres.push_back(sphere(Vec3(-0.3f, 1.3f, -0.6f), 0.5f, glassM));
    sc.lights.push_back(pointLight(Vec3(-0.3f, 3.f, -0.6f), Rgb(15.f)));
    return finish("sds.gltf", std::move(sc), lookAt(Vec3(1.6f, 2.2f, 4.f), Vec3(-0.8f, 0.4f, -0.6f), 50.f, 512, 384));
}

// --- furnace and point-over-plane: the built-in closed-form scenes at their defaults ---
ClassroomScene furnaceScene() {
    Scene sc = furnace(0.5f, 1.f, 1.f);
    sc.description =
        "White furnace: the camera at the centre of a closed diffuse sphere (r 1, albedo rho = 0.5) whose "
        "inside emits Le = 1 everywhere. Closed form: L = Le (1 - rho^K) / (1 - rho) for paths of up to "
        "K segments (K = 10: 1.998046875), Le rho^(k-1) for exactly k. Every technique with t >= 2 "
        "has zero variance in every pixel (cos_x cos_y / d^2 = 1/(4 R^2) inside a sphere): noise there "
        "is a pdf bug. Light tracing (t = 1) splats land on random pixels, so its pixels (and BPT's, "
        "which weights them in) are noisy. The built-in 'furnace' scene, as a file.";
    const CameraSpec cam = CameraSpec::of(sc.camera);
    return finish("furnace.gltf", std::move(sc), cam);
}

ClassroomScene pointOverPlaneScene() {
    Scene sc = pointOverPlane(10.f, 1.f, 0.5f);
    sc.description =
        "A point light of intensity I = 10 at height h = 1 over a diffuse plane of albedo rho = 0.5 (z up), "
        "seen from straight above. Closed form at distance x from the foot of the light: "
        "E = I h / (h^2 + x^2)^1.5 and L = rho E / pi (0.5 I / pi = 1.5915 under the light). Only k=2 "
        "carries light; s=0 is impossible (delta light) and t=0 (pinhole). The built-in "
        "'point-over-plane' scene, as a file.";
    const CameraSpec cam = CameraSpec::of(sc.camera);
    return finish("point-over-plane.gltf", std::move(sc), cam);
}

}  // namespace

std::vector<ClassroomScene> classroomScenes() {
    std::vector<ClassroomScene> out;
    out.push_back(cornell());
    for (int v = 0; v < 4; ++v) out.push_back(smallVcm(v));
    out.push_back(veachMis());
    out.push_back(veachBidir());
    out.push_back(caustic());
    out.push_back(glassSphereBlack());
    out.push_back(sds());
    out.push_back(furnaceScene());
    out.push_back(pointOverPlaneScene());
    return out;
}

}  // namespace pl::scenes
