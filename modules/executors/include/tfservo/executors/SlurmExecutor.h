#pragma once
/// Slurm's part of the cluster core (ClusterExecutor.h): Slurm is used
/// through its commands only (sinfo, sbatch, squeue, scontrol, scancel; no
/// accounting database, so no sacct). Besides the core's files, DIR/slurm/
/// holds its two job scripts:
///   campaign.sbatch  the job array: task t runs its slice by
///                    `tfservo-campaign --cluster-task DIR` with the task's CPUs;
///   collect.sbatch   the collect job, after the whole array (afterany):
///                    `tfservo-campaign --collect DIR`.

#include <tfservo/executors/ClusterExecutor.h>

#include <memory>
#include <string>
#include <vector>

namespace tfservo::executors
{
struct SlurmOptions
{
	std::string partition;	///< #SBATCH --partition; empty: the cluster's default
	std::vector<std::string> sbatch_args;  ///< more #SBATCH lines of both jobs
};

/// Slurm's engine. config::ConfigError, before anything is written, when
/// the partition or an sbatch argument holds a control character (a line
/// break would start a command of the job scripts).
std::unique_ptr<ClusterEngine> makeSlurmEngine(const SlurmOptions& slurm);

/// The registry's "slurm": --slurm-partition P, --slurm-sbatch-arg ARG...,
/// and the core's --slurm-array-size N and --wait.
ExecutorEntry slurmExecutorEntry();

}  // namespace tfservo::executors
