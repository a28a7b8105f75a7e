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

std::string endReason(int status, const std::string& failure)
{
	if (WIFSIGNALED(status)) return std::string("crashed: ") + strsignal(WTERMSIG(status));
	return "failed: " + failure;
}

void warnOfRecord(const std::string& why) { std::fprintf(stderr, "tfservo-campaign: warning: %s\n", why.c_str()); }

}  // namespace tfservo::executors
