# platefit's version for the program (core/version.h): the project's VERSION
# and, in a git checkout, its commit. The commit is read at every build, not
# only at configure time, so a binary never names a commit it was not built
# from; the source it writes changes (and recompiles) only when the text does.
# platefit_version_source(target) adds that source to target.
find_package(Git QUIET)

function(platefit_version_source target)
  set(out_cpp ${CMAKE_BINARY_DIR}/generated/version.cpp)
  add_custom_target(platefit_version
    COMMAND ${CMAKE_COMMAND} -DOUT=${out_cpp} -DVERSION=${PROJECT_VERSION}
            -DSOURCE_DIR=${CMAKE_SOURCE_DIR} "-DGIT=${GIT_EXECUTABLE}"
            -P ${CMAKE_SOURCE_DIR}/cmake/write_version.cmake
    BYPRODUCTS ${out_cpp}
    VERBATIM
    COMMENT "Reading platefit's version")
  target_sources(${target} PRIVATE ${out_cpp})
  add_dependencies(${target} platefit_version)
endfunction()
