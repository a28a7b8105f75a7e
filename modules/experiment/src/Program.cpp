#include "tfservo/experiment/Program.h"

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <stdexcept>

extern char** environ;

namespace tfservo::experiment
{
namespace
{
std::runtime_error systemError(const std::string& what, int error)
{
	return std::runtime_error(what + " (" + std::strerror(error) + ")");
}

/// The file actions of a child: stdout and stderr into `fd`, then `cwd`.
class ChildActions
{
   public:
	ChildActions(int fd, const std::string& cwd)
	{
		posix_spawn_file_actions_init(&actions_);
		posix_spawn_file_actions_adddup2(&actions_, fd, STDOUT_FILENO);
		posix_spawn_file_actions_adddup2(&actions_, fd, STDERR_FILENO);
		if (!cwd.empty()) posix_spawn_file_actions_addchdir_np(&actions_, cwd.c_str());
	}
	~ChildActions() { posix_spawn_file_actions_destroy(&actions_); }
	ChildActions(const ChildActions&) = delete;
	ChildActions& operator=(const ChildActions&) = delete;
	const posix_spawn_file_actions_t* get() const { return &actions_; }

   private:
	posix_spawn_file_actions_t actions_;
};
}  // namespace

ProgramResult runProgram(const std::vector<std::string>& argv, const std::string& cwd, const std::string& output_file)
{
	if (argv.empty()) throw std::invalid_argument("runProgram: no program to run");
	// Close-on-exec, so that no other child started meanwhile holds them.
	int pipe_fds[2] = {-1, -1};
	int out = -1;
	if (output_file.empty())
	{
		if (pipe2(pipe_fds, O_CLOEXEC) != 0) throw systemError("cannot start " + argv[0] + ": no pipe", errno);
		out = pipe_fds[1];
	}
	else
	{
		out = ::open(output_file.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC | O_NOFOLLOW, 0644);
		if (out < 0) throw systemError(output_file + ": cannot be written", errno);
	}
	std::vector<char*> args;
	for (const auto& a : argv) args.push_back(const_cast<char*>(a.c_str()));
	args.push_back(nullptr);
	pid_t pid = -1;
	// posix_spawnp, not fork: nothing runs in the child before exec, which is
	// safe in a process with threads (Python's) and duplicates no stdio buffer.
	const int spawned = [&] {
		const ChildActions actions(out, cwd);
		return posix_spawnp(&pid, args[0], actions.get(), nullptr, args.data(), environ);
	}();
	::close(out);
	ProgramResult r;
	if (spawned != 0)
	{
		if (pipe_fds[0] >= 0) ::close(pipe_fds[0]);
		r.exit_code = 127;
		r.output = "cannot start " + argv[0] + (cwd.empty() ? "" : " in " + cwd) + ": " + std::strerror(spawned);
		return r;
	}
	if (pipe_fds[0] >= 0)
	{
		char buf[4096];
		for (ssize_t n; (n = ::read(pipe_fds[0], buf, sizeof(buf))) != 0;)
		{
			if (n < 0 && errno == EINTR) continue;
			if (n < 0) break;
			r.output.append(buf, static_cast<std::size_t>(n));
		}
		::close(pipe_fds[0]);
	}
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

}  // namespace tfservo::experiment
