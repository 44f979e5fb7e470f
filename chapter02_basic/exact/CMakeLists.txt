# The exact image: rationals (GMP), the filter and its stages; fast/ builds on it.
add_library(cgfs_exact STATIC decimal.cpp depth.cpp double_double_stage.cpp filter.cpp
  rational.cpp render_exact.cpp staged_trace.cpp)
target_link_libraries(cgfs_exact PUBLIC cgfs_book cgfs_parallel PkgConfig::gmpxx)

add_subdirectory(fast)
