# Threads for any render: the scheduler, and Listing 2-2 over bands of columns.
add_library(cgfs_parallel STATIC render_parallel.cpp)
target_link_libraries(cgfs_parallel PUBLIC cgfs_book)
