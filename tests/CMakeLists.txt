# Every tests/test_*.cpp is its own GoogleTest binary; tests/test_viz_*.cpp
# also link viz/ (headless OpenGL). Keep each binary small and optimised.
find_package(GTest REQUIRED)
include(GoogleTest)
file(GLOB PATHLAB_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.cpp)
foreach(src ${PATHLAB_TEST_SOURCES})
  get_filename_component(name ${src} NAME_WE)
  if(name MATCHES "^test_viz_" AND NOT TARGET pathlab_viz)
    continue()
  endif()
  if(name MATCHES "^test_bench_" AND NOT PATHLAB_BENCH)
    continue()
  endif()
  add_executable(${name} ${src})
  target_link_libraries(${name} PRIVATE pathlab_scenes pathlab_session pathlab_analysis pathlab_io pathlab_renderer nlohmann_json::nlohmann_json GTest::gtest GTest::gtest_main)
  if(name MATCHES "^test_viz_")
    target_link_libraries(${name} PRIVATE pathlab_viz)
  endif()
  if(name MATCHES "^test_bench_")
    target_link_libraries(${name} PRIVATE pathlab_bench)  # bench/, added after tests/
  endif()
  if(name MATCHES "^test_tour")
    target_link_libraries(${name} PRIVATE pathlab_tour PkgConfig::STB)
  endif()
  target_compile_definitions(${name} PRIVATE PATHLAB_SOURCE_DIR="${CMAKE_SOURCE_DIR}" PATHLAB_BINARY_DIR="${CMAKE_BINARY_DIR}")
  # One precompiled header for all test binaries (GoogleTest and the headers
  # most tests include), made by the first of them: the build parses it once.
  if(NOT PATHLAB_TEST_PCH_OWNER)
    set(PATHLAB_TEST_PCH_OWNER ${name})
    target_precompile_headers(${name} PRIVATE <gtest/gtest.h> <cmath> <filesystem> <fstream> <sstream> <map> <set>
                              <string> <vector> <functional> <algorithm> <memory>
                              "${CMAKE_SOURCE_DIR}/renderer/progressive_renderer.h"
                              "${CMAKE_SOURCE_DIR}/scenes/scene_library.h")
  else()
    target_precompile_headers(${name} REUSE_FROM ${PATHLAB_TEST_PCH_OWNER})
  endif()
  # GCC 12 takes std::string's inlined copies in the precompiled header for
  # out-of-bounds writes and overflows (false positives it does not report in system headers).
  target_compile_options(${name} PRIVATE $<$<CXX_COMPILER_ID:GNU>:-Wno-array-bounds> $<$<CXX_COMPILER_ID:GNU>:-Wno-stringop-overflow>)
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 900 LABELS ${name})
endforeach()
# The render-view tests once more on the OSMesa fallback (viz/headless_osmesa.cpp),
# and `--panel window` refused there in one line (Dear ImGui's GL loader needs GLX/EGL).
if(TARGET test_viz_render_view)
  add_test(NAME test_viz_render_view_osmesa COMMAND test_viz_render_view)
  set_tests_properties(test_viz_render_view_osmesa PROPERTIES ENVIRONMENT PATHLAB_GL=osmesa TIMEOUT 900 LABELS test_viz_render_view)
  add_test(NAME screenshot_window_osmesa COMMAND bash -c
    "out=$(\"$0\" screenshot --scene cornell-smallvcm --panel window --out \"$1\" 2>&1); rc=$?; echo \"$out\"; [ $rc -eq 2 ] && [ \"$(echo \"$out\" | wc -l)\" -eq 1 ] && echo \"$out\" | grep -q 'cannot draw in an OSMesa context'"
    $<TARGET_FILE:pathlab> ${CMAKE_CURRENT_BINARY_DIR}/screenshot-window-osmesa.png)
  set_tests_properties(screenshot_window_osmesa PROPERTIES ENVIRONMENT PATHLAB_GL=osmesa TIMEOUT 120)
endif()
# Command-line behaviour (exit codes, one-line errors) is tested by a script.
add_test(NAME cli_errors COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli_errors.sh $<TARGET_FILE:pathlab>)
# `pathlab pixel`: its total is the rendered pixel; replays; bad input.
# pathlab-bench's bad input: one line, non-zero exit (tests/bench_cli.sh).
if(PATHLAB_BENCH)
  add_test(NAME bench_cli COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/bench_cli.sh $<TARGET_FILE:pathlab-bench>)
