# app/: the command line (and the GLFW + Dear ImGui window).
add_executable(pathlab main.cpp render_command.cpp)
target_link_libraries(pathlab PRIVATE pathlab_scenes pathlab_renderer CLI11::CLI11)
set_target_properties(pathlab PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
