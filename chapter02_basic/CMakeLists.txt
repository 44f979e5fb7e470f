# The book's listings: headers at this level, needing GLM and the canvas alone.
add_library(cgfs_book INTERFACE)
target_include_directories(cgfs_book INTERFACE ${PROJECT_SOURCE_DIR})
target_link_libraries(cgfs_book INTERFACE cgfs_common glm::glm)

# One library a folder; each links only the folders below it
# (book <- arithmetic, parallel <- exact <- variants <- diagrams, square <- program).
add_subdirectory(arithmetic)
add_subdirectory(parallel)
add_subdirectory(exact)
add_subdirectory(variants)
add_subdirectory(diagrams)
add_subdirectory(square)
add_subdirectory(program)

# main.cpp hands argc/argv to program/entry.cpp.
add_executable(chapter02_basic main.cpp)
target_link_libraries(chapter02_basic PRIVATE cgfs_program)
