# session/: the GUI's render session (a background render loop, its commands
# and snapshots) and the thread priority that keeps it behind the UI.
add_library(pathlab_session STATIC render_session.cpp background_priority.cpp pixel_study_job.cpp light_vertex_view.cpp)
target_link_libraries(pathlab_session PUBLIC pathlab_analysis pathlab_renderer TBB::tbb)
