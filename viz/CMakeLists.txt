# viz/: OpenGL 3.3 core drawing into framebuffers (never a window).
# Every viz/*.cpp is part of the library. GL entry points come from libepoxy,
# which resolves them for GLX (the GLFW window) and EGL (headless) contexts.
# OSMesa is not used: libepoxy cannot resolve functions in an OSMesa context
# ("Couldn't find current GLX or EGL context"); headless_context.cpp falls
# back from EGL surfaceless to an EGL device and the default EGL display.
pkg_check_modules(EPOXY REQUIRED IMPORTED_TARGET epoxy)
pkg_check_modules(EGL REQUIRED IMPORTED_TARGET egl)
file(GLOB PATHLAB_VIZ_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(pathlab_viz STATIC ${PATHLAB_VIZ_SOURCES})
target_link_libraries(pathlab_viz PUBLIC pathlab_renderer PkgConfig::EPOXY PkgConfig::EGL PRIVATE PkgConfig::STB)
