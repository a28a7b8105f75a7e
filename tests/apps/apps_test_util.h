#pragma once
/// Scratch folders and shell commands for the end-to-end tests.

#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace tfservo::test
{
namespace fs = std::filesystem;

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

}  // namespace tfservo::test
