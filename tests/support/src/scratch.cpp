#include <tfservo/test/scratch.h>

#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cstdlib>
#include <fstream>
#include <sstream>

namespace tfservo::test
{
fs::path scratch(const std::string& name)
{
	struct Dir
	{
		fs::path path = fs::temp_directory_path() / ("tfservo_test_" + std::to_string(getpid()));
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

std::string paperIni(const std::string& name)
{
	return std::string(TFSERVO_SOURCE_DIR) + "/ini/paper/" + name + ".ini";
}

std::string readFile(const fs::path& p)
{
	std::ifstream in(p, std::ios::binary);
	std::ostringstream s;
	s << in.rdbuf();
	return s.str();
}

std::size_t traceRowsSoFar(const fs::path& trace)
{
	const std::string text = readFile(trace);
	const auto lines = static_cast<std::size_t>(std::count(text.begin(), text.end(), '\n'));
	return lines == 0 ? 0 : lines - 1;
}

CommandResult shell(const std::string& command)
{
	static int n = 0;
	const fs::path out = scratch("cmd_" + std::to_string(++n) + ".out");
	const fs::path err = scratch("cmd_" + std::to_string(n) + ".err");
	const int status = std::system((command + " >" + quote(out.string()) + " 2>" + quote(err.string())).c_str());
	return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, readFile(out), readFile(err)};
}

fs::path campaignFile(const std::string& name, const std::string& body)
{
	const fs::path file = scratch(name + ".ini");
	std::ofstream(file) << "[campaign]\nname = " << name << "\n" << body;
	return file;
}

std::vector<std::vector<std::string>> csvRows(const fs::path& csv)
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
