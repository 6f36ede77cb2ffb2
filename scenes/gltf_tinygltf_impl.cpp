// Fuzz builds only (PATHLAB_FUZZ): tinygltf compiled from Debian's header
// with the fuzzer's instrumentation, instead of linking libtinygltf.so.
#define TINYGLTF_IMPLEMENTATION
#define STB_IMAGE_IMPLEMENTATION
#define STB_IMAGE_WRITE_IMPLEMENTATION
#include <tiny_gltf.h>
