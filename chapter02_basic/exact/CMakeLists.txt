# The exact image: rationals (GMP), the filter and its stages; fast/ builds on it. GMP is
# this folder's alone: no header the other folders include names it.
add_library(cgfs_exact STATIC decimal.cpp depth.cpp double_double_stage.cpp exact_numbers.cpp exact_probe.cpp exact_scene.cpp exact_views.cpp
  filter.cpp
  probe_report.cpp rational.cpp render_exact.cpp staged_trace.cpp)
target_link_libraries(cgfs_exact PUBLIC cgfs_book cgfs_parallel PRIVATE PkgConfig::gmp)

add_subdirectory(fast)
