add_subdirectory(system)

# What every chapter shares: canvas, color, image files (no SDL needed)...
add_library(cgfs_common STATIC canvas.cpp image_file.cpp printable.cpp window_layout.cpp wrap.cpp)
target_include_directories(cgfs_common PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(cgfs_common PUBLIC cgfs_system PRIVATE PNG::PNG)

# ...and the window, kept apart so tests and the fuzzer need no display library.
if(NOT CGFS_WINDOW)
  return()
endif()
add_library(cgfs_window STATIC window.cpp)
target_link_libraries(cgfs_window PUBLIC cgfs_common PRIVATE SDL2::SDL2 SDL2_ttf::SDL2_ttf)
# The strip's font, looked for at run time (window.cpp); one found here is tried first.
find_file(CGFS_FONT_PATH DejaVuSansMono.ttf
  PATHS /usr/share/fonts /usr/local/share/fonts PATH_SUFFIXES truetype/dejavu dejavu TTF)
if(NOT CGFS_FONT_PATH)
  message(STATUS "DejaVuSansMono.ttf not found: the window looks for a monospace font when it "
    "opens, and shows no strip without one (fonts-dejavu-core on Debian)")
  set(CGFS_FONT_PATH "")
endif()
target_compile_definitions(cgfs_window PRIVATE CGFS_FONT_PATH="${CGFS_FONT_PATH}")
