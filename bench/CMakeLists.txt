# The accuracy study: every variant on the default and the extreme scenes,
# timed and compared pixel for pixel with the exact image (docs/accuracy.md).
add_executable(accuracy_study accuracy_study.cpp)
target_link_libraries(accuracy_study PRIVATE chapter02)

# The report names the flags the chapter's code was built with.
get_property(cgfs_study_options DIRECTORY ${PROJECT_SOURCE_DIR} PROPERTY COMPILE_OPTIONS)
list(JOIN cgfs_study_options " " cgfs_study_options)
string(TOUPPER "${CMAKE_BUILD_TYPE}" cgfs_study_build_type)
string(STRIP "${CMAKE_CXX_FLAGS} ${CMAKE_CXX_FLAGS_${cgfs_study_build_type}} ${cgfs_study_options}"
       cgfs_study_flags)
target_compile_definitions(accuracy_study PRIVATE
  CGFS_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  CGFS_BUILD_TYPE="${CMAKE_BUILD_TYPE}"
  CGFS_CXX_FLAGS="${cgfs_study_flags}")
