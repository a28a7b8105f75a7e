#pragma once
/// Exact number text and degree <-> radian conversion for the edges (INI
/// files, tables): SI inside, the paper's degrees in the files, and a value
/// written back reads as the user wrote it and reloads to the same bits.

#include <charconv>
#include <cmath>
#include <cstddef>
#include <cstdio>
#include <string>

namespace tfservo
{
/// Shortest decimal text that reads back to exactly the same double (fixed
/// or scientific, whichever is shorter), e.g. 760 rather than 7.6e+02.
inline std::string formatDouble(double v)
{
	char buf[32];
	const auto result = std::to_chars(buf, buf + sizeof(buf), v);
	return std::string(buf, result.ptr);
}

/// `v` as printf writes it with `format`, one conversion of a double
/// ("%.3f", "%+.0f", "%.6g": a table's cell, a message), or "" when `v`
/// is not finite (a cell of no value).
inline std::string formatNumber(double v, const char* format)
{
	if (!std::isfinite(v)) return "";
	char buf[48];
	std::snprintf(buf, sizeof(buf), format, v);
	return buf;
}

inline double radiansFromDegrees(double deg) { return deg * (M_PI / 180.0); }

/// The inverse of radiansFromDegrees, exactly: radiansFromDegrees of the
/// result is `rad` for every `rad` that came from radiansFromDegrees, and of
/// the degree values that map back to it the one with the shortest text is
/// chosen (30, not 29.999999999999996): the one a user wrote.
inline double degreesFromRadians(double rad)
{
	const double guess = rad * (180.0 / M_PI);
	double best = guess;
	std::size_t best_length = static_cast<std::size_t>(-1);
	double lo = guess, hi = guess;
	for (int step = 0; step < 8; ++step)
	{
		for (const double candidate : {lo, hi})
		{
			if (radiansFromDegrees(candidate) != rad) continue;
			const std::size_t length = formatDouble(candidate).size();
			if (length < best_length)
			{
				best = candidate;
				best_length = length;
			}
		}
		lo = std::nextafter(lo, -INFINITY);
		hi = std::nextafter(hi, INFINITY);
	}
	return best;
}

}  // namespace tfservo
