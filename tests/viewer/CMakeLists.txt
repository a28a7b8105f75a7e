# A tfservo rawlog opened in MRPT's RawLogViewer under Xvfb: no load error,
# a screenshot that is not blank (kept as rawlogviewer.png in this folder).
add_test(NAME viewer_rawlogviewer
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/rawlogviewer_test.sh
          $<TARGET_FILE:tfservo-run> ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR})
set_tests_properties(viewer_rawlogviewer PROPERTIES
  LABELS viewer
  RUN_SERIAL TRUE  # GUI timing: not beside other tests on a 2-core machine
  TIMEOUT 300)
