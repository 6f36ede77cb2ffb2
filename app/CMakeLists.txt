# app/: the command line (and the GLFW + Dear ImGui window).
add_executable(pathlab main.cpp parse_values.cpp render_flags.cpp render_command.cpp inspect_command.cpp scenes_command.cpp
               reference_command.cpp converge_command.cpp stress_command.cpp pixel_command.cpp progress_line.cpp)
target_link_libraries(pathlab PRIVATE pathlab_scenes pathlab_analysis pathlab_io pathlab_renderer CLI11::CLI11 nlohmann_json::nlohmann_json)
set_target_properties(pathlab PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
# The GUI (`pathlab gui`, `pathlab screenshot`): app/gui_*.cpp and app/screenshot_*.cpp.
if(TARGET pathlab_viz)
  pkg_check_modules(GLFW REQUIRED IMPORTED_TARGET glfw3)
  pkg_check_modules(IMGUI REQUIRED IMPORTED_TARGET imgui)
  file(GLOB PATHLAB_GUI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/gui_*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/screenshot_*.cpp)
  target_sources(pathlab PRIVATE ${PATHLAB_GUI_SOURCES})
  target_link_libraries(pathlab PRIVATE pathlab_viz pathlab_session PkgConfig::GLFW PkgConfig::IMGUI ${CMAKE_DL_LIBS})
  target_compile_definitions(pathlab PRIVATE PATHLAB_HAVE_GUI=1)
endif()
# Tours (app/tour*.cpp): the model, its JSON, the built-in tours and the claims,
# headless, in a library the tests link too; the command and the export are in pathlab.
add_library(pathlab_tour STATIC tour.cpp tour_json.cpp tour_state.cpp tour_library.cpp tour_render.cpp tour_claims.cpp tour_curves.cpp)
target_link_libraries(pathlab_tour PUBLIC pathlab_scenes pathlab_analysis pathlab_io pathlab_renderer nlohmann_json::nlohmann_json)
target_sources(pathlab PRIVATE tour_command.cpp tour_handout.cpp)
target_link_libraries(pathlab PRIVATE pathlab_tour)
if(NOT TARGET pathlab_viz)
  target_sources(pathlab PRIVATE tour_export_render.cpp)  # with the GUI: screenshot_tour.cpp
endif()
# libFuzzer target for the tour reader (scripts/fuzz.sh): the reader's sources instrumented.
if(PATHLAB_FUZZ)
  add_executable(fuzz_tour_parser fuzz_tour_parser.cpp tour.cpp tour_json.cpp tour_state.cpp)
  target_compile_options(fuzz_tour_parser PRIVATE -fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer -g)
  target_link_libraries(fuzz_tour_parser PRIVATE pathlab_renderer nlohmann_json::nlohmann_json -fsanitize=fuzzer,address,undefined)
endif()
# libFuzzer target for the GUI's state-file parser (scripts/fuzz.sh; clang only).
if(PATHLAB_FUZZ AND TARGET pathlab_viz)
  add_executable(fuzz_gui_state fuzz_gui_state.cpp gui_state.cpp)
  target_compile_options(fuzz_gui_state PRIVATE -fsanitize=fuzzer,address,undefined -fno-omit-frame-pointer -g)
  target_link_libraries(fuzz_gui_state PRIVATE pathlab_viz nlohmann_json::nlohmann_json -fsanitize=fuzzer,address,undefined)
endif()
