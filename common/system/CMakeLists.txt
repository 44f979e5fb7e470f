# The operating system's calls, POSIX here; no other folder makes one.
add_library(cgfs_system STATIC file_identity.cpp file_read.cpp file_replace.cpp machine.cpp
  process.cpp signals.cpp terminal.cpp)
target_include_directories(cgfs_system PUBLIC ${PROJECT_SOURCE_DIR})
