# bench/: figures printed by commands (never timed unit tests).
# pathlab_bench: the pieces tests/test_bench_*.cpp check (ray counts, replay).
add_library(pathlab_bench STATIC pathlab_run.cpp bare_ray_loop.cpp random_ray_loop.cpp ray_pool.cpp smallvcm_run.cpp equal_time.cpp cpu_affinity.cpp)
target_link_libraries(pathlab_bench PUBLIC pathlab_scenes pathlab_analysis pathlab_io pathlab_renderer)
target_include_directories(pathlab_bench PUBLIC ${CMAKE_SOURCE_DIR})
add_executable(pathlab-bench bench_smallvcm.cpp)
target_link_libraries(pathlab-bench PRIVATE pathlab_bench CLI11::CLI11)
set_target_properties(pathlab-bench PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
