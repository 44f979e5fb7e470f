# The chapter as a library (for tests, fuzzer and benchmark) and its program.
# The book's listings are headers at this level; variants/ and program/ hold the rest.
file(GLOB chapter02_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/variants/*.cpp
     ${CMAKE_CURRENT_SOURCE_DIR}/program/*.cpp)
list(REMOVE_ITEM chapter02_sources ${CMAKE_CURRENT_SOURCE_DIR}/program/entry.cpp
     ${CMAKE_CURRENT_SOURCE_DIR}/program/window_loop.cpp)
add_library(chapter02 STATIC ${chapter02_sources})
# The lanes' square roots are of numbers >= 0 and never set errno: let them be instructions.
# On x86-64 two of the exact image's kernels are built for AVX2 and AVX-512; exact_lanes.cpp
# runs them only on a machine that has them, so the program still runs on any x86-64.
set_source_files_properties(variants/exact_lanes.cpp variants/exact_lanes_avx2.cpp
  variants/exact_lanes_avx512.cpp PROPERTIES COMPILE_OPTIONS -fno-math-errno)
if(CMAKE_SYSTEM_PROCESSOR MATCHES "x86_64|AMD64")
  set_property(SOURCE variants/exact_lanes_avx2.cpp APPEND PROPERTY COMPILE_OPTIONS -mavx2)
  set_property(SOURCE variants/exact_lanes_avx512.cpp APPEND PROPERTY COMPILE_OPTIONS
    -mavx512f -mavx512dq)
endif()
target_include_directories(chapter02 PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(chapter02 PUBLIC cgfs_common glm::glm PkgConfig::gmpxx)

# main.cpp hands argc/argv to program/entry.cpp; window_loop.cpp is the only code with a window.
add_executable(chapter02_basic main.cpp program/entry.cpp program/window_loop.cpp)
target_link_libraries(chapter02_basic PRIVATE chapter02 cgfs_window)
