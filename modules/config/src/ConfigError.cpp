#include "tfservo/config/ConfigError.h"

#include <tfservo/config/ConfigText.h>
#include <tfservo/core/text.h>

#include <mrpt/config/CConfigFile.h>

namespace tfservo::config
{
namespace
{
std::string formatMessage(
	const std::string& file, const std::string& section, const std::string& key, const std::string& found,
	const std::string& expected)
{
	// file: [section] key = 'found': expected ...   (parts omitted when empty),
	// on one line whatever bytes the parts hold.
	std::string msg = clippedForMessage(file) + ":";
	if (!section.empty()) msg += " [" + clippedForMessage(section) + "]";
	if (!key.empty()) msg += " " + clippedForMessage(key);
	if (!found.empty())
		msg += (key.empty() ? " '" : " = '") + clippedForMessage(found) + "'";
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
