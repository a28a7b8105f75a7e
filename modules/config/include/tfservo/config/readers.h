#pragma once
/// Validated reading and exact writing of INI values on top of
/// mrpt::config::CConfigFileBase. Every reader throws ConfigError naming the
/// file, section, key, the text found and what was expected.
///
/// Inline comments: MRPT strips "//" comments only; tfservo INI files also
/// use "; comment" and "# comment" after a value (as the paper tables' units),
/// so readers cut the value at the first '#', or ';' outside brackets (inside
/// them ';' separates matrix rows, as in MRPT's "[1 2; 3 4]").

#include <tfservo/config/ConfigError.h>
#include <tfservo/core/text.h>
#include <tfservo/core/units.h>

#include <Eigen/Core>
#include <mrpt/config/CConfigFileBase.h>

#include <algorithm>
#include <functional>
#include <initializer_list>
#include <limits>
#include <optional>
#include <string>
#include <vector>

namespace tfservo::config
{
/// The value text of a key, trimmed and without inline comment; nullopt when
/// the key is absent.
std::optional<std::string> rawValue(
	const mrpt::config::CConfigFileBase& source, const std::string& section, const std::string& key);

/// Closed or open bounds for a scalar; unset means unbounded.
struct Range
{
	std::optional<double> min, max;
	bool min_open = false, max_open = false;

	static Range positive() { return {0.0, std::nullopt, true, false}; }
	static Range nonNegative() { return {0.0, std::nullopt, false, false}; }
	static Range open(double lo, double hi) { return {lo, hi, true, true}; }
	static Range closed(double lo, double hi) { return {lo, hi, false, false}; }

	bool contains(double v) const;
	std::string describe() const;
	/// "an integer in [a, b]", open bounds moved to the integers inside.
	std::string describeInteger() const;
	/// The values both ranges hold.
	Range intersection(const Range& other) const;

	/// What an integer member of type V holds and readInt reads (an int):
	/// the limits of the conversion, named by the messages.
	template <class V>
	static Range integers()
	{
		return closed(
			std::max<double>(static_cast<double>(std::numeric_limits<V>::lowest()), std::numeric_limits<int>::lowest()),
			std::min<double>(static_cast<double>(std::numeric_limits<V>::max()), std::numeric_limits<int>::max()));
	}
};

double readDouble(
	const mrpt::config::CConfigFileBase& source, const std::string& section, const std::string& key,
	double default_value, const Range& range = {});

/// An int within `range` and int's limits; the message names both.
int readInt(
	const mrpt::config::CConfigFileBase& source, const std::string& section, const std::string& key, int default_value,
	const Range& range = {});

bool readBool(
	const mrpt::config::CConfigFileBase& source, const std::string& section, const std::string& key,
	bool default_value);

std::string readString(
	const mrpt::config::CConfigFileBase& source, const std::string& section, const std::string& key,
	const std::string& default_value);

/// One of a fixed set of words.
std::string readChoice(
	const mrpt::config::CConfigFileBase& source, const std::string& section, const std::string& key,
	const std::string& default_value, std::initializer_list<const char*> choices);

/// A vector written "[a b c]" (brackets optional, spaces or commas); matrix
/// rows separated by ';' are read row after row.
/// `length` 0 accepts any length; nullopt for any other text.
std::optional<std::vector<double>> parseVector(const std::string& text, std::size_t length);

/// parseVector of the key's text; ConfigError on bad text.
std::vector<double> readVector(
	const mrpt::config::CConfigFileBase& source, const std::string& section, const std::string& key,
	const std::vector<double>& default_value, std::size_t length);

template <int N>
Eigen::Matrix<double, N, 1> readFixedVector(
	const mrpt::config::CConfigFileBase& source, const std::string& section, const std::string& key,
	const Eigen::Matrix<double, N, 1>& default_value)
{
	const std::vector<double> def(default_value.data(), default_value.data() + N);
	const std::vector<double> v = readVector(source, section, key, def, N);
	return Eigen::Map<const Eigen::Matrix<double, N, 1>>(v.data());
}

/// Exact number text and degree <-> radian conversion (tfservo/core/units.h):
/// a written configuration reproduces a run bit for bit.
using tfservo::degreesFromRadians;
using tfservo::formatDouble;
using tfservo::radiansFromDegrees;

std::string formatVector(const double* v, std::size_t n);
template <int N>
std::string formatVector(const Eigen::Matrix<double, N, 1>& v)
{
	return formatVector(v.data(), N);
}

/// Writes `key = value // comment` with the alignment MRPT uses, so that
/// every value rawValue can return reads back as it is: the comment is left
/// out where MRPT would read it as part of the value (an empty value, a value
/// holding "//"), and such a value that ends in a backslash, which would make
/// the line a continuation, is followed by the comment after a '#'.
void writeValue(
	mrpt::config::CConfigFileBase& target, const std::string& section, const std::string& key, const std::string& value,
	const std::string& comment = {});

}  // namespace tfservo::config

namespace tfservo::config
{
/// Throws ConfigError for the first key of `section` not in `known`, with the
/// closest known name suggested ("did you mean ...").
/// `also_known` (if set) accepts keys outside `known` (e.g. the swept
/// section.key entries of a campaign's [sweep.NAME]).
void requireKnownKeys(
	const mrpt::config::CConfigFileBase& source, const std::string& section, const std::vector<std::string>& known,
	const std::function<bool(const std::string&)>& also_known = {});

/// The element of `candidates` closest to `word` by edit distance (core's,
/// shared with the robot module's messages).
using tfservo::closestMatch;
}  // namespace tfservo::config
