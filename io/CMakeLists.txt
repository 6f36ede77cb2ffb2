# io/: files a render writes and reads: images (.exr, .pfm, .hdr, .png) and
# the technique images, statistics and path records of a render.
add_library(pathlab_io STATIC image_file.cpp rgbe_file.cpp render_output.cpp)
target_link_libraries(pathlab_io PUBLIC pathlab_renderer nlohmann_json::nlohmann_json PRIVATE tinyexr::tinyexr PkgConfig::STB)
