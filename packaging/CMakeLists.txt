# What `cmake --install` puts in place and `cpack -G DEB` packs (README,
# "Installing"): the program; its desktop entry; the MIME types of plans and of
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

# The Debian package: `cpack -G DEB` in the build folder writes
# platefit_<version>_<arch>.deb. Its Depends are derived by dpkg-shlibdeps from
# the libraries the program links, so they name runtime packages, never -dev ones.
set(PLATEFIT_PACKAGE_MAINTAINER "platefit developers <platefit@example.invalid>"
    CACHE STRING "The Maintainer field of the Debian package")
set(CPACK_PACKAGE_NAME platefit)
set(CPACK_PACKAGE_VERSION ${PROJECT_VERSION})
set(CPACK_PACKAGE_CONTACT ${PLATEFIT_PACKAGE_MAINTAINER})
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "pre-planning of facial-surgery titanium miniplates")
string(CONCAT CPACK_PACKAGE_DESCRIPTION
    "Open a patient's bone surface (STL, OBJ) or CT volume (NRRD, NIfTI, MetaImage, INR, DICOM), "
    "place commercially available miniplates on it, see them bent to the bone with their fit "
    "measured, and export them as STL for 3D printing. A command line runs the same planning "
    "without a window.")
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
set(CPACK_STRIP_FILES ON)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_SECTION science)
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
# Read at run time, not linked: the viewer's font (ImGui's own without it).
# GL and Mesa's EGL come with libglfw3 and libegl1, which depend on them.
set(CPACK_DEBIAN_PACKAGE_RECOMMENDS fonts-dejavu-core)
include(CPack)
