#include "posix.h"

#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <stdexcept>

namespace tfservo::executors
{
namespace
{
/// Moves exactly `size` bytes through `io` (::read or ::write), retrying
/// after signals; false on an error or an end of file first.
template <class Byte, class Io>
bool transferAll(int fd, Byte* data, std::size_t size, Io io)
{
	while (size > 0)
	{
		const ssize_t n = io(fd, data, size);
		if (n < 0 && errno == EINTR) continue;
		if (n <= 0) return false;
		data += n;
		size -= static_cast<std::size_t>(n);
	}
	return true;
}
}  // namespace

bool writeAll(int fd, const char* data, std::size_t size) { return transferAll(fd, data, size, ::write); }

bool readAll(int fd, char* data, std::size_t size) { return transferAll(fd, data, size, ::read); }

pid_t forkChecked()
{
	std::fflush(nullptr);
	const pid_t pid = fork();
	if (pid < 0) throw std::runtime_error(std::string("fork failed: ") + std::strerror(errno));
	return pid;
}

void dieWithParent() { prctl(PR_SET_PDEATHSIG, SIGKILL); }

ProgramResult runProgram(const std::vector<std::string>& argv, const std::string& cwd)
{
	int out[2];
	if (pipe(out) != 0) throw std::runtime_error(std::string("pipe failed: ") + std::strerror(errno));
	const pid_t pid = forkChecked();
	if (pid == 0)
	{
		dup2(out[1], STDOUT_FILENO);
		dup2(out[1], STDERR_FILENO);
		::close(out[0]);
		::close(out[1]);
		if (!cwd.empty() && chdir(cwd.c_str()) != 0) _exit(126);
		std::vector<char*> args;
		for (const auto& a : argv) args.push_back(const_cast<char*>(a.c_str()));
		args.push_back(nullptr);
		execvp(args[0], args.data());
		std::fprintf(stderr, "%s: %s\n", args[0], std::strerror(errno));
		_exit(127);
	}
	::close(out[1]);
	ProgramResult r;
	char buf[4096];
	for (ssize_t n; (n = ::read(out[0], buf, sizeof(buf))) != 0;)
	{
		if (n < 0 && errno == EINTR) continue;
		if (n < 0) break;
		r.output.append(buf, static_cast<std::size_t>(n));
	}
	::close(out[0]);
	const int status = waitForEnd(pid);
	r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
	return r;
}

int waitForEnd(pid_t pid)
{
	int status = 0;
	while (waitpid(pid, &status, 0) < 0 && errno == EINTR)
	{}
	return status;
}

std::string endReason(int status, const std::string& failure)
{
	if (WIFSIGNALED(status)) return std::string("crashed: ") + strsignal(WTERMSIG(status));
	return "failed: " + failure;
}

void warnOfRecord(const std::string& why) { std::fprintf(stderr, "tfservo-campaign: warning: %s\n", why.c_str()); }

}  // namespace tfservo::executors