endif()
add_test(NAME pixel_cli COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/pixel_cli.sh $<TARGET_FILE:pathlab>)
set_tests_properties(pixel_cli PROPERTIES TIMEOUT 600)
# A profile-guided build (scripts/build.sh) found its training profile: one file per
# renderer source the training program links, named as build/ looks for them (a wrong
# path would silently build without).
if(PATHLAB_PROFILE_MODE STREQUAL "use")
  add_test(NAME profile_found COMMAND bash -c
    "n=$(find '${PATHLAB_PROFILE_DIR}' -path '${PATHLAB_PROFILE_PREFIX}*.gcda' | wc -l); echo \"$n profiles\"; [ $n -ge 20 ] && [ -f '${PATHLAB_PROFILE_PREFIX}bpt_techniques.cpp.gcda' ]")
endif()
# The stress suite (assets/scenes/stress) in its short mode: exit 1 when a case fails.
add_test(NAME stress COMMAND $<TARGET_FILE:pathlab> stress)
set_tests_properties(stress PROPERTIES TIMEOUT 600)
# The GUI window under Xvfb and the GUI's command line (tests/gui_window.sh).
if(TARGET pathlab_viz)
  add_executable(gui_png_check gui_png_check.cpp)
  target_link_libraries(gui_png_check PRIVATE PkgConfig::STB)
  add_test(NAME gui_window COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/gui_window.sh $<TARGET_FILE:pathlab> $<TARGET_FILE:gui_png_check>)
  set_tests_properties(gui_window PROPERTIES TIMEOUT 900)
  # The window under simulated input (xdotool): incremental drawing = full redraw.
  add_test(NAME gui_interaction COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/gui_interaction.sh $<TARGET_FILE:pathlab>)
  set_tests_properties(gui_interaction PROPERTIES TIMEOUT 600 RUN_SERIAL TRUE)
  # The Pixel window's "go to brightest" shows the sample `pathlab pixel` lists.
  add_test(NAME pixel_gui COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/pixel_gui.sh $<TARGET_FILE:pathlab>)
  set_tests_properties(pixel_gui PROPERTIES TIMEOUT 600)
  # Scripted actions (pathlab gui --actions): bad files, a demo script, its report.
  add_test(NAME gui_actions COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/gui_actions.sh $<TARGET_FILE:pathlab> $<TARGET_FILE:gui_png_check>)
  set_tests_properties(gui_actions PROPERTIES TIMEOUT 600)
  # 1000 random actions: no crash, no deadlock, bounded memory (tests/gui_soak.sh).
  add_test(NAME gui_soak COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/gui_soak.sh $<TARGET_FILE:pathlab>)
  set_tests_properties(gui_soak PROPERTIES TIMEOUT 600 RUN_SERIAL TRUE)
  # Presentation mode stepped with Page Down / Page Up, layout fitting, a setting changed while paused.
  add_test(NAME gui_tour COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/gui_tour.sh $<TARGET_FILE:pathlab> $<TARGET_FILE:gui_png_check>)
  set_tests_properties(gui_tour PROPERTIES TIMEOUT 900 RUN_SERIAL TRUE)
endif()
# The tree is formatted as .clang-format says, and no function in renderer/
# is longer than 100 lines.
add_test(NAME format COMMAND bash ${CMAKE_SOURCE_DIR}/scripts/check_format.sh)
add_test(NAME function_length COMMAND python3 ${CMAKE_SOURCE_DIR}/scripts/check_function_length.py ${CMAKE_SOURCE_DIR}/renderer 100)
# Every claim of every built-in tour (assets/tours), at the tours' small check sizes: exit 1 when one fails.
add_test(NAME tour_check COMMAND $<TARGET_FILE:pathlab> tour --check)
set_tests_properties(tour_check PROPERTIES TIMEOUT 600)
# Installing into a temporary prefix and rendering from there; the .deb and its Depends.
add_test(NAME install_prefix COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/install_prefix.sh ${CMAKE_BINARY_DIR} ${CMAKE_SOURCE_DIR})
set_tests_properties(install_prefix PROPERTIES TIMEOUT 300)
add_test(NAME package_deb COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/package_deb.sh ${CMAKE_BINARY_DIR} $<TARGET_FILE:pathlab>)
set_tests_properties(package_deb PROPERTIES TIMEOUT 600)
# The user models (tests/user_models) are what make_user_models.py writes.
add_test(NAME user_models_up_to_date COMMAND bash -c
  "d=$(mktemp -d) && python3 \"$0/make_user_models.py\" \"$d\" >/dev/null && for f in \"$0\"/*.gltf; do cmp \"$f\" \"$d/$(basename \"$f\")\" || exit 1; done; [ $(ls \"$d\" | wc -l) -eq $(ls \"$0\"/*.gltf | wc -l) ]; rc=$?; rm -rf \"$d\"; exit $rc"
  ${CMAKE_CURRENT_SOURCE_DIR}/user_models)
# Progress lines on a terminal only (tests/progress_tty.sh, through script(1)).
add_test(NAME progress_tty COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/progress_tty.sh $<TARGET_FILE:pathlab>)
set_tests_properties(progress_tty PROPERTIES TIMEOUT 600)
