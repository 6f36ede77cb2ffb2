# app/: the command line (and the GLFW + Dear ImGui window).
add_executable(pathlab main.cpp parse_values.cpp render_flags.cpp render_command.cpp inspect_command.cpp scenes_command.cpp
               reference_command.cpp converge_command.cpp stress_command.cpp)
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
# libFuzzer target for the GUI's state-file parser (scripts/fuzz.sh; clang only).
if(PATHLAB_FUZZ AND TARGET pathlab_viz)
  add_executable(fuzz_gui_state fuzz_gui_state.cpp gui_state.cpp)
  target_compile_options(fuzz_gui_state PRIVATE -fsanitize=fuzzer,address,undefined -fno-omit-frame-pointer -g)
  target_link_libraries(fuzz_gui_state PRIVATE pathlab_viz nlohmann_json::nlohmann_json -fsanitize=fuzzer,address,undefined)
endif()
