#pragma once
/// Where a run writes. The policy (docs/experiments.md, --help): an output
/// folder may be reused; before a run, tfservo removes from it what a run
/// writes (runOutputs), so that no file of an earlier run is left beside
/// the new ones; any other file is kept; a symlink of those names is
/// removed, never written through.

#include <string>
#include <vector>

namespace tfservo::experiment
{
/// Checks, before anything is created, that `dir` can be the output
/// folder: an existing folder (or a link to one) this process can write, or
/// a path whose missing part it can create (every name at most 255 bytes,
/// the deepest existing ancestor a writable folder). Throws
/// config::ConfigError naming `option` (e.g. "--out") and why: bad input,
/// exit code 2.
void checkOutputFolder(const std::string& dir, const std::string& option);

/// The entries a run named `name` writes in its folder: effective.ini,
/// trace.csv, summary.json, <name>.rawlog, <name>_Images/, <name>.3Dscene,
/// plots/ and the
/// temporary files of their atomic writes.
std::vector<std::string> runOutputs(const std::string& name);

/// Creates the run folder `dir` and removes the runOutputs of `name` from
/// it, and those of the earlier run whose effective.ini is there.
void prepareRunFolder(const std::string& dir, const std::string& name);

/// One writer per output folder: while it lives, it holds an exclusive
/// lock on DIR/.tfservo.lock (an open file description's lock, which the
/// kernel releases when the process ends, however it ends, and which the
/// processes it forks do not hold), and the file holds its pid. Taken
/// before anything else is written in `dir` (created if missing): a second
/// writer into the same folder, another tfservo-run or tfservo-campaign or
/// a second OutputLock of the same process, is refused before it writes,
/// config::ConfigError naming `option` and the holder's pid (bad input,
/// exit code 2).
class OutputLock
{
   public:
	OutputLock(const std::string& dir, const std::string& option);
	~OutputLock();
	OutputLock(const OutputLock&) = delete;
	OutputLock& operator=(const OutputLock&) = delete;

	/// The lock file's name in an output folder.
	static constexpr const char* kFile = ".tfservo.lock";

   private:
	int fd_ = -1;
};

}  // namespace tfservo::experiment
