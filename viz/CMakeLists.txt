# viz/: OpenGL 3.3 core drawing into framebuffers (never a window).
# Every viz/*.cpp is part of the library.
pkg_check_modules(EPOXY REQUIRED IMPORTED_TARGET epoxy)
pkg_check_modules(EGL REQUIRED IMPORTED_TARGET egl)
file(GLOB PATHLAB_VIZ_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
if(NOT PATHLAB_VIZ_SOURCES)
  return()
endif()
add_library(pathlab_viz STATIC ${PATHLAB_VIZ_SOURCES})
target_link_libraries(pathlab_viz PUBLIC pathlab_renderer PkgConfig::EPOXY PkgConfig::EGL PRIVATE PkgConfig::STB)
