#pragma once
/// Scratch folders and trace.csv reading for the end-to-end tests.

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <map>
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

/// trace.csv as columns by header name (numbers; status kept as text).
struct Trace
{
	std::vector<std::string> header;
	std::vector<std::vector<std::string>> rows;

	explicit Trace(const fs::path& path)
	{
		std::ifstream in(path);
		std::string line;
		std::getline(in, line);
		header = split(line);
		while (std::getline(in, line)) rows.push_back(split(line));
	}
	int column(const std::string& name) const
	{
		for (std::size_t i = 0; i < header.size(); ++i)
			if (header[i] == name) return static_cast<int>(i);
		return -1;
	}
	double number(std::size_t row, const std::string& name) const
	{
		return std::stod(rows.at(row).at(column(name)));
	}
	static std::vector<std::string> split(const std::string& line)
	{
		std::vector<std::string> cells;
		std::stringstream ss(line);
		for (std::string c; std::getline(ss, c, ',');) cells.push_back(c);
		return cells;
	}
};

inline std::string readFile(const fs::path& p)
{
	std::ifstream in(p, std::ios::binary);
	std::ostringstream s;
	s << in.rdbuf();
	return s.str();
}

}  // namespace tfservo::test
