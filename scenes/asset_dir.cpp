// Finding assets/ (the classroom scenes) from wherever pathlab runs: an
// installed pathlab (PREFIX/bin/pathlab) reads PREFIX/share/pathlab/assets,
// a build tree's (build/pathlab) the source tree's assets/.
#include <cstdlib>
#include <filesystem>
#include "scene_library.h"

namespace pl::scenes {

namespace fs = std::filesystem;

std::string assetsDir() {
    std::error_code ec;
    if (const char* env = std::getenv("PATHLAB_ASSETS"); env && *env && fs::is_directory(env, ec)) return env;
    // PREFIX/bin/pathlab -> PREFIX/share/pathlab/assets; build/pathlab -> build/../assets
    const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
    if (!ec) {
        const fs::path bin = exe.parent_path();
        for (const fs::path& p :
             {(bin / PATHLAB_INSTALLED_ASSETS).lexically_normal(), bin.parent_path() / "assets", bin / "assets"})
            if (fs::is_directory(p / "scenes", ec)) return p.string();
    }
#ifdef PATHLAB_ASSETS_DIR
    if (fs::is_directory(PATHLAB_ASSETS_DIR, ec)) return PATHLAB_ASSETS_DIR;
#endif
    return "";
}

std::string classroomScenePath(const std::string& name) {
    if (name.empty() || name.find('/') != std::string::npos) return "";
    const std::string dir = assetsDir();
    if (dir.empty()) return "";
    std::error_code ec;
    for (const char* ext : {"", ".gltf", ".glb"}) {
        const fs::path p = fs::path(dir) / "scenes" / (name + ext);
        if (fs::is_regular_file(p, ec) && (p.extension() == ".gltf" || p.extension() == ".glb")) return p.string();
    }
    return "";
}

}  // namespace pl::scenes
