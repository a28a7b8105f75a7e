# Many runs in processes (modules/executors): campaigns through
# tfservo-campaign (the process pool, resume, signals), at scale (paired
# starts, summary-only workers, resume from runs.jsonl, crashes injected
# through CampaignOptions::before_run, the Slurm slices by hand), resume
# that checks what it reuses and the bounds on a campaign's sizes; the
# backends' registry, and a second cluster engine of the tests' own
# (local_array_engine.cpp: tfservo-campaign with a "local-array" backend,
# its submitter alone over the cluster core).
tfservo_add_test(test_campaign.cpp LIBS tfservo::executors nlohmann_json::nlohmann_json)
target_compile_definitions(test_executors_campaign PRIVATE
  TFSERVO_CAMPAIGN_EXE="$<TARGET_FILE:tfservo-campaign>"
  TFSERVO_PLOT_EXE="$<TARGET_FILE:tfservo-plot>"
  TFSERVO_RUN_EXE="$<TARGET_FILE:tfservo-run>")
add_dependencies(test_executors_campaign tfservo-campaign tfservo-plot tfservo-run)
tfservo_add_test(test_campaign_scale.cpp LIBS tfservo::executors nlohmann_json::nlohmann_json)
target_compile_definitions(test_executors_campaign_scale PRIVATE
  TFSERVO_CAMPAIGN_EXE="$<TARGET_FILE:tfservo-campaign>")
add_dependencies(test_executors_campaign_scale tfservo-campaign)
tfservo_add_test(test_campaign_resume.cpp LIBS tfservo::executors nlohmann_json::nlohmann_json)
target_compile_definitions(test_executors_campaign_resume PRIVATE
  TFSERVO_CAMPAIGN_EXE="$<TARGET_FILE:tfservo-campaign>")
add_dependencies(test_executors_campaign_resume tfservo-campaign)
add_executable(tfservo-campaign-local-array local_array_engine.cpp)
target_link_libraries(tfservo-campaign-local-array PRIVATE tfservo::cli tfservo_warnings)
tfservo_add_test(test_backends.cpp LIBS tfservo::executors nlohmann_json::nlohmann_json)
target_compile_definitions(test_executors_backends PRIVATE
  TFSERVO_CAMPAIGN_EXE="$<TARGET_FILE:tfservo-campaign>"
  TFSERVO_LOCAL_ARRAY_EXE="$<TARGET_FILE:tfservo-campaign-local-array>")
add_dependencies(test_executors_backends tfservo-campaign tfservo-campaign-local-array)
