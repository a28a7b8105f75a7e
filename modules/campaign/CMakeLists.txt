# Many runs on paper: the plan, the run records and the on-disk contracts of
# run folders and runs.jsonl, the statistics and the reports. It never
# forks, signals or spawns (the lint test holds it to that): the executors
# do.
tfservo_add_module(campaign
  SOURCES src/CampaignPlan.cpp src/RunStore.cpp src/CampaignStatistics.cpp
    src/CampaignFigures.cpp src/Report.cpp src/MarkdownReport.cpp src/HtmlReport.cpp src/CampaignReport.cpp
    src/RandomStarts.cpp
  PUBLIC tfservo::experiment
  PRIVATE nlohmann_json::nlohmann_json)
