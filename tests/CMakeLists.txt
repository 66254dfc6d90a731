# One doctest binary per room (tests/<room>/*.cpp), each run by ctest.
add_library(platefit_test_support STATIC ${CMAKE_CURRENT_SOURCE_DIR}/support/doctest_main.cpp)
file(GLOB support_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/support/*.cpp)
target_sources(platefit_test_support PRIVATE ${support_sources})
target_include_directories(platefit_test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_options(platefit_test_support PRIVATE ${PLATEFIT_WARNINGS})
target_link_libraries(platefit_test_support PUBLIC platefit_core doctest::doctest)
target_compile_definitions(platefit_test_support PUBLIC
  PLATEFIT_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
  PLATEFIT_SHARED_DATA_DIR="${CMAKE_SOURCE_DIR}/../shared/data"
  PLATEFIT_TEST_OUTPUT_DIR="${CMAKE_BINARY_DIR}/test-output")

function(platefit_test_suite room)
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${room}/*.cpp)
  if(NOT sources)
    return()
  endif()
  set(target platefit_${room}_tests)
  add_executable(${target} ${sources})
  target_compile_options(${target} PRIVATE ${PLATEFIT_WARNINGS})
  target_link_libraries(${target} PRIVATE platefit_test_support ${ARGN})
  add_test(NAME ${room} COMMAND ${target} --no-intro=true)
  set_tests_properties(${room} PROPERTIES TIMEOUT 900)
endfunction()

platefit_test_suite(geometry)
platefit_test_suite(planning)
platefit_test_suite(cli platefit_cli)
platefit_test_suite(volume platefit_cli)
platefit_test_suite(render platefit_render PkgConfig::OSMESA)
