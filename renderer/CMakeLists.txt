# renderer/: the CPU light-transport library. No OpenGL, no windows.
add_library(pathlab_renderer STATIC
  bsdf.cpp vertex_lobe.cpp camera.cpp film.cpp splat_tiles.cpp
  light.cpp light_triangle.cpp light_sphere.cpp light_point.cpp light_directional.cpp light_environment.cpp
  mis.cpp path_class.cpp path_expression.cpp render_settings.cpp bpt.cpp bpt_techniques.cpp connection_roulette.cpp path_densities.cpp path_recorder.cpp random_walk.cpp
  progressive_renderer.cpp scene.cpp shadow_batch.cpp srgb.cpp technique.cpp zeroed_buffer.cpp huge_page_allocator.cpp
  light_start.cpp light_subpath.cpp light_vertex_store.cpp mis_vcm.cpp vertex_merging.cpp sample_replay.cpp)
target_include_directories(pathlab_renderer PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(pathlab_renderer PUBLIC glm::glm embree TBB::tbb PRIVATE nanoflann::nanoflann)
target_compile_definitions(pathlab_renderer PUBLIC GLM_FORCE_XYZW_ONLY)
# The per-sample loop lives here: -O3 (images are the same bits as at -O2, the
# image-hash tests check it); -fno-math-errno: sqrt and the other maths
# functions need not set errno (nothing here reads it), so sqrt is one
# instruction with no call behind it, the same values. GCC 12 at -O3 warns
# falsely inside std::string's operator+ (GCC bug 105329).
if(PATHLAB_OPTIMISED)  # CMakeLists.txt
  target_compile_options(pathlab_renderer PRIVATE -O3 -fno-math-errno)
  if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
    target_compile_options(pathlab_renderer PRIVATE -Wno-restrict)
  endif()
  # GCC clears a new path vertex, hit or technique sample (a few hundred bytes of
  # fixed size) with `rep stos`, whose start-up costs more than the clearing on
  # today's x86 cores: 16-byte stores in a loop up to 512 bytes, memset() above.
  # Only how zeros are stored changes: the same image bits (test_image_hashes).
  set(codegen "")
  if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_SYSTEM_PROCESSOR MATCHES "x86_64|AMD64")
    set(codegen -mmemset-strategy=vector_loop:512:noalign,libcall:-1:noalign)
  endif()
  list(APPEND codegen ${PATHLAB_X86_64_V3_FLAGS})  # cmake/x86_64_v3.cmake: the same bits
  target_compile_options(pathlab_renderer PRIVATE ${codegen})
  if(PATHLAB_LTO)  # CMakeLists.txt: the code is generated at the link, with the same options
    target_compile_options(pathlab_renderer PRIVATE -flto=auto)
    target_link_options(pathlab_renderer INTERFACE -flto=auto ${codegen})
  endif()
endif()
# Profile-guided optimisation (GCC; scripts/build.sh): "generate" instruments the
# library, a training render writes its branch and call counts to
# PATHLAB_PROFILE_DIR, "use" compiles it again with them. The counts change only
# code layout, inlining and unrolling, not the arithmetic: the same image bits
# (tests/test_image_hashes). -fprofile-prefix-path names the files relative to
# the build directory, so the two builds can live in different directories;
# -fprofile-partial-training: what the training did not run is compiled as without profile.
if(NOT PATHLAB_PROFILE_MODE STREQUAL "off" AND PATHLAB_OPTIMISED)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "GNU" OR PATHLAB_PROFILE_DIR STREQUAL "")
    message(FATAL_ERROR "PATHLAB_PROFILE=${PATHLAB_PROFILE} needs GCC and PATHLAB_PROFILE_DIR")
  endif()
  # GCC names the files after the object's real path (no symbolic links): strip the real build directory.
  file(REAL_PATH "${CMAKE_BINARY_DIR}" real_binary_dir)
  set(profile_paths -fprofile-dir=${PATHLAB_PROFILE_DIR} -fprofile-prefix-path=${real_binary_dir})
  if(PATHLAB_PROFILE_MODE STREQUAL "generate")
    target_compile_options(pathlab_renderer PRIVATE -fprofile-generate -fprofile-update=prefer-atomic ${profile_paths})
    target_link_options(pathlab_renderer INTERFACE -fprofile-generate)
  elseif(PATHLAB_PROFILE_MODE STREQUAL "use")
    if(NOT EXISTS "${PATHLAB_PROFILE_PREFIX}bpt.cpp.gcda")
      message(FATAL_ERROR "PATHLAB_PROFILE=use: no profile in ${PATHLAB_PROFILE_DIR} (scripts/build.sh trains one)")
    endif()
    # A source changed since the training: that file is compiled without profile (a warning, not an error);
    # files the training program does not link (vertex_lobe.cpp, the GUI's) have no profile: no warning.
    target_compile_options(pathlab_renderer PRIVATE -fprofile-use -fprofile-partial-training
                           -Wno-error=coverage-mismatch -Wno-missing-profile ${profile_paths})
    # Each object is compiled again when its profile changes (scripts/profile_training.sh
    # keeps the time of a file whose counts did not).
    get_target_property(renderer_sources pathlab_renderer SOURCES)
    foreach(src IN LISTS renderer_sources)
      set(gcda "${PATHLAB_PROFILE_PREFIX}${src}.gcda")
      if(EXISTS "${gcda}")
        set_property(SOURCE ${src} APPEND PROPERTY OBJECT_DEPENDS "${gcda}")
      endif()
    endforeach()
  else()
    message(FATAL_ERROR "PATHLAB_PROFILE must be off, generate or use, not '${PATHLAB_PROFILE}'")
  endif()
endif()
