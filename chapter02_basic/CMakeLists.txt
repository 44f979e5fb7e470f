# The chapter as a library (for tests, fuzzer and benchmark) and its program.
add_library(chapter02 STATIC app.cpp command_line.cpp)
target_include_directories(chapter02 PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(chapter02 PUBLIC cgfs_common glm::glm)

add_executable(chapter02_basic main.cpp)
target_link_libraries(chapter02_basic PRIVATE chapter02 cgfs_window)
