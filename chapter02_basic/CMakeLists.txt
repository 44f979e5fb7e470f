# The chapter as a library (for tests, fuzzer and benchmark) and its program.
# The book's listings are headers at this level; variants/ and program/ hold the rest.
file(GLOB chapter02_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/variants/*.cpp
     ${CMAKE_CURRENT_SOURCE_DIR}/program/*.cpp)
list(REMOVE_ITEM chapter02_sources ${CMAKE_CURRENT_SOURCE_DIR}/program/entry.cpp
     ${CMAKE_CURRENT_SOURCE_DIR}/program/window_loop.cpp)
add_library(chapter02 STATIC ${chapter02_sources})
target_include_directories(chapter02 PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(chapter02 PUBLIC cgfs_common glm::glm PkgConfig::gmpxx)

# main.cpp hands argc/argv to program/entry.cpp; window_loop.cpp is the only code with a window.
add_executable(chapter02_basic main.cpp program/entry.cpp program/window_loop.cpp)
target_link_libraries(chapter02_basic PRIVATE chapter02 cgfs_window)
