# The installed program and its package (packaging/): installed into a
# temporary prefix and run from elsewhere, the desktop entry and MIME types,
# the man page against the help, the Debian package. Each test is a bash
# script; 77 means skipped (a tool it needs is missing, and it says which).
set(platefit_install_tests
    runs_anywhere    # cmake --install, then the program run from another folder
    desktop_entry    # desktop-file-validate, the MIME package, plans told from JSON
    man_page         # every subcommand and option of the help in the man page
    deb_package)     # cpack -G DEB: its Depends and contents; the unpacked program runs
set(has_sample 0)
if(PLATEFIT_SAMPLE_VOLUME)
  set(has_sample 1)
endif()
set(has_man_page 0)
if(HELP2MAN)
  set(has_man_page 1)
endif()
foreach(name IN LISTS platefit_install_tests)
  add_test(NAME install_${name} COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/${name}.sh)
  set_tests_properties(install_${name} PROPERTIES
    SKIP_RETURN_CODE 77 TIMEOUT 300 LABELS install
    ENVIRONMENT "PLATEFIT_BUILD_DIR=${CMAKE_BINARY_DIR};PLATEFIT_SOURCE_DIR=${CMAKE_SOURCE_DIR};PLATEFIT_VERSION=${PROJECT_VERSION};PLATEFIT_PROGRAM=$<TARGET_FILE:platefit>;PLATEFIT_HAS_SAMPLE=${has_sample};PLATEFIT_HAS_MAN_PAGE=${has_man_page}")
endforeach()
