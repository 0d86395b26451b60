# The Debian package as a user gets it: built by cpack from the release build, unpacked with
# dpkg -x into a fresh folder, its files checked and its programs run from there
# (package-test.sh says what is checked). Needs dpkg-dev; lintian and desktop-file-validate
# when present (scripts/setup.sh installs them).
add_test(NAME package_deb
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/package-test.sh ${PROJECT_BINARY_DIR}
    ${PROJECT_SOURCE_DIR})
set_tests_properties(package_deb PROPERTIES LABELS "package" TIMEOUT 600)
