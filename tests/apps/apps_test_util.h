#pragma once
/// Scratch folders and shell commands for the end-to-end tests.

#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <thread>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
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

/// A per-process scratch folder, removed when the tests end.
inline fs::path scratch(const std::string& name)
{
	struct Dir
	{
		fs::path path = fs::temp_directory_path() /
						("tfservo_test_apps_" + std::to_string(getpid()));
		Dir() { fs::create_directories(path); }
		~Dir()
		{
			std::error_code ec;
			fs::remove_all(path, ec);
		}
	};
	static Dir dir;
	return dir.path / name;
}

inline std::string paperIni(const std::string& name)
{
	return std::string(TFSERVO_SOURCE_DIR) + "/ini/paper/" + name + ".ini";
}

inline std::string readFile(const fs::path& p)
{
	std::ifstream in(p, std::ios::binary);
	std::ostringstream s;
	s << in.rdbuf();
	return s.str();
}

struct CommandResult
{
	int exit_code;
	std::string out, err;
};

inline std::string quote(const std::string& s) { return "'" + s + "'"; }

/// Runs a shell command line, capturing stdout and stderr.
inline CommandResult shell(const std::string& command)
{
	static int n = 0;
	const fs::path out = scratch("cmd_" + std::to_string(++n) + ".out");
	const fs::path err = scratch("cmd_" + std::to_string(n) + ".err");
	const int status = std::system(
		(command + " >" + quote(out.string()) + " 2>" + quote(err.string())).c_str());
	return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, readFile(out), readFile(err)};
}

/// A campaign file in the scratch folder: [campaign] name = `name`, then `body`.
inline fs::path campaignFile(const std::string& name, const std::string& body)
{
	const fs::path file = scratch(name + ".ini");
	std::ofstream(file) << "[campaign]\nname = " << name << "\n"
						<< body;
	return file;
}

#ifdef TFSERVO_CAMPAIGN_EXE
/// tfservo-campaign FILE --out OUT EXTRA, its output captured.
inline CommandResult campaign(const fs::path& file, const fs::path& out, const std::string& extra = "")
{
	return shell(
		std::string(TFSERVO_CAMPAIGN_EXE) + " " + quote(file.string()) + " --out " + quote(out.string()) + " " +
		extra);
}

/// tfservo-campaign FILE --out OUT -j 2 --quiet started in the background
/// (to be signalled); its pid.
inline pid_t startCampaign(const fs::path& file, const fs::path& out)
{
	const pid_t pid = fork();
	if (pid == 0)
	{
		execl(TFSERVO_CAMPAIGN_EXE, TFSERVO_CAMPAIGN_EXE, file.c_str(), "--out", out.c_str(), "-j", "2", "--quiet", static_cast<char*>(nullptr));
		_exit(127);
	}
	return pid;
}
#endif

/// The rows of a campaign.csv after its header, as cells; a quoted cell
/// ("a, b") is one cell without its quotes.
inline std::vector<std::vector<std::string>> csvRows(const fs::path& csv)
{
	std::vector<std::vector<std::string>> rows;
	std::ifstream in(csv);
	std::string line;
	std::getline(in, line);
	while (std::getline(in, line))
	{
		std::vector<std::string> cells(1);
		bool quoted = false;
		for (std::size_t i = 0; i < line.size(); ++i)
		{
			const char c = line[i];
			if (c == '"' && quoted && i + 1 < line.size() && line[i + 1] == '"')
				cells.back() += line[++i];
			else if (c == '"')
				quoted = !quoted;
			else if (c == ',' && !quoted)
				cells.emplace_back();
			else
				cells.back() += c;
		}
		rows.push_back(cells);
	}
	return rows;
}

}  // namespace tfservo::test
