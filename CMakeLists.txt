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

# Outside code, all Debian's: libraries, the generated GL loader, the sample volume.
include(third_party/dependencies.cmake)
include(third_party/glad.cmake)
include(third_party/sample_data.cmake)
# Our own build step: shaders and ring meshes embedded into the binary.
include(cmake/embed_files.cmake)

# Every room's sources are picked up by folder so adding a file needs no edit here.
function(platefit_sources out_var)
  set(files)
  foreach(dir IN LISTS ARGN)
    file(GLOB found CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/${dir}/*.cpp)
    list(APPEND files ${found})
  endforeach()
  set(${out_var} ${files} PARENT_SCOPE)
endfunction()

add_subdirectory(src)
add_subdirectory(rings/generator)

include(CTest)
if(BUILD_TESTING)
  add_subdirectory(tests)
endif()
