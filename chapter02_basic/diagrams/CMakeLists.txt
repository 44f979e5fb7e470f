# The chapter's geometry drawn, as SVG and into a canvas: camera, viewport, FOV, spheres, a ray.
add_library(cgfs_diagrams STATIC diagram.cpp diagram_picture.cpp)
target_link_libraries(cgfs_diagrams PUBLIC cgfs_variants)
