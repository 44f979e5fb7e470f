# How a pixel's square is filled: the sampled and the certified fills.
add_library(cgfs_square STATIC certified_square.cpp fill.cpp render_fill.cpp square_probe.cpp)
target_link_libraries(cgfs_square PUBLIC cgfs_variants)
