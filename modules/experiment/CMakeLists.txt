# One run: its configuration ([experiment], [output] and every section
# below), the closed loop (ExperimentSession), the stop rule, the run
# folder, the summary, the run's figures, the one stop signal and the one
# way a program is started (an argument vector, no shell).
tfservo_add_module(experiment
  SOURCES src/ExperimentOptions.cpp src/ExperimentConfig.cpp src/Experiment.cpp src/RunSummary.cpp
    src/OutputFolder.cpp src/Plots.cpp src/Template.cpp src/Program.cpp src/SignalStop.cpp src/KeyConditions.cpp
    src/Plant.cpp src/FeatureExtractor.cpp src/FeatureSource.cpp src/VisualTask.cpp
    src/RunAccumulator.cpp
  PUBLIC tfservo::robot_config tfservo::control_config tfservo::vision_config tfservo::render
    tfservo::record tfservo::viz tfservo::config mrpt::system nlohmann_json::nlohmann_json)
