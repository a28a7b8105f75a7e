#pragma once
/// Scratch folders, files and shell commands for the tests that run whole
/// experiments and commands (tests/support: shared by every test folder).

#include <chrono>
#include <filesystem>
#include <fstream>
#include <string>
#include <thread>
#include <vector>

namespace tfservo::test
{
namespace fs = std::filesystem;

/// Polls `ready` every `period` until it holds or `timeout` has passed (the
/// test then finds out what did not happen); returns whether it held.
template <class Ready>
bool waitUntil(Ready ready, std::chrono::milliseconds timeout, std::chrono::milliseconds period)
{
	const auto deadline = std::chrono::steady_clock::now() + timeout;
	while (!ready())
	{
		if (std::chrono::steady_clock::now() >= deadline) return false;
		std::this_thread::sleep_for(period);
	}
	return true;
}

/// `name` in a per-process scratch folder, removed when the tests end.
fs::path scratch(const std::string& name);

/// ini/paper/<name>.ini of the source tree.
std::string paperIni(const std::string& name);

std::string readFile(const fs::path& p);

/// The rows a run has recorded in its trace.csv so far: its complete lines
/// after the header, 0 while the file is missing or its header unwritten
/// (a run being polled may be anywhere in writing it).
std::size_t traceRowsSoFar(const fs::path& trace);

struct CommandResult
{
	int exit_code;
	std::string out, err;
};

/// `s` in single quotes, for a shell command line.
inline std::string quote(const std::string& s) { return "'" + s + "'"; }

/// Runs a shell command line, capturing stdout and stderr.
CommandResult shell(const std::string& command);

/// A campaign file in the scratch folder: [campaign] name = `name`, then `body`.
fs::path campaignFile(const std::string& name, const std::string& body);

/// The rows of a campaign.csv after its header, as cells; a quoted cell
/// ("a, b") is one cell without its quotes.
std::vector<std::vector<std::string>> csvRows(const fs::path& csv);

}  // namespace tfservo::test
