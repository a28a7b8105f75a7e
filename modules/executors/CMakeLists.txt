# Many runs in processes, behind one interface (Executor.h) and its
# registry: the local process pool, the worker pool, the cluster core and
# its Slurm engine, the progress display, and runCampaign, the one entry;
# the POSIX helpers they share (pipes, child processes, exit statuses) are
# private to it.
tfservo_add_module(executors
  SOURCES src/Executor.cpp src/LocalExecutor.cpp src/WorkerPool.cpp src/ClusterExecutor.cpp
    src/SlurmExecutor.cpp src/Progress.cpp src/Campaign.cpp src/posix.cpp
  PUBLIC tfservo::campaign
  PRIVATE nlohmann_json::nlohmann_json)
