# Installation (cmake --install, GNU layout) and the Debian package (cpack -G DEB).
# Installed: the three programs, the shipped models with their simulated sample log and
# balancing calibrations, the
# translations (src/workbench), the menu entry, icons and file types (packaging/), man pages and
# bash completion generated from the CLI's help, and the Debian copyright and changelog. No
# static library and no test program is installed. Dependencies come from dpkg-shlibdeps on the
# installed programs, i.e. from the Debian 12 packages the build linked against.

set(ROTORTWIN_PACKAGE_CONTACT "RotorTwin developers <rotortwin-dev@example.org>"
  CACHE STRING "Maintainer of the Debian package (name <address>)")
set(rotortwin_share ${CMAKE_INSTALL_DATADIR}/rotortwin)

set(rotortwin_programs rotortwin-cli rotortwin-bench)
if(TARGET rotortwin)
  list(APPEND rotortwin_programs rotortwin)
endif()
install(TARGETS ${rotortwin_programs} RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

file(GLOB rotortwin_models ${PROJECT_SOURCE_DIR}/models/*.rotor.json
  ${PROJECT_SOURCE_DIR}/models/*.balancing.json
  ${PROJECT_SOURCE_DIR}/models/*-simulated-sample.csv)
install(FILES ${rotortwin_models} DESTINATION ${rotortwin_share}/models)
# The measurements a shipped model names (its `measurements` field), with their licence.
install(DIRECTORY ${PROJECT_SOURCE_DIR}/models/rk4-unbalance-campaign
  DESTINATION ${rotortwin_share}/models)

# Man pages, bash completion and the changelog, made at build time (cmake/GenerateDocs.cmake).
set(rotortwin_generated ${PROJECT_BINARY_DIR}/generated-docs)
add_custom_command(OUTPUT ${rotortwin_generated}/stamp
  COMMAND ${CMAKE_COMMAND} -DCLI=$<TARGET_FILE:rotortwin-cli> -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
    -DOUT_DIR=${rotortwin_generated} -DVERSION=${PROJECT_VERSION}
    -DCONTACT=${ROTORTWIN_PACKAGE_CONTACT} -P ${PROJECT_SOURCE_DIR}/cmake/GenerateDocs.cmake
  DEPENDS rotortwin-cli ${PROJECT_SOURCE_DIR}/cmake/GenerateDocs.cmake
    ${PROJECT_SOURCE_DIR}/packaging/rotortwin.1.in
    ${PROJECT_SOURCE_DIR}/packaging/rotortwin-bench.1.in
    ${PROJECT_SOURCE_DIR}/packaging/changelog.in
  COMMENT "Man pages and bash completion from rotortwin-cli's help"
  VERBATIM)
add_custom_target(rotortwin_docs ALL DEPENDS ${rotortwin_generated}/stamp)
install(DIRECTORY ${rotortwin_generated}/man/ DESTINATION ${CMAKE_INSTALL_MANDIR}/man1
  FILES_MATCHING PATTERN "*.1.gz")
install(FILES ${rotortwin_generated}/completion/rotortwin-cli
  DESTINATION ${CMAKE_INSTALL_DATADIR}/bash-completion/completions)
install(FILES ${PROJECT_SOURCE_DIR}/packaging/copyright ${rotortwin_generated}/doc/changelog.gz
  ${PROJECT_SOURCE_DIR}/README.md ${PROJECT_SOURCE_DIR}/docs/model-format.md
  DESTINATION ${CMAKE_INSTALL_DATADIR}/doc/rotortwin)

if(TARGET rotortwin)
  install(FILES ${PROJECT_SOURCE_DIR}/packaging/rotortwin.desktop
    DESTINATION ${CMAKE_INSTALL_DATADIR}/applications)
  install(FILES ${PROJECT_SOURCE_DIR}/packaging/rotortwin.xml
    DESTINATION ${CMAKE_INSTALL_DATADIR}/mime/packages)
  install(FILES ${PROJECT_SOURCE_DIR}/resources/icons/rotortwin.svg
    DESTINATION ${CMAKE_INSTALL_DATADIR}/icons/hicolor/scalable/apps)
  install(FILES ${PROJECT_SOURCE_DIR}/packaging/icons/application-x-rotortwin-model.svg
    ${PROJECT_SOURCE_DIR}/packaging/icons/application-x-rotortwin-project.svg
    DESTINATION ${CMAKE_INSTALL_DATADIR}/icons/hicolor/scalable/mimetypes)
endif()

# The Debian package. Menu, MIME and icon caches are refreshed by the triggers of
# desktop-file-utils, shared-mime-info and hicolor-icon-theme: no maintainer scripts.
set(CPACK_GENERATOR DEB)
set(CPACK_PACKAGE_NAME rotortwin)
set(CPACK_PACKAGE_VENDOR "RotorTwin developers")
set(CPACK_PACKAGE_CONTACT ${ROTORTWIN_PACKAGE_CONTACT})
set(CPACK_PACKAGE_VERSION ${PROJECT_VERSION})
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "digital-twin workbench for rotor test rigs")
# The long description; CPack puts the summary above it and indents it (an empty line becomes
# the " ." paragraph break).
set(CPACK_DEBIAN_PACKAGE_DESCRIPTION
  "RotorTwin imports rig logs (CSV/TSV, MATLAB .mat, LabVIEW .lvm, UFF 58,
WAV), identifies modes from hammer tests, builds a Timoshenko finite-element
rotor model, simulates it (modes, Campbell diagram, critical speeds,
unbalance response, time response with speed control), compares it with the
measurement, fits it, and finds and explains faults.

The package holds the desktop workbench (rotortwin), the command line
(rotortwin-cli), the speed benchmarks (rotortwin-bench) and models of the
Bently Nevada RK 4 rotor kit.")
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_SECTION science)
set(CPACK_DEBIAN_PACKAGE_PRIORITY optional)
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
# Plugins loaded at run time are not seen by dpkg-shlibdeps; the ones used come with the libraries
# it finds: the X11 platform plugin with libqt6gui6, the SVG icon engine with libqt6svg6.
set(CPACK_DEBIAN_PACKAGE_CONTROL_STRICT_PERMISSION ON)
set(CPACK_STRIP_FILES ON)
set(CPACK_SOURCE_IGNORE_FILES /build/ /\\.git/)
include(CPack)
