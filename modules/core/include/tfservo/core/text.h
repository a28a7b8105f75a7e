#pragma once
/// Text that goes into one-line messages and files read back by others:
/// UTF-8 validity and a printable form of any bytes.

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <string>
#include <string_view>
#include <vector>

namespace tfservo
{
/// The length of the valid UTF-8 sequence starting at `s[i]` (1 to 4), or 0
/// when the bytes there are not one: a stray continuation byte, a truncated
/// or overlong sequence, a surrogate or a code point above U+10FFFF.
inline std::size_t utf8SequenceLength(std::string_view s, std::size_t i)
{
	const auto byte = [&](std::size_t k) { return static_cast<unsigned char>(s[k]); };
	const unsigned char c = byte(i);
	if (c < 0x80) return 1;
	std::size_t n = 0;
	unsigned lo = 0x80, hi = 0xBF;	// the range of the second byte
	if (c >= 0xC2 && c <= 0xDF)
		n = 2;
	else if (c >= 0xE0 && c <= 0xEF)
	{
		n = 3;
		if (c == 0xE0) lo = 0xA0;  // overlong
		if (c == 0xED) hi = 0x9F;  // surrogates
	}
	else if (c >= 0xF0 && c <= 0xF4)
	{
		n = 4;
		if (c == 0xF0) lo = 0x90;  // overlong
		if (c == 0xF4) hi = 0x8F;  // above U+10FFFF
	}
	else
		return 0;
	if (i + n > s.size()) return 0;
	if (byte(i + 1) < lo || byte(i + 1) > hi) return 0;
	for (std::size_t k = 2; k < n; ++k)
		if (byte(i + k) < 0x80 || byte(i + k) > 0xBF) return 0;
	return n;
}

/// The offset of the first byte that is not valid UTF-8, or npos.
inline std::size_t firstInvalidUtf8(std::string_view s)
{
	for (std::size_t i = 0; i < s.size();)
	{
		const std::size_t n = utf8SequenceLength(s, i);
		if (!n) return i;
		i += n;
	}
	return std::string_view::npos;
}

/// ASCII control characters (C0 and DEL), `tab` allowed or not.
inline bool isControl(unsigned char c, bool tab_allowed)
{
	return (c < 0x20 && !(tab_allowed && c == '\t')) || c == 0x7F;
}

/// `s` as one printable line: control characters and bytes that are not
/// valid UTF-8 written as C escapes (\n, \t, \xHH), a backslash as is.
inline std::string printable(std::string_view s)
{
	std::string out;
	for (std::size_t i = 0; i < s.size();)
	{
		const auto c = static_cast<unsigned char>(s[i]);
		const std::size_t n = utf8SequenceLength(s, i);
		if (n && !isControl(c, false))
		{
			out.append(s.substr(i, n));
			i += n;
			continue;
		}
		if (c == '\n')
			out += "\\n";
		else if (c == '\r')
			out += "\\r";
		else if (c == '\t')
			out += "\\t";
		else
		{
			char buf[8];
			std::snprintf(buf, sizeof(buf), "\\x%02X", c);
			out += buf;
		}
		++i;
	}
	return out;
}

/// `text` for HTML or XML (report.html, a target's SVG): &, <, >, " and '
/// as character references, its control characters and bytes that are not
/// UTF-8 as printable() writes them (\n, \xHH): one line of valid UTF-8.
inline std::string htmlEscaped(std::string_view text)
{
	std::string out;
	out.reserve(text.size());
	for (const char c : printable(text)) switch (c)
		{
			case '&': out += "&amp;"; break;
			case '<': out += "&lt;"; break;
			case '>': out += "&gt;"; break;
			case '"': out += "&quot;"; break;
			case '\'': out += "&#39;"; break;
			default: out += c;
		}
	return out;
}

/// A message of several lines (a library's exception text) as one line:
/// runs of white space, line breaks included, become one space.
inline std::string oneLine(std::string_view s)
{
	std::string out;
	bool space = false;
	for (const char c : s)
	{
		if (c == ' ' || c == '\t' || c == '\n' || c == '\r')
		{
			space = !out.empty();
			continue;
		}
		if (space) out += ' ';
		space = false;
		out += c;
	}
	return printable(out);
}

/// `s` as one word of a shell command line: as it is when it is made of
/// characters no shell treats specially, else in single quotes (POSIX sh);
/// a word with a control character or a byte that is not UTF-8 in the
/// $'...' form with C escapes (\n, \xHH), so that the command stays one
/// line of printable text (bash, zsh, ksh and POSIX.1-2024 sh read it back
/// byte for byte; the commands tfservo writes are for bash).
inline std::string shellWord(const std::string& s)
{
	const bool plain =
		!s.empty() && s.find_first_not_of("abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ0123456789_-./=:,+@%") ==
						  std::string::npos;
	if (plain) return s;
	if (printable(s) == s)
	{
		std::string q = "'";
		for (const char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
		return q + "'";
	}
	// A backslash and a quote are ASCII, never part of a UTF-8 sequence:
	// escaped first, printable leaves them as they are.
	std::string escaped;
	for (const char c : s) escaped += c == '\\' || c == '\'' ? std::string{'\\', c} : std::string(1, c);
	return "$'" + printable(escaped) + "'";
}

/// A part of a one-line message as quoted: its first bytes, cut at a
/// character boundary, when it is long (a 10 MB line is no one-line message).
inline std::string clippedForMessage(const std::string& part)
{
	constexpr std::size_t kMaxQuoted = 200;
	if (part.size() <= kMaxQuoted) return part;
	std::size_t end = kMaxQuoted;
	while (end > 0 && (static_cast<unsigned char>(part[end]) & 0xC0) == 0x80) --end;
	return part.substr(0, end) + "... (" + std::to_string(part.size()) + " bytes)";
}

/// The Levenshtein distance between two words (bytes).
inline std::size_t editDistance(const std::string& a, const std::string& b)
{
	std::vector<std::size_t> row(b.size() + 1);
	for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
	for (std::size_t i = 1; i <= a.size(); ++i)
	{
		std::size_t diagonal = row[0];
		row[0] = i;
		for (std::size_t j = 1; j <= b.size(); ++j)
		{
			const std::size_t above = row[j];
			row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (a[i - 1] == b[j - 1] ? 0 : 1)});
			diagonal = above;
		}
	}
	return row[b.size()];
}

/// The element of `candidates` closest to `word` by edit distance (the first
/// of equally close ones), for "did you mean" in messages.
inline std::string closestMatch(const std::string& word, const std::vector<std::string>& candidates)
{
	std::string best;
	std::size_t best_distance = SIZE_MAX;
	for (const auto& c : candidates)
	{
		const std::size_t d = editDistance(word, c);
		if (d < best_distance)
		{
			best_distance = d;
			best = c;
		}
	}
	return best;
}

}  // namespace tfservo
