# scenes/: built-in classroom scenes and scene files -> renderer scenes.
add_library(pathlab_scenes STATIC builtin_scenes.cpp scene_library.cpp gltf_loader.cpp)
target_link_libraries(pathlab_scenes PUBLIC pathlab_renderer PRIVATE TinyGLTF::TinyGLTF)
