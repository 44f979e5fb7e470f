# The exact image, fast: footprints, tiles, and the filter on vector lanes.
add_library(cgfs_exact_fast STATIC footprint.cpp lanes.cpp lanes_avx2.cpp lanes_avx512.cpp
  render_exact_fast.cpp)
target_link_libraries(cgfs_exact_fast PUBLIC cgfs_exact PRIVATE PkgConfig::gmp)
# The lanes' square roots are of numbers >= 0 and never set errno: let them be instructions.
# On x86-64 two of the kernels are built for AVX2 and AVX-512; lanes.cpp runs them only
# on a machine that has them, so the program still runs on any x86-64.
set_source_files_properties(lanes.cpp lanes_avx2.cpp lanes_avx512.cpp
  PROPERTIES COMPILE_OPTIONS -fno-math-errno)
if(CMAKE_SYSTEM_PROCESSOR MATCHES "x86_64|AMD64")
  set_property(SOURCE lanes_avx2.cpp APPEND PROPERTY COMPILE_OPTIONS -mavx2)
  set_property(SOURCE lanes_avx512.cpp APPEND PROPERTY COMPILE_OPTIONS -mavx512f -mavx512dq)
endif()
