// pathlab_make_scenes DIR: writes the classroom scene set (classroom_scenes.cpp)
// as glTF files into DIR (the repository's assets/scenes).
#include <cstdio>
#include <exception>
#include "classroom_scenes.h"

int main(int argc, char** argv) {
    if (argc != 2) {
        std::fprintf(stderr, "usage: pathlab_make_scenes DIR\n");
        return 2;
    }
    try {
        for (const auto& c : pl::scenes::classroomScenes()) {
            const std::string path = std::string(argv[1]) + "/" + c.file;
            pl::scenes::writeGltf(c.scene, path, c.camera);
            std::printf("%s\n", path.c_str());
        }
    } catch (const std::exception& e) {
        std::fprintf(stderr, "pathlab_make_scenes: %s\n", e.what());
        return 2;
    }
    return 0;
}
