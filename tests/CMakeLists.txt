include(doctest)

# The doctest cases, in folders that mirror the sources; a TEST_SUITE("slow") case gets
# the label "slow" (for `ctest -LE slow` while working). The sanitizer pass runs every case
# but the cross-checks against the unfiltered exact image (their names say "unfiltered").
set(test_sources
  test_layers.cpp
  book/test_equations.cpp book/test_golden.cpp book/test_put_pixel.cpp book/test_trace_ray.cpp
  arithmetic/test_stable.cpp
  parallel/test_parallel_render.cpp
  exact/test_decimal_exact.cpp exact/test_exact.cpp exact/test_exact_cost.cpp
  exact/test_exact_fast.cpp exact/test_exact_views.cpp exact/test_extreme_scenes.cpp
  variants/test_precision.cpp variants/test_probe.cpp variants/test_views.cpp
  diagrams/test_diagram.cpp diagrams/test_diagram_picture.cpp
  square/test_certified_square.cpp square/test_fill.cpp
  program/test_command_line.cpp program/test_file_watch.cpp program/test_live.cpp
  program/test_scene_file.cpp
  common/test_image_file.cpp common/test_window_layout.cpp common/test_wrap.cpp
  docs/test_accuracy_doc.cpp docs/test_docs_map.cpp docs/test_docs_pictures.cpp
  docs/test_docs_text.cpp docs/test_performance_doc.cpp docs/test_square_doc.cpp)
if(CGFS_TSAN)
  # Under ThreadSanitizer only the threaded tests, in a binary of their own.
  add_executable(chapter02_thread_tests main.cpp parallel/test_parallel_render.cpp)
  target_link_libraries(chapter02_thread_tests PRIVATE cgfs_program doctest::doctest)
  target_compile_definitions(chapter02_thread_tests PRIVATE CGFS_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  doctest_discover_tests(chapter02_thread_tests)
  return()
endif()
# The exact-cost scenes, thousands of spheres each, written at build time.
set(test_scenes_dir ${CMAKE_CURRENT_BINARY_DIR}/data/scenes)
add_executable(make_scenes data/make_scenes.cpp)
add_custom_command(OUTPUT ${test_scenes_dir}/concentric_ulp_10000.scene
  COMMAND make_scenes ${test_scenes_dir} DEPENDS make_scenes
  COMMENT "Writing the exact-cost scenes")
add_custom_target(test_scenes DEPENDS ${test_scenes_dir}/concentric_ulp_10000.scene)
add_executable(chapter02_tests main.cpp ${test_sources})
add_dependencies(chapter02_tests test_scenes)
target_link_libraries(chapter02_tests PRIVATE cgfs_program cgfs_ladder doctest::doctest)
# The tests print rationals through GMP's stream operators, which libgmpxx defines for one
# C++ library: Debian's for libstdc++. Under libc++ they come from gmp_streams.cpp.
include(CheckCXXSourceCompiles)
check_cxx_source_compiles("#include <version>
#ifndef _LIBCPP_VERSION
#error not libc++
#endif
int main() {}" CGFS_LIBCXX)
if(CGFS_LIBCXX)
  target_sources(chapter02_tests PRIVATE gmp_streams.cpp)
  target_link_libraries(chapter02_tests PRIVATE PkgConfig::gmp)
else()
  pkg_check_modules(gmpxx REQUIRED IMPORTED_TARGET gmpxx)
  target_link_libraries(chapter02_tests PRIVATE PkgConfig::gmpxx)
endif()
target_compile_definitions(chapter02_tests PRIVATE
  CGFS_SOURCE_DIR="${PROJECT_SOURCE_DIR}" CGFS_VERSION="${PROJECT_VERSION}"
  CGFS_TEST_SCENES_DIR="${test_scenes_dir}")
doctest_discover_tests(chapter02_tests ADD_LABELS 1)

# The real binary (with --no-memory under the sanitizers, whose shadow memory
# would fail the scaled peak-memory checks). Cross-built, a script runs it in the emulator,
# and --no-memory too: the limits would bind the emulator's own memory.
cgfs_runnable(chapter02_basic program_args)
if(CMAKE_CROSSCOMPILING_EMULATOR)
  list(APPEND program_args --no-memory --emulated)
elseif(CGFS_SANITIZE)
  list(APPEND program_args --no-memory)
endif()

# The real binary in a real X server: the window must show the canvas.
if(CGFS_WINDOW)
  add_test(NAME window COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/system/window_test.sh ${program_args})
  set_tests_properties(window PROPERTIES TIMEOUT 180)
endif()
if(CGFS_SANITIZE)
  # SDL's X11, GL and D-Bus libraries keep allocations until exit that LeakSanitizer
  # sees through frames it cannot unwind; our own code's leaks are checked by the
  # in-process tests above, which run RunChapter02 on every path but the window.
  set_tests_properties(window PROPERTIES ENVIRONMENT "ASAN_OPTIONS=detect_leaks=0:abort_on_error=1")
endif()

# An edit of each listing shows in -o on any thread count, in --view image and in the
# window: the program runs the listings themselves (a copy of the sources, rebuilt).
if(NOT CGFS_SANITIZE)
  add_test(NAME listings_run COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/system/listings_run_test.sh
    ${PROJECT_SOURCE_DIR} ${CMAKE_CXX_COMPILER})
  set_tests_properties(listings_run PROPERTIES TIMEOUT 600 RUN_SERIAL TRUE)
endif()

# Signals, limits, existing files and memory, against the real binary.
add_test(NAME signals_and_limits COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/system/signals_test.sh ${program_args})
set_tests_properties(signals_and_limits PROPERTIES TIMEOUT 300)

# The code follows .clang-format.
find_program(CLANG_FORMAT clang-format REQUIRED)
file(GLOB_RECURSE formatted_sources CONFIGURE_DEPENDS
  ${PROJECT_SOURCE_DIR}/common/*.h ${PROJECT_SOURCE_DIR}/common/*.cpp
  ${PROJECT_SOURCE_DIR}/chapter02_basic/*.h ${PROJECT_SOURCE_DIR}/chapter02_basic/*.cpp
  ${PROJECT_SOURCE_DIR}/tests/*.h ${PROJECT_SOURCE_DIR}/tests/*.cpp ${PROJECT_SOURCE_DIR}/tests/fuzz/*.cpp
  ${PROJECT_SOURCE_DIR}/bench/*.h ${PROJECT_SOURCE_DIR}/bench/*.cpp ${PROJECT_SOURCE_DIR}/bench/*/*.h
  ${PROJECT_SOURCE_DIR}/bench/*/*.cpp)
add_test(NAME clang_format COMMAND ${CLANG_FORMAT} --dry-run --Werror ${formatted_sources})
