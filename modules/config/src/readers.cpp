#include "tfservo/config/readers.h"

#include <mrpt/config/CConfigFileMemory.h>

#include <algorithm>
#include <cerrno>
#include <charconv>
#include <climits>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <sstream>

namespace tfservo::config
{
namespace
{
std::string trim(const std::string& s)
{
	const auto first = s.find_first_not_of(" \t\r\n");
	if (first == std::string::npos) return {};
	const auto last = s.find_last_not_of(" \t\r\n");
	return s.substr(first, last - first + 1);
}

ConfigError error(
	const mrpt::config::CConfigFileBase& source, const std::string& section, const std::string& key,
	const std::string& found, const std::string& expected)
{
	return ConfigError(sourceName(source), section, key, found, expected);
}

/// Parses a full double; nullopt on trailing junk, empty text, or NaN/inf.
std::optional<double> parseDouble(const std::string& text)
{
	if (text.empty()) return std::nullopt;
	errno = 0;
	char* end = nullptr;
	const double v = std::strtod(text.c_str(), &end);
	if (errno == ERANGE || end != text.c_str() + text.size() || !std::isfinite(v)) return std::nullopt;
	return v;
}

std::string joinChoices(std::initializer_list<const char*> choices)
{
	std::string s;
	for (const char* c : choices)
	{
		if (!s.empty()) s += " | ";
		s += c;
	}
	return s;
}
}  // namespace

std::optional<std::string> rawValue(
	const mrpt::config::CConfigFileBase& source, const std::string& section, const std::string& key)
{
	if (!source.keyExists(section, key)) return std::nullopt;
	std::string v = source.read_string(section, key, "");
	// A ';' inside brackets separates matrix rows (MRPT's "[1 2; 3 4]");
	// outside them it starts a comment.
	int depth = 0;
	for (std::size_t i = 0; i < v.size(); ++i)
	{
		if (v[i] == '[') ++depth;
		if (v[i] == ']') --depth;
		if ((v[i] == ';' && depth <= 0) || v[i] == '#')
		{
			v.erase(i);
			break;
		}
	}
	return trim(v);
}

bool Range::contains(double v) const
{
	if (min && (min_open ? v <= *min : v < *min)) return false;
	if (max && (max_open ? v >= *max : v > *max)) return false;
	return true;
}

std::string Range::describe() const
{
	std::ostringstream s;
	if (min && max)
		s << "a number in " << (min_open ? "(" : "[") << formatDouble(*min) << ", " << formatDouble(*max)
		  << (max_open ? ")" : "]");
	else if (min)
		s << "a number " << (min_open ? "> " : ">= ") << formatDouble(*min);
	else if (max)
		s << "a number " << (max_open ? "< " : "<= ") << formatDouble(*max);
	else
		s << "a number";
	return s.str();
}

std::string Range::describeInteger() const
{
	const Range r = intersection(integers<int>());
	const long long lo = static_cast<long long>(r.min_open ? std::floor(*r.min) + 1 : std::ceil(*r.min));
	const long long hi = static_cast<long long>(r.max_open ? std::ceil(*r.max) - 1 : std::floor(*r.max));
	return "an integer in [" + std::to_string(lo) + ", " + std::to_string(hi) + "]";
}

Range Range::intersection(const Range& other) const
{
	Range r = *this;
	if (other.min && (!r.min || *other.min > *r.min || (*other.min == *r.min && other.min_open)))
	{
		r.min = other.min;
		r.min_open = other.min_open;
	}
	if (other.max && (!r.max || *other.max < *r.max || (*other.max == *r.max && other.max_open)))
	{
		r.max = other.max;
		r.max_open = other.max_open;
	}
	return r;
}

double readDouble(
	const mrpt::config::CConfigFileBase& source, const std::string& section, const std::string& key,
	double default_value, const Range& range)
{
	const auto text = rawValue(source, section, key);
	if (!text) return default_value;
	const auto v = parseDouble(*text);
	if (!v || !range.contains(*v)) throw error(source, section, key, *text, range.describe());
	return *v;
}

int readInt(
	const mrpt::config::CConfigFileBase& source, const std::string& section, const std::string& key, int default_value,
	const Range& range)
{
	const auto text = rawValue(source, section, key);
	if (!text) return default_value;
	errno = 0;
	char* end = nullptr;
	const long v = std::strtol(text->c_str(), &end, 10);
	const bool whole = !text->empty() && end == text->c_str() + text->size();
	if (!whole || errno == ERANGE || v < INT32_MIN || v > INT32_MAX || !range.contains(static_cast<double>(v)))
		throw error(source, section, key, *text, range.describeInteger());
	return static_cast<int>(v);
}

bool readBool(
	const mrpt::config::CConfigFileBase& source, const std::string& section, const std::string& key, bool default_value)
{
	const auto text = rawValue(source, section, key);
	if (!text) return default_value;
	if (*text == "true" || *text == "1" || *text == "yes") return true;
	if (*text == "false" || *text == "0" || *text == "no") return false;
	throw error(source, section, key, *text, "true | false");
}

std::string readString(
	const mrpt::config::CConfigFileBase& source, const std::string& section, const std::string& key,
	const std::string& default_value)
{
	return rawValue(source, section, key).value_or(default_value);
}

std::string readChoice(
	const mrpt::config::CConfigFileBase& source, const std::string& section, const std::string& key,
	const std::string& default_value, std::initializer_list<const char*> choices)
{
	const auto text = rawValue(source, section, key);
	if (!text) return default_value;
	for (const char* c : choices)
		if (*text == c) return *text;
	throw error(source, section, key, *text, "one of " + joinChoices(choices));
}

std::optional<std::vector<double>> parseVector(const std::string& text, std::size_t length)
{
	std::string body = text;
	if (!body.empty() && body.front() == '[')
	{
		if (body.back() != ']') return std::nullopt;
		body = body.substr(1, body.size() - 2);
	}
	// Matrix rows ("[1 2; 3 4]") read as one flat vector, row after row.
	for (char& c : body)
		if (c == ',' || c == ';') c = ' ';

	std::vector<double> values;
	std::istringstream tokens(body);
	for (std::string token; tokens >> token;)
	{
		const auto v = parseDouble(token);
		if (!v) return std::nullopt;
		values.push_back(*v);
	}
	if (length && values.size() != length) return std::nullopt;
	return values;
}

std::vector<double> readVector(
	const mrpt::config::CConfigFileBase& source, const std::string& section, const std::string& key,
	const std::vector<double>& default_value, std::size_t length)
{
	const auto text = rawValue(source, section, key);
	if (!text) return default_value;
	const auto values = parseVector(*text, length);
	if (!values)
		throw error(
			source, section, key, *text,
			(length ? std::to_string(length) + " numbers" : std::string("numbers")) + " in brackets, e.g. [" +
				formatVector(default_value.data(), default_value.size()).substr(1));
	return *values;
}

std::string formatVector(const double* v, std::size_t n)
{
	std::string s = "[";
	for (std::size_t i = 0; i < n; ++i)
	{
		if (i) s += ' ';
		s += formatDouble(v[i]);
	}
	return s + "]";
}

void writeValue(
	mrpt::config::CConfigFileBase& target, const std::string& section, const std::string& key, const std::string& value,
	const std::string& comment)
{
	// Key names are not padded: MRPT would keep the padding in the name.
	// MRPT cuts a "// comment" only after a value, and only at the first
	// "//": after an empty value or one holding "//" (a URL) the comment
	// would be read as part of the value, so such a value goes without it.
	const bool comment_reads_back = !value.empty() && value.find("//") == std::string::npos && !comment.empty();
	// A line that ends in '\' is a line continuation, refused on reading:
	// such a value goes before a '#' comment, which rawValue cuts whatever
	// precedes it (a value read never holds a '#').
	if (!comment_reads_back && !value.empty() && value.back() == '\\')
	{
		target.write(section, key, value + " #" + (comment.empty() ? "" : " " + comment), -1, 36, "");
		return;
	}
	target.write(section, key, value, -1, 36, comment_reads_back ? comment : "");
}

}  // namespace tfservo::config

namespace tfservo::config
{
void requireKnownKeys(
	const mrpt::config::CConfigFileBase& source, const std::string& section, const std::vector<std::string>& known,
	const std::function<bool(const std::string&)>& also_known)
{
	std::vector<std::string> keys;
	source.getAllKeys(section, keys);
	for (const auto& key : keys)
	{
		if (std::find(known.begin(), known.end(), key) != known.end()) continue;
		if (also_known && also_known(key)) continue;
		throw ConfigError(
			sourceName(source), section, key, rawValue(source, section, key).value_or(""),
			"a known key of [" + section + "] (did you mean '" + closestMatch(key, known) + "'?)");
	}
}
}  // namespace tfservo::config
