#pragma once
/// An INI document in memory that remembers where it came from, so that
/// errors name the user's file even after `--set` overrides were applied.
/// Loading checks the syntax MRPT's parser would silently skip.

#include <mrpt/config/CConfigFileMemory.h>

#include <string>
#include <vector>

namespace tfservo::config
{
class ConfigText : public mrpt::config::CConfigFileMemory
{
   public:
	/// Reads `path`; throws ConfigError naming the file when it is missing,
	/// unreadable, not text, or has a line that is neither a [section], a
	/// `key = value` nor a comment; a section or a key of a section given
	/// twice (MRPT would keep the last one silently) names both lines; so do
	/// values that are not UTF-8, continued on the next line ('\' at the end)
	/// or use MRPT's ${VAR}, $env{VAR} or $eval{...} substitutions or its
	/// @define directive (a value is the file's text, as effective.ini writes
	/// it back). A UTF-8
	/// byte-order mark at the start is skipped.
	static ConfigText fromFile(const std::string& path);
	/// The same checks on text already in memory; `name` stands for its file.
	static ConfigText fromText(const std::string& text, const std::string& name);

	const std::string& name() const { return name_; }

	/// Applies "section.key=value" (the `--set` syntax); throws ConfigError
	/// (file "--set") when the text is not of that form, or not one line of
	/// UTF-8 text without control characters, substitutions and @define.
	void applyOverride(const std::string& assignment);

	std::vector<std::string> sections() const;

   private:
	ConfigText(const std::string& text, std::string name);
	std::string name_;
};

}  // namespace tfservo::config
