# What `cmake --install` puts in place (README, "Installing"): the program; its desktop entry; the MIME types of plans and of
# the CT formats the shared database lacks; the icon; the man page, generated
# from the help text at build time; the sample skull the viewer opens when
# started without a file (found relative to the program, app/window/detail/sample_volume.h).
install(TARGETS platefit RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(FILES platefit.desktop DESTINATION ${CMAKE_INSTALL_DATADIR}/applications)
install(FILES platefit.xml DESTINATION ${CMAKE_INSTALL_DATADIR}/mime/packages)
install(FILES platefit.svg DESTINATION ${CMAKE_INSTALL_DATADIR}/icons/hicolor/scalable/apps)
if(PLATEFIT_SAMPLE_VOLUME)
  install(FILES ${PLATEFIT_SAMPLE_VOLUME} DESTINATION ${PLATEFIT_SAMPLE_INSTALL_DIR})
endif()

# The man page: help2man reads `platefit --help` and each subcommand's --help
# (man_help.sh), so it cannot fall behind the program; the man_page test checks it.
find_program(HELP2MAN help2man)
if(HELP2MAN)
  set(man_page ${CMAKE_BINARY_DIR}/man/platefit.1)
  add_custom_command(
    OUTPUT ${man_page}
    COMMAND ${CMAKE_COMMAND} -E make_directory ${CMAKE_BINARY_DIR}/man
    COMMAND ${CMAKE_COMMAND} -E env PLATEFIT=$<TARGET_FILE:platefit>
            ${HELP2MAN} --no-info --section=1 --output=${man_page}
            "--name=pre-plan titanium miniplates on a patient's bone"
            ${CMAKE_CURRENT_SOURCE_DIR}/man_help.sh
    DEPENDS platefit ${CMAKE_CURRENT_SOURCE_DIR}/man_help.sh
    VERBATIM
    COMMENT "Writing the man page from platefit's help")
  add_custom_target(platefit_man ALL DEPENDS ${man_page})
  install(FILES ${man_page} DESTINATION ${CMAKE_INSTALL_MANDIR}/man1)
else()
  message(WARNING "help2man not found (bash third_party/setup.sh installs it): no man page is built or installed")
endif()
