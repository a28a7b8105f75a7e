#pragma once
/// What every tfservo command shares: TCLAP parsing that tells --help from
/// a bad command line, and the one place that turns errors into exit codes.

#include <mrpt/3rdparty/tclap/CmdLine.h>

#include <functional>
#include <string>

namespace tfservo::apps
{
/// The program must end before doing its work: --help or --version (code
/// 0) or a bad command line, already explained on the console by TCLAP
/// (code 2).
struct ExitRequest
{
	int code;
};

/// `s` as one word of a POSIX shell command line: as it is when it is
/// made of characters no shell treats specially, else in single quotes.
std::string shellWord(const std::string& s);

/// tfservo's version, for --version.
const char* version();

/// TCLAP's parse, mapped to ExitRequest.
void parseCommandLine(TCLAP::CmdLine& cmd, int argc, const char** argv);

/// Runs `body` and returns its exit code; an ExitRequest gives its code, a
/// config::ConfigError (bad input: nothing was created) one line
/// "<program>: <message>" on stderr and 2, any other exception (a run that
/// failed, e.g. a write error) one line "<program>: error: <message>" and 1.
int guardedMain(const char* program, const std::function<int()>& body);

}  // namespace tfservo::apps
