#pragma once
/// Another program run as a child process from an argument vector, never
/// from a shell line: its words reach it as they are, whatever they hold
/// (spaces, quotes, `$(...)`, backquotes), and no shell is started. The one
/// way tfservo starts a program (gnuplot, Slurm's commands).

#include <sys/types.h>

#include <string>
#include <vector>

namespace tfservo::experiment
{
/// How a program ended and what it printed.
struct ProgramResult
{
	/// Its exit code; 128 + the signal that ended it; 127 when it could not
	/// be started (`output` says why).
	int exit_code = -1;
	/// Its stdout and stderr, when they were captured.
	std::string output;
};

/// Runs argv[0] (looked up on PATH unless it holds a '/') with the words of
/// argv, in `cwd` (empty: this process's), and waits for it to end. Its
/// stdout and stderr are captured into the result's `output`, or, when
/// `output_file` is given, written to that file (created or emptied; a
/// symlink there is refused). Throws std::runtime_error when no child can be
/// started (no pipe, no process) or `output_file` cannot be opened.
ProgramResult runProgram(
	const std::vector<std::string>& argv, const std::string& cwd = "", const std::string& output_file = "");

/// Waits for the child `pid` to end, retrying after signals; its waitpid status.
int waitForEnd(pid_t pid);

}  // namespace tfservo::experiment
