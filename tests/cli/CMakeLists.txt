# The commands (modules/cli): tfservo-run end to end (CLI, rawlog,
# reproducibility, bad input, faults, stops), every command's bad command
# line and tfservo-gantry's sections, tfservo-target's printed targets
# decoded back (libapriltag) at their physical size, rasterized by
# rsvg-convert and pdftoppm, and the bash completion of every command.
tfservo_add_test(test_run.cpp LIBS tfservo::cli nlohmann_json::nlohmann_json)
target_compile_definitions(test_cli_run PRIVATE TFSERVO_RUN_EXE="$<TARGET_FILE:tfservo-run>")
add_dependencies(test_cli_run tfservo-run)
tfservo_add_test(test_target.cpp LIBS apriltag::apriltag opencv_core opencv_imgcodecs)
target_compile_definitions(test_cli_target PRIVATE TFSERVO_TARGET_EXE="$<TARGET_FILE:tfservo-target>")
add_dependencies(test_cli_target tfservo-target)
tfservo_add_test(test_commands.cpp)
target_compile_definitions(test_cli_commands PRIVATE
  TFSERVO_RUN_EXE="$<TARGET_FILE:tfservo-run>"
  TFSERVO_CAMPAIGN_EXE="$<TARGET_FILE:tfservo-campaign>"
  TFSERVO_PLOT_EXE="$<TARGET_FILE:tfservo-plot>"
  TFSERVO_TARGET_EXE="$<TARGET_FILE:tfservo-target>"
  TFSERVO_GANTRY_EXE="$<TARGET_FILE:tfservo-gantry>")
add_dependencies(test_cli_commands tfservo-run tfservo-campaign tfservo-plot tfservo-target tfservo-gantry)
get_property(commands GLOBAL PROPERTY TFSERVO_COMMANDS)
set(command_files "")
foreach(command IN LISTS commands)
  list(APPEND command_files $<TARGET_FILE:${command}>)
endforeach()
add_test(NAME bash_completion
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/completion_test.sh
          ${PROJECT_SOURCE_DIR}/share/bash-completion/completions/tfservo ${command_files})
set_tests_properties(bash_completion PROPERTIES LABELS unit)
# A unit test of every command: they are built with the unit tests
# (make test-sanitize builds those alone).
add_dependencies(tfservo_unit_tests ${commands})
