cmake_minimum_required(VERSION 3.20)
project(PathLab LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()

option(PATHLAB_SANITIZE "Build with ASan + UBSan" OFF)
option(PATHLAB_TSAN "Build with ThreadSanitizer (scripts/test.sh: the render session and the GUI's)" OFF)
option(PATHLAB_GUI "Build the GLFW + Dear ImGui application and viz/" ON)
option(PATHLAB_TESTS "Build the tests" ON)
option(PATHLAB_BENCH "Build the benchmarks" ON)
set(PATHLAB_PROFILE "off" CACHE STRING "Profile-guided optimisation of renderer/ (GCC): off | generate | use (scripts/build.sh)")
set_property(CACHE PATHLAB_PROFILE PROPERTY STRINGS off generate use)
set(PATHLAB_PROFILE_DIR "" CACHE PATH "PATHLAB_PROFILE: where the training run's .gcda files are written and read")
string(TOLOWER "${PATHLAB_PROFILE}" PATHLAB_PROFILE_MODE)
# GCC names a profile file after its object's path below the build directory (renderer/CMakeLists.txt).
set(PATHLAB_PROFILE_PREFIX "${PATHLAB_PROFILE_DIR}/renderer#CMakeFiles#pathlab_renderer.dir#")

add_compile_options(-Wall -Wextra -Wno-unused-parameter)
if(CMAKE_BUILD_TYPE STREQUAL "Release")
  add_compile_options(-O2)
endif()
if(PATHLAB_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer -O1 -g)
  add_link_options(-fsanitize=address,undefined)
endif()
if(PATHLAB_TSAN)
  add_compile_options(-fsanitize=thread -fno-omit-frame-pointer -O1 -g)
  add_link_options(-fsanitize=thread)
endif()

find_package(embree 3 REQUIRED)
find_package(TBB REQUIRED)
find_package(glm REQUIRED)
find_package(nanoflann REQUIRED)
find_package(TinyGLTF REQUIRED)
find_package(tinyexr REQUIRED)
find_package(CLI11 REQUIRED)
find_package(nlohmann_json REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(STB REQUIRED IMPORTED_TARGET stb)

# Link-time optimisation of renderer/ into the two programs that render for
# people (GCC, Release): pathlab and pathlab-bench inline across the renderer's
# files (the shadow rays into the connections, the BSDFs into the walk). The
# same arithmetic, so the same image bits (x86-64's baseline has no FMA to
# contract into; test_cli_end_to_end compares the program's images with the
# library's bit for bit). The renderer's objects are fat (ordinary code too):
# the tests link that, without a link-time optimisation each.
set(PATHLAB_LTO OFF)
if(CMAKE_BUILD_TYPE STREQUAL "Release" AND CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND NOT PATHLAB_SANITIZE
   AND NOT PATHLAB_TSAN AND NOT PATHLAB_PROFILE_MODE STREQUAL "generate")
  set(PATHLAB_LTO ON)
  set(CMAKE_AR "${CMAKE_CXX_COMPILER_AR}")  # gcc-ar: an archive index that sees the fat objects
  set(CMAKE_RANLIB "${CMAKE_CXX_COMPILER_RANLIB}")
endif()
function(pathlab_link_renderer_optimised target)
  if(PATHLAB_LTO)
    get_target_property(codegen pathlab_renderer PATHLAB_CODEGEN_OPTIONS)
    target_link_options(${target} PRIVATE -flto=auto ${codegen})
  endif()
endfunction()

add_subdirectory(renderer)
add_subdirectory(io)
add_subdirectory(analysis)
add_subdirectory(scenes)
add_subdirectory(session)
if(PATHLAB_GUI)
  add_subdirectory(viz)
endif()
add_subdirectory(app)
if(PATHLAB_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(PATHLAB_BENCH)
  add_subdirectory(bench)
endif()
include(cmake/install.cmake)
