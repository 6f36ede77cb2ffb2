# Installing and packaging. `cmake --install build --prefix P` puts
#   P/bin/pathlab                   the program (GUI included when built)
#   P/share/pathlab/assets/         the classroom and stress scenes (all of assets/)
#   P/share/doc/pathlab/            README.md and docs/
# and an installed pathlab finds P/share/pathlab/assets relative to itself
# (scenes/asset_dir.cpp). `cpack -G DEB` (in the build directory) packages
# the same tree as a .deb; its Depends line comes from dpkg-shlibdeps: the
# Debian packages that ship the shared libraries pathlab is linked with.
include(GNUInstallDirs)
install(TARGETS pathlab RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY ${CMAKE_SOURCE_DIR}/assets/ DESTINATION ${CMAKE_INSTALL_DATADIR}/pathlab/assets)
install(FILES ${CMAKE_SOURCE_DIR}/README.md DESTINATION ${CMAKE_INSTALL_DATADIR}/doc/pathlab)
install(DIRECTORY ${CMAKE_SOURCE_DIR}/docs/ DESTINATION ${CMAKE_INSTALL_DATADIR}/doc/pathlab/docs)

set(CPACK_PACKAGE_NAME pathlab)
set(CPACK_PACKAGE_VERSION 0.1.0)
set(CPACK_PACKAGE_CONTACT "PathLab maintainers <pathlab@localhost>")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "teaching renderer for the path integral and bidirectional path tracing")
set(CPACK_GENERATOR DEB)
if(PATHLAB_X86_64_V3_FLAGS)  # cmake/x86_64_v3.cmake: the package says so itself
  string(APPEND CPACK_PACKAGE_DESCRIPTION_SUMMARY " (built for x86-64-v3 CPUs: AVX2, FMA, BMI2)")
  message(STATUS "a package of this build runs on x86-64-v3 CPUs only (PATHLAB_X86_64_V3=OFF: on any x86-64)")
endif()
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_SECTION graphics)
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
# Loaded at run time (dlopen), so dpkg-shlibdeps cannot see them: libepoxy opens
# libGL / libEGL for the window and the headless panels; the OSMesa fallback
# (viz/headless_osmesa.cpp) and Mesa's software drivers serve machines without a GPU.
set(CPACK_DEBIAN_PACKAGE_DEPENDS "libgl1, libegl1")
set(CPACK_DEBIAN_PACKAGE_RECOMMENDS "libosmesa6, libgl1-mesa-dri")
include(CPack)
