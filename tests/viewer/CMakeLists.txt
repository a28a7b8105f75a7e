# A tfservo rawlog opened in MRPT's RawLogViewer under Xvfb: no load error,
# a screenshot that is not blank (kept as rawlogviewer.png in this folder).
add_test(NAME viewer_rawlogviewer
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/rawlogviewer_test.sh
          $<TARGET_FILE:tfservo-run> ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR})
set_tests_properties(viewer_rawlogviewer PROPERTIES
  LABELS viewer
  RUN_SERIAL TRUE  # GUI timing: not beside other tests on a 2-core machine
  TIMEOUT 300)
# A run's .3Dscene opened in MRPT's SceneViewer3D under Xvfb: no load
# error, the scene's objects in the screenshot (sceneviewer.png here).
add_test(NAME viewer_sceneviewer
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/sceneviewer_test.sh
          $<TARGET_FILE:tfservo-run> ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR})
# tfservo-run --gui under Xvfb: a run that ends, one stopped by ESC (status
# interrupted, outputs complete, paced), a screenshot (liveview.png here).
add_test(NAME viewer_liveview
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/liveview_test.sh
          $<TARGET_FILE:tfservo-run> ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR})
set_tests_properties(viewer_sceneviewer viewer_liveview PROPERTIES
  LABELS viewer
  RUN_SERIAL TRUE
  TIMEOUT 300)
# tfservo-run --gui and an X server that answers late (one a script has
# just started) or never: taken within about 2 s, or refused after them.
add_test(NAME viewer_display_retry
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/display_retry_test.sh
          $<TARGET_FILE:tfservo-run> ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR})
set_tests_properties(viewer_display_retry PROPERTIES
  LABELS viewer
  RUN_SERIAL TRUE
  TIMEOUT 120)
