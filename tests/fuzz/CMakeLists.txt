# One libFuzzer target per reader. Each is built with ASan and UBSan (the
# whole build is, see the top CMakeLists) and starts from its seed corpus in
# corpus/<reader>/; what it finds new goes to the build tree, never here.
# run.sh runs them all for a given time; ctest runs each for PLATEFIT_FUZZ_SECONDS.
set(platefit_fuzz_readers stl_binary stl_ascii obj plan nrrd nifti metaimage inr catalog)
add_library(platefit_fuzz_input STATIC fuzz_input.cpp)
target_include_directories(platefit_fuzz_input PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_options(platefit_fuzz_input PRIVATE ${PLATEFIT_WARNINGS})
target_link_libraries(platefit_fuzz_input PUBLIC platefit_planning)

add_custom_target(platefit_fuzz_targets)
foreach(reader IN LISTS platefit_fuzz_readers)
  set(target platefit_fuzz_${reader})
  add_executable(${target} fuzz_${reader}.cpp)
  target_compile_options(${target} PRIVATE ${PLATEFIT_WARNINGS})
  target_link_libraries(${target} PRIVATE platefit_fuzz_input)
  target_link_options(${target} PRIVATE -fsanitize=fuzzer)
  add_dependencies(platefit_fuzz_targets ${target})
  set(work ${CMAKE_CURRENT_BINARY_DIR}/corpus/${reader})
  file(MAKE_DIRECTORY ${work})
  add_test(NAME fuzz_${reader}
           COMMAND ${target} -max_total_time=${PLATEFIT_FUZZ_SECONDS} -timeout=10 -rss_limit_mb=2048
                   -print_final_stats=1 ${work} ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${reader})
  set_tests_properties(fuzz_${reader} PROPERTIES LABELS fuzz TIMEOUT 600)
endforeach()
