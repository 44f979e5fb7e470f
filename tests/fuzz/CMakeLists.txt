# fuzz_scene: libFuzzer on the scene parser, rendering what parses (needs clang).
# The libraries get coverage instrumentation and the sanitizers, so the
# fuzzer's guidance reaches into the parser and the renderer.
if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  message(FATAL_ERROR "CGFS_FUZZ needs clang: configure with -DCMAKE_CXX_COMPILER=clang++ (the fuzz preset)")
endif()
foreach(library cgfs_parallel cgfs_exact cgfs_exact_fast cgfs_variants cgfs_program cgfs_common)
  target_compile_options(${library} PRIVATE -fsanitize=fuzzer-no-link,address,undefined
                                            -fno-sanitize-recover=all -fno-omit-frame-pointer)
  # Whatever else links them (the program, the benchmark) needs the runtimes too.
  target_link_options(${library} INTERFACE -fsanitize=address,undefined)
endforeach()
add_executable(fuzz_scene fuzz_scene.cpp)
target_compile_options(fuzz_scene PRIVATE -fsanitize=fuzzer,address,undefined
                                          -fno-sanitize-recover=all -fno-omit-frame-pointer)
target_link_options(fuzz_scene PRIVATE -fsanitize=fuzzer,address,undefined)
target_link_libraries(fuzz_scene PRIVATE cgfs_program)
