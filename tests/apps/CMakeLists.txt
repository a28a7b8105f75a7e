# The paper's experiments end to end, through the library (outcomes) and
# through the tfservo-run executable (CLI, rawlog, reproducibility, bad input).
tfservo_add_test(test_paper_experiments
  SOURCES test_paper_experiments.cpp
  LIBS tfservo::apps)
# The strategies after the paper (ini/strategies/) in closed loop.
tfservo_add_test(test_strategies
  SOURCES test_strategies.cpp
  LIBS tfservo::apps)
tfservo_add_test(test_run_cli
  SOURCES test_run_cli.cpp
  LIBS tfservo::apps nlohmann_json::nlohmann_json)
target_compile_definitions(test_run_cli PRIVATE
  TFSERVO_RUN_EXE="$<TARGET_FILE:tfservo-run>")
add_dependencies(test_run_cli tfservo-run)
tfservo_add_test(test_campaign
  SOURCES test_campaign.cpp
  LIBS tfservo::apps nlohmann_json::nlohmann_json)
target_compile_definitions(test_campaign PRIVATE
  TFSERVO_CAMPAIGN_EXE="$<TARGET_FILE:tfservo-campaign>"
  TFSERVO_PLOT_EXE="$<TARGET_FILE:tfservo-plot>"
  TFSERVO_RUN_EXE="$<TARGET_FILE:tfservo-run>")
add_dependencies(test_campaign tfservo-campaign tfservo-plot tfservo-run)
# summary.json: valid JSON whatever it holds, and the campaign's record.
tfservo_add_test(test_summary
  SOURCES test_summary.cpp
  LIBS tfservo::apps nlohmann_json::nlohmann_json)
tfservo_add_test(test_enum_names
  SOURCES test_enum_names.cpp
  LIBS tfservo::apps)
tfservo_add_test(test_experiment_docs
  SOURCES test_experiment_docs.cpp
  LIBS tfservo::apps)
tfservo_add_test(test_stop_rule
  SOURCES test_stop_rule.cpp
  LIBS tfservo::apps)
# tfservo-target: the printed targets decode back (libapriltag) at their
# physical size, rasterized by rsvg-convert and pdftoppm.
tfservo_add_test(test_target
  SOURCES test_target.cpp
  LIBS apriltag::apriltag opencv_core opencv_imgcodecs)
target_compile_definitions(test_target PRIVATE
  TFSERVO_TARGET_EXE="$<TARGET_FILE:tfservo-target>")
add_dependencies(test_target tfservo-target)
# The bash completion of every command.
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
# Campaigns at scale: paired starts, summary-only workers, resume from
# runs.jsonl, crashes, the Slurm slices by hand; and the statistics.
tfservo_add_test(test_campaign_scale
  SOURCES test_campaign_scale.cpp
  LIBS tfservo::apps nlohmann_json::nlohmann_json)
target_compile_definitions(test_campaign_scale PRIVATE
  TFSERVO_CAMPAIGN_EXE="$<TARGET_FILE:tfservo-campaign>")
add_dependencies(test_campaign_scale tfservo-campaign)
tfservo_add_test(test_campaign_statistics
  SOURCES test_campaign_statistics.cpp
  LIBS tfservo::apps)
target_compile_definitions(test_campaign_statistics PRIVATE
  TFSERVO_RUN_EXE="$<TARGET_FILE:tfservo-run>")
add_dependencies(test_campaign_statistics tfservo-run)
