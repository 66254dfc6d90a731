cmake_minimum_required(VERSION 3.25)
project(platefit VERSION 0.1 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE RelWithDebInfo)
endif()

option(PLATEFIT_WERROR "Treat warnings as errors" ON)
option(PLATEFIT_TSAN_TESTS "Also build the worker tests under ThreadSanitizer" ON)

set(PLATEFIT_WARNINGS -Wall -Wextra)
if(PLATEFIT_WERROR)
  list(APPEND PLATEFIT_WARNINGS -Werror)
endif()
# GCC 12 at -O3 (Release) warns -Wrestrict inside libstdc++'s own
# std::string operator+ ("'" + text + "'"), a false positive (GCC bug 105329):
# every message-building line would trip it. Other builds and compilers keep
# the warning.
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_GREATER_EQUAL 12
   AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
  list(APPEND PLATEFIT_WARNINGS $<$<CONFIG:Release>:-Wno-restrict>)
endif()

# Guard rails (README, "Fuzzing and sanitizers"): PLATEFIT_SANITIZE builds
# everything with the listed sanitizers, so the whole ctest suite runs under
# them; PLATEFIT_FUZZ (clang) adds a libFuzzer target per reader, built with
# ASan and UBSan, and ctest fuzzes each for PLATEFIT_FUZZ_SECONDS.
set(PLATEFIT_SANITIZE "" CACHE STRING "Sanitizers for the whole build, e.g. address,undefined")
option(PLATEFIT_FUZZ "Build libFuzzer targets for every reader (needs clang)" OFF)
set(PLATEFIT_FUZZ_SECONDS 20 CACHE STRING "How long ctest runs each fuzz target")
set(platefit_sanitizers ${PLATEFIT_SANITIZE})
if(PLATEFIT_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "PLATEFIT_FUZZ needs clang: configure with -DCMAKE_C_COMPILER=clang-14 "
                        "-DCMAKE_CXX_COMPILER=clang++-14 (bash third_party/setup.sh --fuzz installs it)")
  endif()
  set(platefit_sanitizers "address,undefined")
  # Coverage instrumentation for libFuzzer in all our code; only the targets link its main.
  add_compile_options(-fsanitize=fuzzer-no-link)
endif()
if(platefit_sanitizers)
  add_compile_options(-fsanitize=${platefit_sanitizers} -fno-sanitize-recover=all -fno-omit-frame-pointer)
  add_link_options(-fsanitize=${platefit_sanitizers})
  # ThreadSanitizer cannot run together with the others.
  set(PLATEFIT_TSAN_TESTS OFF CACHE BOOL "" FORCE)
endif()

include(GNUInstallDirs)
# Outside code, all Debian's: libraries, the generated GL loader, the sample volume.
include(third_party/dependencies.cmake)
include(third_party/glad.cmake)
include(third_party/sample_data.cmake)
# Our own build steps: shaders and ring meshes embedded into the binary, the version.
include(cmake/embed_files.cmake)
include(cmake/version.cmake)

add_subdirectory(src)
add_subdirectory(rings/generator)
# Installing and the Debian package. They take what the build made: `make
# install` and cpack do not build everything first (the tests too, one job at
# a time), and the test that runs cpack builds nothing.
set(CMAKE_SKIP_INSTALL_ALL_DEPENDENCY ON)
add_subdirectory(packaging)

include(CTest)
if(BUILD_TESTING)
  add_subdirectory(tests)
endif()
