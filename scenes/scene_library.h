// The scenes a user can name: built-in scenes defined in code, the classroom
// scene set (glTF files in assets/scenes/), and any glTF 2.0 file. Each says
// what it teaches.
#pragma once
#include <string>
#include <vector>
#include "renderer/scene.h"

namespace pl::scenes {

struct SceneEntry {
    std::string name;
    std::string summary;  // built-in: one line; classroom: the file's one-paragraph description
    std::string file;     // classroom scenes: the glTF file; empty for built-in scenes
};

// Built-in scenes, then the classroom glTF scenes found in assetsDir()/scenes
// (a file whose name a built-in scene already has is listed as NAME.gltf).
std::vector<SceneEntry> builtinScenes();

struct LoadOptions {
    int width = 0, height = 0;  // <= 0: the scene's own resolution
    std::string camera;         // glTF: the camera (or camera node) to render from; empty = the first
    // Problems the render survives, one line each ("FILE: problem"). Null:
    // printed to stderr as "pathlab: warning: ...".
    std::vector<std::string>* warnings = nullptr;
    // A glTF scene that emits no light renders under the default light (a
    // warning says so); false: such a scene is refused ("the scene has no light").
    bool defaultLight = true;
};

// A built-in name (optionally with parameters, "furnace:albedo=0.8,emission=2"),
// a classroom scene name ("cornell", "veach-mis": assetsDir()/scenes/NAME.gltf),
// or a .gltf/.glb file (looked up in assetsDir()/scenes too when it is a bare
// file name that does not exist here). The scene is committed, and its camera
// checked (a warning when it sits inside geometry).
// Throws std::runtime_error with a one-line message naming the scene or file.
Scene loadScene(const std::string& spec, const LoadOptions& options);
Scene loadScene(const std::string& nameOrFile, int width = 0, int height = 0);

// Where the classroom scenes live (asset_dir.cpp): $PATHLAB_ASSETS, else
// ../share/pathlab/assets next to the executable (an installed pathlab), else
// ../assets (build/pathlab -> assets/), else the source tree's assets/ that
// CMake compiled in. Empty when none exists.
std::string assetsDir();
// assetsDir()/scenes/NAME.gltf (or .glb) when it exists, else "".
std::string classroomScenePath(const std::string& name);

// The default light (default_light.cpp): a constant white environment of
// radiance kDefaultLightRadiance, for glTF scenes that bring no light.
inline constexpr float kDefaultLightRadiance = 1.f;
// Before commit(): does anything in the scene emit (a light, emissive geometry)?
bool emitsLight(const Scene& scene);
// Adds the default light; returns the warning that names it.
std::string addDefaultLight(Scene& scene);

// A warning when the camera sits inside geometry (camera_check.cpp): every
// probe ray from it hits a surface and most hit one from behind. "" when fine.
std::string cameraInsideWarning(const Scene& committed);

// Built-in scenes (builtin_scenes.cpp).
Scene cornellSmallVcm(bool glossyFloor, bool largeMirrorSphere);
Scene furnace(float albedo, float emission, float radius, float lensRadius = 0.f);
Scene pointOverPlane(float intensity, float height, float albedo);

}  // namespace pl::scenes
