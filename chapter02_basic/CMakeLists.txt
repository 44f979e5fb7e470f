# The chapter as a library (for tests, fuzzer and benchmark) and its program.
file(GLOB chapter02_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
list(REMOVE_ITEM chapter02_sources ${CMAKE_CURRENT_SOURCE_DIR}/main.cpp)
add_library(chapter02 STATIC ${chapter02_sources})
target_include_directories(chapter02 PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(chapter02 PUBLIC cgfs_common glm::glm PkgConfig::gmpxx)

add_executable(chapter02_basic main.cpp)
target_link_libraries(chapter02_basic PRIVATE chapter02 cgfs_window)
