#pragma once
/// What every tfservo command shares: the one place that turns errors into
/// exit codes, and the main() of a command's App class.

#include <functional>
#include <type_traits>

namespace tfservo::cli
{
/// The program must end before doing its work: --help or --version (code
/// 0) or a bad command line, already explained on the console (code 2).
struct ExitRequest
{
	int code;
};

/// Runs `body` and returns its exit code; an ExitRequest gives its code, a
/// config::ConfigError (bad input: nothing was created) one line
/// "<program>: <message>" on stderr and 2, any other exception (a run that
/// failed, e.g. a write error) one line "<program>: error: <message>" and 1.
int guardedMain(const char* program, const std::function<int()>& body);

/// A command as a class, in the mrpt::apps style: initialize() parses the
/// command line and checks all of its input, creating nothing before it
/// succeeds (config::ConfigError: exit code 2; ExitRequest); run() does the
/// work and returns the exit code.
class Command
{
   public:
	virtual ~Command() = default;
	virtual void initialize(int argc, const char** argv) = 0;
	virtual int run() = 0;
};

/// The main() of a command: its App class (a Command) under guardedMain.
template <class App>
int runApp(const char* program, int argc, char** argv)
{
	static_assert(std::is_base_of_v<Command, App>);
	return guardedMain(program, [&] {
		App app;
		app.initialize(argc, const_cast<const char**>(argv));
		return app.run();
	});
}

}  // namespace tfservo::cli
