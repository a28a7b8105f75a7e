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
