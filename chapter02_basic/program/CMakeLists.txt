# The command-line program: options, the run, the scene file, the window loop.
add_library(cgfs_program STATIC app.cpp command_line.cpp entry.cpp file_watch.cpp live.cpp progress.cpp
  scene_file.cpp window_loop.cpp)
target_link_libraries(cgfs_program PUBLIC cgfs_diagrams PRIVATE cgfs_window)
target_compile_definitions(cgfs_program PRIVATE CGFS_VERSION="${PROJECT_VERSION}")
