# The paper's traces stay bit for bit what they were: every ini/paper/*.ini
# and ini/paper-guessed/*.ini in both feature sources, trace.csv and
# summary.json hashed against paper_traces.sha256 (re-recorded only when an
# issue changes them on purpose).
add_test(NAME invariance_paper_traces
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/paper_traces.sh
          $<TARGET_FILE:tfservo-run> ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/work)
set_tests_properties(invariance_paper_traces PROPERTIES LABELS invariance TIMEOUT 1200)
