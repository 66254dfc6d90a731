# One doctest binary per room (tests/<room>/*.cpp), each run by ctest.
add_library(platefit_test_support STATIC ${CMAKE_CURRENT_SOURCE_DIR}/support/doctest_main.cpp)
file(GLOB support_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/support/*.cpp)
target_sources(platefit_test_support PRIVATE ${support_sources})
# Tests may reach a room's internal headers (detail/) too.
get_property(platefit_private_roots GLOBAL PROPERTY platefit_private_roots)
target_include_directories(platefit_test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR} ${platefit_private_roots})
target_compile_options(platefit_test_support PRIVATE ${PLATEFIT_WARNINGS})
# The support library writes test volumes in every format: DICOM series (GDCM), gzip (zlib).
target_link_libraries(platefit_test_support PUBLIC platefit_planning doctest::doctest PRIVATE gdcmMSFF ZLIB::ZLIB)
target_include_directories(platefit_test_support SYSTEM PRIVATE ${GDCM_INCLUDE_DIRS})
target_compile_definitions(platefit_test_support PUBLIC
  PLATEFIT_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
  PLATEFIT_SHARED_DATA_DIR="${CMAKE_SOURCE_DIR}/../shared/data"
  PLATEFIT_TEST_OUTPUT_DIR="${CMAKE_BINARY_DIR}/test-output"
  PLATEFIT_SAMPLE_VOLUME="${PLATEFIT_SAMPLE_VOLUME}")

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

platefit_test_suite(core)
platefit_test_suite(mesh)
platefit_test_suite(planning)
platefit_test_suite(cli platefit_cli)
# --version is checked against the project's version.
target_compile_definitions(platefit_cli_tests PRIVATE PLATEFIT_PROJECT_VERSION="${PROJECT_VERSION}")
platefit_test_suite(volume platefit_cli)
platefit_test_suite(render platefit_render PkgConfig::OSMESA)
platefit_test_suite(app platefit_app platefit_cli)
# stb_image reads back the PNGs the program writes (the report's, the viewer's screenshots).
pkg_check_modules(STB REQUIRED IMPORTED_TARGET stb)
# The report, in this process and as the whole program (no EGL, --help); PNGs read back with stb.
platefit_test_suite(report platefit_report PkgConfig::STB)
target_compile_definitions(platefit_report_tests PRIVATE PLATEFIT_PROGRAM="$<TARGET_FILE:platefit>")
add_dependencies(platefit_report_tests platefit)

# The worker's tests again under ThreadSanitizer. The worker is a header-only
# template, so only the test itself is built with -fsanitize=thread.
if(PLATEFIT_TSAN_TESTS)
  add_executable(platefit_worker_tsan_tests app/implant_worker_test.cpp support/doctest_main.cpp)
  target_compile_options(platefit_worker_tsan_tests PRIVATE ${PLATEFIT_WARNINGS} -fsanitize=thread -O1 -g)
  target_link_options(platefit_worker_tsan_tests PRIVATE -fsanitize=thread)
  target_include_directories(platefit_worker_tsan_tests PRIVATE ${CMAKE_BINARY_DIR}/rooms/app_model)
  target_link_libraries(platefit_worker_tsan_tests PRIVATE doctest::doctest glm::glm Threads::Threads)
  add_test(NAME app_worker_tsan COMMAND platefit_worker_tsan_tests --no-intro=true)
  set_tests_properties(app_worker_tsan PROPERTIES TIMEOUT 300
                       ENVIRONMENT "TSAN_OPTIONS=halt_on_error=1:second_deadlock_stack=1")
endif()

# The whole viewer under a virtual display, when xvfb-run is installed.
find_program(XVFB_RUN xvfb-run)
if(XVFB_RUN)
  # The input test drives the viewer with X events; it skips itself without these.
  find_program(XDOTOOL xdotool)
  find_program(XVFB Xvfb)
  file(GLOB program_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/app/program/*.cpp)
  add_executable(platefit_viewer_program_tests ${program_sources})
  target_compile_options(platefit_viewer_program_tests PRIVATE ${PLATEFIT_WARNINGS})
  target_link_libraries(platefit_viewer_program_tests PRIVATE platefit_test_support platefit_render PkgConfig::STB)
  target_compile_definitions(platefit_viewer_program_tests PRIVATE
    PLATEFIT_XVFB_RUN="${XVFB_RUN}" PLATEFIT_VIEWER="$<TARGET_FILE:platefit>"
    PLATEFIT_XDOTOOL="$<$<BOOL:${XDOTOOL}>:${XDOTOOL}>" PLATEFIT_XVFB="$<$<BOOL:${XVFB}>:${XVFB}>")
  add_dependencies(platefit_viewer_program_tests platefit)
  # A window manager's close button, for the test of closing with an unsaved plan.
  find_package(X11)
  if(X11_FOUND)
    add_executable(platefit_wm_close app/program/tools/wm_close.cpp)
    target_compile_options(platefit_wm_close PRIVATE ${PLATEFIT_WARNINGS})
    target_link_libraries(platefit_wm_close PRIVATE X11::X11)
    add_dependencies(platefit_viewer_program_tests platefit_wm_close)
  endif()
  target_compile_definitions(platefit_viewer_program_tests PRIVATE
    PLATEFIT_WM_CLOSE="$<$<BOOL:${X11_FOUND}>:$<TARGET_FILE_DIR:platefit>/platefit_wm_close>")
  add_test(NAME app_viewer_program COMMAND platefit_viewer_program_tests --no-intro=true)
  set_tests_properties(app_viewer_program PROPERTIES TIMEOUT 600)
else()
  message(STATUS "xvfb-run not found: the whole-program viewer test is not built")
endif()

# The CLI's progress line: shown on a pseudo-terminal, absent in a pipe and with --quiet.
find_program(PYTHON3 python3)
if(PYTHON3)
  add_test(NAME cli_progress_line COMMAND ${PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/cli/progress_line.py
           $<TARGET_FILE:platefit>)
  set_tests_properties(cli_progress_line PROPERTIES TIMEOUT 300)
endif()

# The rooms' walls: a forbidden include fails to build, an allowed one builds.
add_subdirectory(boundaries)

# Installing (cmake --install, the desktop entry, the man page) and the Debian package.
add_subdirectory(install)

# libFuzzer targets, one per reader (PLATEFIT_FUZZ=ON).
if(PLATEFIT_FUZZ)
  add_subdirectory(fuzz)
endif()

# Under sanitizers every test (and every program a test runs) stops at the
# first report; the only leaks forgiven are third-party ones (sanitizer/lsan.supp).
if(platefit_sanitizers)
  get_property(platefit_tests DIRECTORY PROPERTY TESTS)
  foreach(test IN LISTS platefit_tests)
    set_property(TEST ${test} APPEND PROPERTY ENVIRONMENT
      "ASAN_OPTIONS=abort_on_error=0:detect_leaks=1:strict_string_checks=1"
      "UBSAN_OPTIONS=halt_on_error=1:print_stacktrace=1"
      "LSAN_OPTIONS=suppressions=${CMAKE_CURRENT_SOURCE_DIR}/sanitizer/lsan.supp:print_suppressions=0")
  endforeach()
endif()
