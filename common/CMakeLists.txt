# What every chapter shares: canvas, color, image files (no SDL needed)...
add_library(cgfs_common STATIC canvas.cpp image_file.cpp printable.cpp)
target_include_directories(cgfs_common PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(cgfs_common PRIVATE PkgConfig::stb PNG::PNG)

# ...and the window, kept apart so tests and the fuzzer need no display library.
add_library(cgfs_window STATIC window.cpp)
target_link_libraries(cgfs_window PUBLIC cgfs_common PRIVATE SDL2::SDL2)
