# bench/: figures printed by commands (never timed unit tests).
add_executable(pathlab-bench bench_smallvcm.cpp pathlab_run.cpp bare_ray_loop.cpp ray_pool.cpp smallvcm_run.cpp
                             equal_time.cpp)
target_link_libraries(pathlab-bench PRIVATE pathlab_scenes pathlab_analysis pathlab_io pathlab_renderer CLI11::CLI11)
set_target_properties(pathlab-bench PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
