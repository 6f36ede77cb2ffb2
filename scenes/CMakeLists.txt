# scenes/: built-in classroom scenes and scene files -> renderer scenes.
option(PATHLAB_FUZZ "Build the libFuzzer target for the glTF loader (clang only)" OFF)
set(PATHLAB_SCENES_SOURCES
  builtin_scenes.cpp scene_library.cpp asset_dir.cpp camera_check.cpp procedural_mesh.cpp
  gltf_loader.cpp gltf_scene.cpp gltf_primitive.cpp gltf_accessor.cpp gltf_material.cpp gltf_texture.cpp
  gltf_extras.cpp gltf_writer.cpp scene_builder.cpp default_light.cpp classroom_scenes.cpp stress_scenes.cpp)
if(PATHLAB_FUZZ)
  # libFuzzer: instrument everything the loader runs, tinygltf included
  # (compiled from Debian's header instead of linking libtinygltf.so).
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer -g)
  add_library(pathlab_scenes STATIC ${PATHLAB_SCENES_SOURCES} gltf_tinygltf_impl.cpp)
else()
  add_library(pathlab_scenes STATIC ${PATHLAB_SCENES_SOURCES})
  target_link_libraries(pathlab_scenes PUBLIC TinyGLTF::TinyGLTF)
endif()
target_link_libraries(pathlab_scenes PUBLIC pathlab_renderer PRIVATE PkgConfig::STB nlohmann_json::nlohmann_json)
# An installed pathlab finds assets/ relative to itself: BINDIR/../share/pathlab/assets.
include(GNUInstallDirs)
file(RELATIVE_PATH PATHLAB_INSTALLED_ASSETS "/p/${CMAKE_INSTALL_BINDIR}" "/p/${CMAKE_INSTALL_DATADIR}/pathlab/assets")
target_compile_definitions(pathlab_scenes PRIVATE PATHLAB_ASSETS_DIR="${CMAKE_SOURCE_DIR}/assets"
                                                  PATHLAB_INSTALLED_ASSETS="${PATHLAB_INSTALLED_ASSETS}")

# Writes assets/scenes/*.gltf (the classroom scene set): pathlab_make_scenes DIR
add_executable(pathlab_make_scenes make_classroom_scenes.cpp)
target_link_libraries(pathlab_make_scenes PRIVATE pathlab_scenes)

# Writes assets/scenes/stress/*.gltf (the stress scene set): pathlab_make_stress_scenes DIR
add_executable(pathlab_make_stress_scenes make_stress_scenes.cpp)
target_link_libraries(pathlab_make_stress_scenes PRIVATE pathlab_scenes)

if(PATHLAB_FUZZ)
  add_executable(fuzz_gltf_loader fuzz_gltf_loader.cpp)
  target_link_libraries(fuzz_gltf_loader PRIVATE pathlab_scenes -fsanitize=fuzzer,address,undefined)
endif()
