#pragma once
/// The POSIX pieces every executor shares, private to this module: whole
/// reads and writes on pipes, how a child process ended, and the set-up of a
/// run's child process. Programs (Slurm's commands) are run through
/// experiment::runProgram, with an argument vector.

#include <tfservo/experiment/Program.h>

#include <poll.h>
#include <sys/types.h>

#include <cstddef>
#include <string>
#include <vector>

namespace tfservo::executors
{
/// Writes or reads exactly `size` bytes, retrying after signals; false on
/// an error or an end of file first.
bool writeAll(int fd, const char* data, std::size_t size);
bool readAll(int fd, char* data, std::size_t size);

using experiment::ProgramResult;
using experiment::runProgram;
using experiment::waitForEnd;

/// Why a child ended, from its waitpid status, as a run's error says it:
/// "crashed: <signal name>", or "failed: <what>" with `failure` saying what
/// (e.g. the last line of its log) for an exit code other than 0.
std::string endReason(int status, const std::string& failure);

/// fork(), after flushing every stdio stream (so that nothing buffered is
/// written twice); throws std::runtime_error when it fails.
pid_t forkChecked();

/// In a run's child process: it dies with the campaign (PR_SET_PDEATHSIG),
/// so that a killed campaign leaves no orphan run.
void dieWithParent();

/// The descriptors `fd_of(child)` of `children`, in their order, waited on
/// for up to 100 ms; empty when none is readable. A signal (a stop) ends the
/// wait early: poll is never restarted.
template <class Children, class FdOf>
std::vector<pollfd> awaitReadable(const Children& children, FdOf fd_of)
{
	std::vector<pollfd> fds;
	for (const auto& child : children) fds.push_back({fd_of(child), POLLIN, 0});
	if (::poll(fds.data(), fds.size(), 100) <= 0) fds.clear();
	return fds;
}

/// A record found unusable by --resume (RunStore's warning), on stderr.
void warnOfRecord(const std::string& why);

}  // namespace tfservo::executors
