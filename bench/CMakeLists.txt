# The accuracy study: every variant on the default and the extreme scenes,
# timed and compared pixel for pixel with the exact image (docs/accuracy.md).
# And the performance page (docs/performance.md): the ladder to the fastest exact image; and
# the square study (docs/square.md): every way to fill a pixel's square.
# What both share (bench_common.h); the performance page's ladder, which its test re-renders.
add_library(cgfs_bench STATIC bench_common.cpp)
target_link_libraries(cgfs_bench PUBLIC cgfs_program)
add_library(cgfs_ladder STATIC performance/ladder.cpp)
target_link_libraries(cgfs_ladder PUBLIC cgfs_program PRIVATE PkgConfig::gmp)
add_executable(accuracy_study accuracy/main.cpp accuracy/conclusions.cpp accuracy/options.cpp
  accuracy/report.cpp accuracy/study.cpp accuracy/summary.cpp)
target_link_libraries(accuracy_study PRIVATE cgfs_bench PkgConfig::gmp)
add_executable(performance performance/main.cpp performance/measure.cpp
  performance/options.cpp performance/plot.cpp performance/report.cpp performance/timing.cpp)
target_link_libraries(performance PRIVATE cgfs_bench cgfs_ladder)
add_executable(square_study square/main.cpp square/study.cpp)
target_link_libraries(square_study PRIVATE cgfs_bench)
target_compile_definitions(square_study PRIVATE CGFS_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# The report names the flags the chapter's code was built with.
get_property(cgfs_study_options DIRECTORY ${PROJECT_SOURCE_DIR} PROPERTY COMPILE_OPTIONS)
list(JOIN cgfs_study_options " " cgfs_study_options)
string(TOUPPER "${CMAKE_BUILD_TYPE}" cgfs_study_build_type)
string(STRIP "${CMAKE_CXX_FLAGS} ${CMAKE_CXX_FLAGS_${cgfs_study_build_type}} ${cgfs_study_options}"
       cgfs_study_flags)
target_compile_definitions(cgfs_bench PRIVATE CGFS_CXX_FLAGS="${cgfs_study_flags}")
target_compile_definitions(accuracy_study PRIVATE
  CGFS_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  CGFS_BUILD_TYPE="${CMAKE_BUILD_TYPE}")
target_compile_definitions(performance PRIVATE
  CGFS_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  CGFS_PROGRAM="$<TARGET_FILE:chapter02_basic>")

# Bad input exits 2 and a folder that cannot be written exits 1, before any measuring
# (not under ThreadSanitizer, which builds only the threaded tests);
# a tiny full run writes the page and its error maps.
if(CGFS_BUILD_TESTS AND NOT CGFS_TSAN)
  cgfs_runnable(accuracy_study study)
  add_test(NAME accuracy_study_bad_option
    COMMAND sh -c "out=$(\"$0\" --bogus 2>&1); s=$?; [ $s -eq 2 ] && echo \"$out\" | grep -q \"^accuracy_study: error: unknown option '--bogus'$\"" ${study})
  add_test(NAME accuracy_study_even_reps
    COMMAND sh -c "\"$0\" --reps 4 2>/dev/null; [ $? -eq 2 ]" ${study})
  add_test(NAME accuracy_study_unwritable_docs
    COMMAND sh -c "\"$0\" --write-docs /proc/accuracy_study 2>/dev/null; [ $? -eq 1 ] && [ ! -e /proc/accuracy_study ]" ${study})
  add_test(NAME accuracy_study_writes_docs
    COMMAND sh -c "d=$(mktemp -d) && \"$0\" --reps 1 --size 8 --write-docs \"$d\" >/dev/null 2>&1 && grep -q '^## Conclusions' \"$d/accuracy.md\" && [ -s \"$d/images/error_tiny_sphere_double-book.png\" ]; s=$?; rm -rf \"$d\"; exit $s" ${study})
  set_tests_properties(accuracy_study_writes_docs PROPERTIES LABELS slow TIMEOUT 300)
  cgfs_runnable(square_study square)
  add_test(NAME square_study_bad_option
    COMMAND sh -c "out=$(\"$0\" --fill 2>&1); s=$?; [ $s -eq 2 ] && echo \"$out\" | grep -q \"^square_study: error: unknown option '--fill'$\"" ${square})
  add_test(NAME square_study_writes_docs
    COMMAND sh -c "d=$(mktemp -d) && \"$0\" --reps 1 --size 8 --write-docs \"$d\" >/dev/null 2>&1 && grep -q '^### figure_2_10 (8 x 8)' \"$d/square.md\" && [ -s \"$d/images/square_average.png\" ]; s=$?; rm -rf \"$d\"; exit $s" ${square})
  set_tests_properties(square_study_writes_docs PROPERTIES LABELS slow TIMEOUT 300)
  cgfs_runnable(performance performance)
  add_test(NAME performance_bad_option
    COMMAND sh -c "out=$(\"$0\" --bogus 2>&1); s=$?; [ $s -eq 2 ] && echo \"$out\" | grep -q \"^performance: error: unknown option '--bogus'$\"" ${performance})
  # Both run the program whole, which only the emulator can start when cross-built.
  if(CMAKE_CROSSCOMPILING_EMULATOR)
    message(STATUS "Not run under the emulator: performance_writes_docs and "
      "performance_disturbed_run (they start the program, an arm64 binary, themselves)")
    return()
  endif()
  add_test(NAME performance_writes_docs
    COMMAND sh -c "d=$(mktemp -d) && \"$0\" --quick --reps 1 --write-docs \"$d\" >/dev/null 2>&1 && grep -q '^## The images are the same' \"$d/performance.md\" && grep -q '<svg' \"$d/images/perf_pixels.svg\"; s=$?; rm -rf \"$d\"; exit $s" ${performance})
  set_tests_properties(performance_writes_docs PROPERTIES LABELS slow TIMEOUT 300)
  # Any spread at all is too much under --max-spread 0 (a run of three has one): the page
  # says the run was disturbed and gives no verdict.
  add_test(NAME performance_disturbed_run
    COMMAND sh -c "d=$(mktemp -d) && \"$0\" --quick --reps 3 --max-spread 0 --write-docs \"$d\" >/dev/null 2>&1 && grep -q '^\\*\\*This run was disturbed\\*\\*: the runs of one measurement spread by' \"$d/performance.md\" && ! grep -q 'Exact is faster on' \"$d/performance.md\" && grep -q 'No count of where exact is faster' \"$d/performance.md\"; s=$?; rm -rf \"$d\"; exit $s" ${performance})
  set_tests_properties(performance_disturbed_run PROPERTIES LABELS slow TIMEOUT 300)
endif()
