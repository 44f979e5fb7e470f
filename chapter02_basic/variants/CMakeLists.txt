# What switches on a variant: its names, the formula dispatcher, the probe, the views.
add_library(cgfs_variants STATIC probe.cpp variant.cpp variant_names.cpp views.cpp)
target_link_libraries(cgfs_variants PUBLIC cgfs_arithmetic cgfs_parallel cgfs_exact_fast)
