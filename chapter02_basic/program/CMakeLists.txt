# The command-line program: options, the run, the scene file, the window loop.
add_library(cgfs_program STATIC app.cpp command_line.cpp entry.cpp file_watch.cpp live.cpp progress.cpp
  scene_file.cpp)
target_link_libraries(cgfs_program PUBLIC cgfs_diagrams cgfs_square)
if(CGFS_WINDOW)
  target_sources(cgfs_program PRIVATE window_loop.cpp)
  target_link_libraries(cgfs_program PRIVATE cgfs_window)
else()
  target_sources(cgfs_program PRIVATE window_none.cpp) # -o only
endif()
target_compile_definitions(cgfs_program PRIVATE CGFS_VERSION="${PROJECT_VERSION}")
