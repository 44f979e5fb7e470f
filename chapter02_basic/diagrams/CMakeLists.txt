#The chapter's geometry drawn as SVG: camera, viewport, field of view, spheres, a ray.
add_library(cgfs_diagrams STATIC diagram.cpp)
    target_link_libraries(cgfs_diagrams PUBLIC cgfs_variants)
