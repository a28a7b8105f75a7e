# report.html in a real browser: Debian's chromium, headless, driven over
# the DevTools protocol by tests/browser/cdp.py (Python's standard library
# alone), against campaigns the build tree's tfservo-campaign runs. Label
# "browser", part of `make test`.
# Debian's python3 (its pytest and matplotlib), as the top level chose it.
if(NOT Python3_EXECUTABLE)
  set(Python3_EXECUTABLE /usr/bin/python3)
endif()
add_test(NAME browser_report
  COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/test_report.py
  WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
set_tests_properties(browser_report PROPERTIES
  ENVIRONMENT "TFSERVO_RUN=$<TARGET_FILE:tfservo-run>;TFSERVO_CAMPAIGN=$<TARGET_FILE:tfservo-campaign>;MPLBACKEND=Agg;PYTHONDONTWRITEBYTECODE=1"
  LABELS browser TIMEOUT 600)
