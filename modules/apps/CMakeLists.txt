# The experiment and campaign applications as library classes (the
# mrpt::apps pattern); apps/<exe>/main.cpp only calls them.
tfservo_add_module(apps
  SOURCES src/ExperimentOptions.cpp src/ExperimentConfig.cpp
    src/Experiment.cpp src/RunApp.cpp src/Plots.cpp src/CampaignPlan.cpp
    src/RunRecord.cpp src/SignalStop.cpp src/Progress.cpp src/LocalExecutor.cpp
    src/WorkerPool.cpp src/CampaignStatistics.cpp src/SlurmExecutor.cpp
    src/CampaignReport.cpp src/Campaign.cpp src/CampaignApp.cpp src/cli.cpp
    src/OutputFolder.cpp
  PUBLIC tfservo::robot_config tfservo::control_config tfservo::vision_config
    tfservo::record tfservo::viz tfservo::config mrpt::system
  PRIVATE nlohmann_json::nlohmann_json
  FIND mrpt-system "nlohmann_json 3")
# TCLAP (cli.h) has no CMake target: its Debian path (libmrpt-tclap-dev) is
# exported as it is.
target_include_directories(tfservo_apps SYSTEM PUBLIC ${TCLAP_INCLUDE_DIR})
target_compile_definitions(tfservo_apps PRIVATE
  TFSERVO_VERSION="${PROJECT_VERSION}")
# The faults on purpose of TestHooks.h, in a build with the tests only.
if(TFSERVO_BUILD_TESTS)
  target_compile_definitions(tfservo_apps PRIVATE TFSERVO_TEST_HOOKS)
endif()
