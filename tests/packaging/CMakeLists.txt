# The Debian package end to end: packaging/build-deb.sh (with lintian), then
# apt-get install, tfservo-run from /usr/bin on the installed paper INI, and
# purge. Root only (apt-get): skipped otherwise, and where apt is missing.
# It builds with 2 jobs and holds the dpkg lock: PROCESSORS 2 keeps other
# tests off the cores while it runs under `ctest -j2`.
add_test(NAME packaging_deb
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/packaging_test.sh
          ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR})
set_tests_properties(packaging_deb PROPERTIES
  LABELS packaging
  SKIP_RETURN_CODE 77
  PROCESSORS 2
  RESOURCE_LOCK dpkg
  TIMEOUT 1800)
