cmake_minimum_required(VERSION 3.25)
project(cgfs_chapter02 VERSION 0.4.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(CGFS_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(CGFS_TSAN "Build with ThreadSanitizer (the threaded tests)" OFF)
option(CGFS_FUZZ "Build the libFuzzer target (needs clang)" OFF)
option(CGFS_TESTS "Build the tests" ON)
option(CGFS_WINDOW "Build the window (SDL2, SDL2_ttf); without it, -o only" ON)

# One IEEE operation per operation of the listings: no fused multiply-add.
add_compile_options(-Wall -Wextra -Wpedantic -ffp-contract=off)
# The sanitize and tsan presets build at -O1 -g1 (CMakePresets.json): reports keep their
# lines, and the instrumented build takes about 190 s instead of 310 s on 2 cores.
if(CGFS_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()
if(CGFS_TSAN)
  add_compile_options(-fsanitize=thread -fno-omit-frame-pointer)
  add_link_options(-fsanitize=thread)
endif()

# What the program needs; without one, configuring stops with a line naming its package.
function(cgfs_require found what debian fedora homebrew)
  if(NOT ${found})
    message(FATAL_ERROR "${what} not found: install ${debian} (Debian, Ubuntu), ${fedora} "
      "(Fedora) or ${homebrew} (Homebrew); .ci/install-deps run installs the Debian ones")
  endif()
endfunction()
find_package(glm QUIET)
cgfs_require(glm_FOUND "GLM" libglm-dev glm-devel glm)
if(CGFS_WINDOW)
  find_package(SDL2 QUIET)
  cgfs_require(SDL2_FOUND "SDL2" libsdl2-dev SDL2-devel sdl2)
  find_package(SDL2_ttf QUIET) # the window's status strip
  cgfs_require(SDL2_ttf_FOUND "SDL2_ttf" libsdl2-ttf-dev SDL2_ttf-devel sdl2_ttf)
endif()
find_package(PkgConfig QUIET)
cgfs_require(PKG_CONFIG_FOUND "pkg-config" pkg-config pkgconf pkg-config)
find_package(PNG QUIET) # libpng writes PNGs row by row
cgfs_require(PNG_FOUND "libpng" libpng-dev libpng-devel libpng)
# Exact arithmetic for --precision exact: GMP's C library and gmpxx.h's inline classes; not
# libgmpxx, whose stream operators (unused here) are built for one C++ library.
pkg_check_modules(gmp QUIET IMPORTED_TARGET gmp)
cgfs_require(gmp_FOUND "GMP" libgmp-dev gmp-devel gmp)

# How a test runs a built program: the program itself, or, cross-built, a script that runs it
# in the emulator (tests/CMakeLists.txt, bench/CMakeLists.txt).
function(cgfs_runnable target out)
  if(CMAKE_CROSSCOMPILING_EMULATOR)
    set(script ${CMAKE_BINARY_DIR}/emulated/${target})
    file(GENERATE OUTPUT ${script}
      CONTENT "#!/bin/sh\nexec ${CMAKE_CROSSCOMPILING_EMULATOR} $<TARGET_FILE:${target}> \"$@\"\n"
      FILE_PERMISSIONS OWNER_READ OWNER_WRITE OWNER_EXECUTE GROUP_READ GROUP_EXECUTE WORLD_READ
        WORLD_EXECUTE)
    set(${out} ${script} PARENT_SCOPE)
  else()
    set(${out} $<TARGET_FILE:${target}> PARENT_SCOPE)
  endif()
endfunction()

add_subdirectory(common)
add_subdirectory(chapter02_basic)

# The tests need doctest (and clang-format, Xvfb, ...): .ci/install-deps installs them, and
# `.ci/install-deps run` only what building and running the program needs. Without doctest
# the program still builds; the test workflow then finds no test and fails.
set(CGFS_BUILD_TESTS OFF)
if(CGFS_TESTS)
  find_package(doctest QUIET)
  if(doctest_FOUND)
    set(CGFS_BUILD_TESTS ON)
    enable_testing()
    add_subdirectory(tests)
  else()
    message(STATUS "doctest not found: the tests are not built (.ci/install-deps installs it)")
  endif()
endif()
if(CGFS_FUZZ)
  add_subdirectory(tests/fuzz)
endif()
add_subdirectory(bench)
