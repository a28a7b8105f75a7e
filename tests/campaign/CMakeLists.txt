# Many runs on paper (modules/campaign): the statistics against closed forms
# and their rerun commands run for real.
tfservo_add_test(test_statistics.cpp LIBS tfservo::campaign)
target_compile_definitions(test_campaign_statistics PRIVATE TFSERVO_RUN_EXE="$<TARGET_FILE:tfservo-run>")
add_dependencies(test_campaign_statistics tfservo-run)
tfservo_add_test(test_random_starts.cpp LIBS tfservo::campaign)
tfservo_add_test(test_report.cpp LIBS tfservo::campaign)
