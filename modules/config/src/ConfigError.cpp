#include "tfservo/config/ConfigError.h"

#include <tfservo/config/ConfigText.h>
#include <tfservo/core/text.h>

#include <mrpt/config/CConfigFile.h>

namespace tfservo::config
{
namespace
{
/// A part of the message as quoted: its first bytes, cut at a character
/// boundary, when it is long (a 10 MB line is no one-line message).
std::string quoted(const std::string& part)
{
	constexpr std::size_t kMaxQuoted = 200;
	if (part.size() <= kMaxQuoted) return part;
	std::size_t end = kMaxQuoted;
	while (end > 0 && (static_cast<unsigned char>(part[end]) & 0xC0) == 0x80) --end;
	return part.substr(0, end) + "... (" + std::to_string(part.size()) + " bytes)";
}

std::string formatMessage(
	const std::string& file, const std::string& section, const std::string& key, const std::string& found,
	const std::string& expected)
{
	// file: [section] key = 'found': expected ...   (parts omitted when empty),
	// on one line whatever bytes the parts hold.
	std::string msg = quoted(file) + ":";
	if (!section.empty()) msg += " [" + quoted(section) + "]";
	if (!key.empty()) msg += " " + quoted(key);
	if (!found.empty())
		msg += (key.empty() ? " '" : " = '") + quoted(found) + "'";
	else if (!key.empty())
		msg += ": missing";
	return printable(msg + (msg.back() == ':' ? " expected " : ": expected ") + expected);
}
}  // namespace

ConfigError::ConfigError(
	std::string file, std::string section, std::string key, std::string found, std::string expected)
	: std::runtime_error(formatMessage(file, section, key, found, expected)),
	  file_(std::move(file)),
	  section_(std::move(section)),
	  key_(std::move(key)),
	  found_(std::move(found)),
	  expected_(std::move(expected))
{}

std::string sourceName(const mrpt::config::CConfigFileBase& source)
{
	if (const auto* text = dynamic_cast<const ConfigText*>(&source)) return text->name();
	if (const auto* file = dynamic_cast<const mrpt::config::CConfigFile*>(&source)) return file->getAssociatedFile();
	return "<memory>";
}

}  // namespace tfservo::config
