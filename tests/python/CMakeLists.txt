# The Python package's tests (pytest, Debian's python3-pytest), one ctest
# entry per file, label "python", against the build tree's package
# (build/python) and commands (test_user_text.py: hostile user text against
# every file format it reaches). With ViSP, the controller's test reads the
# ViSP cross-check's cases (tests/control/controller_cases.h).
if(NOT TFSERVO_BUILD_PYTHON)
  return()
endif()
set(python_test_env
  PYTHONPATH=${PROJECT_BINARY_DIR}/python
  TFSERVO_SOURCE_DIR=${PROJECT_SOURCE_DIR}
  TFSERVO_RUN=$<TARGET_FILE:tfservo-run>
  TFSERVO_CAMPAIGN=$<TARGET_FILE:tfservo-campaign>
  TFSERVO_PLOT=$<TARGET_FILE:tfservo-plot>
  MPLBACKEND=Agg
  PYTHONDONTWRITEBYTECODE=1)
if(TARGET test_control_visp_servo)
  list(APPEND python_test_env TFSERVO_VISP_SERVO_TEST=$<TARGET_FILE:test_control_visp_servo>)
endif()
foreach(name IN ITEMS runs controller robots campaigns errors leaks examples hostile user_text)
  add_test(NAME python_${name}
    COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/test_${name}.py
    WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
  set_tests_properties(python_${name} PROPERTIES ENVIRONMENT "${python_test_env}" LABELS python TIMEOUT 900)
endforeach()
