#include <tfservo/config/ConfigError.h>
#include <tfservo/config/ConfigText.h>

#include <filesystem>
#include <fstream>
#include <sstream>

namespace tfservo::config
{
namespace
{
std::string trim(const std::string& s)
{
	const auto first = s.find_first_not_of(" \t\r");
	if (first == std::string::npos) return {};
	return s.substr(first, s.find_last_not_of(" \t\r") - first + 1);
}

bool isComment(const std::string& line)
{
	return line[0] == ';' || line[0] == '#' || line.rfind("//", 0) == 0;
}

/// Binary data (NUL or other control bytes) is no INI file.
bool looksLikeText(const std::string& text)
{
	for (const unsigned char c : text)
		if (c == 0 || (c < 0x20 && c != '\n' && c != '\r' && c != '\t'))
			return false;
	return true;
}

void checkSyntax(const std::string& text, const std::string& name)
{
	if (!looksLikeText(text))
		throw ConfigError(name, "", "", "binary data", "a text INI file");
	std::istringstream lines(text);
	std::string section;
	int number = 0;
	for (std::string raw; std::getline(lines, raw);)
	{
		++number;
		const std::string line = trim(raw);
		if (line.empty() || isComment(line)) continue;
		if (line.front() == '[')
		{
			if (line.back() != ']' || line.size() < 3)
				throw ConfigError(
					name, section, "", line,
					"a [section] header (line " + std::to_string(number) + ")");
			section = trim(line.substr(1, line.size() - 2));
			continue;
		}
		const auto eq = line.find('=');
		if (eq == std::string::npos || trim(line.substr(0, eq)).empty())
			throw ConfigError(
				name, section, "", line,
				"'key = value' (line " + std::to_string(number) + ")");
		if (section.empty())
			throw ConfigError(
				name, "", trim(line.substr(0, eq)), line,
				"keys inside a [section] (line " + std::to_string(number) + ")");
	}
}
}  // namespace

ConfigText::ConfigText(const std::string& text, std::string name)
	: mrpt::config::CConfigFileMemory(text), name_(std::move(name))
{
}

ConfigText ConfigText::fromFile(const std::string& path)
{
	namespace fs = std::filesystem;
	std::error_code ec;
	if (!fs::exists(path, ec))
		throw ConfigError(path, "", "", "", "an existing INI file (not found)");
	if (!fs::is_regular_file(path, ec))
		throw ConfigError(path, "", "", "", "a regular INI file");
	std::ifstream in(path, std::ios::binary);
	std::ostringstream content;
	content << in.rdbuf();
	if (!in || in.bad())
		throw ConfigError(path, "", "", "", "a readable INI file (permission denied?)");
	return fromText(content.str(), path);
}

ConfigText ConfigText::fromText(const std::string& text, const std::string& name)
{
	checkSyntax(text, name);
	return ConfigText(text, name);
}

void ConfigText::applyOverride(const std::string& assignment)
{
	const auto eq = assignment.find('=');
	const std::string lhs = trim(assignment.substr(0, eq));
	const auto dot = lhs.find('.');
	if (eq == std::string::npos || dot == std::string::npos || dot == 0 ||
		dot + 1 == lhs.size())
		throw ConfigError(
			"--set", "", "", assignment, "section.key=value, e.g. controller.lambda=0.3");
	write(lhs.substr(0, dot), lhs.substr(dot + 1), trim(assignment.substr(eq + 1)));
}

std::vector<std::string> ConfigText::sections() const
{
	std::vector<std::string> s;
	getAllSections(s);
	return s;
}

}  // namespace tfservo::config
