# What include paths cannot hold (tests/lint/lint.py): the arrows between
# the modules, the controller on Eigen alone, TCLAP in the commands only, a
# campaign module that never forks or signals, nothing test-only installed,
# the architecture's module table, no shell line, no robot kind decided
# outside modules/robot, and the format of the whole tree; then the check
# of the check, on a copy of the tree with one violation of each check
# planted at a time.
add_test(NAME lint COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/lint.py ${PROJECT_SOURCE_DIR})
add_test(NAME lint_selftest
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/selftest.sh ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/selftest)
set_tests_properties(lint lint_selftest PROPERTIES LABELS lint)
