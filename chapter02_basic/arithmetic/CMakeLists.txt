# The rounded formulas beside Listing 2-5's: headers only.
add_library(cgfs_arithmetic INTERFACE)
target_link_libraries(cgfs_arithmetic INTERFACE cgfs_book)
