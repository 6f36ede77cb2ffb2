# analysis/: measuring renders: error metrics and curves against a reference,
# closed-form references and reference files, convergence runs, and the
# stress suite's audit of every sample.
add_library(pathlab_analysis STATIC
  error_metrics.cpp error_curve.cpp analytic_reference.cpp convergence.cpp reference_file.cpp sample_audit.cpp
  pixel_samples.cpp pixel_statistics.cpp pixel_histogram.cpp technique_breakdown.cpp pixel_study.cpp)
target_link_libraries(pathlab_analysis PUBLIC pathlab_renderer TBB::tbb nlohmann_json::nlohmann_json PRIVATE pathlab_io)
