#pragma once
/// A small JSON object writer for summary.json, written atomically (temp
/// file, then rename) so that a reader never sees half a summary.

#include <optional>
#include <string>
#include <vector>

namespace tfservo::record
{
class JsonObject
{
   public:
	JsonObject& add(const std::string& key, const std::string& value);
	JsonObject& add(const std::string& key, const char* value);
	JsonObject& add(const std::string& key, double value);
	JsonObject& add(const std::string& key, int value);
	JsonObject& add(const std::string& key, bool value);
	JsonObject& add(const std::string& key, const std::vector<double>& values);
	JsonObject& add(const std::string& key, const std::vector<int>& values);
	JsonObject& add(const std::string& key, const JsonObject& child);

	/// Pretty-printed, 2-space indent.
	std::string str(int indent = 0) const;
	/// Writes to `path` through `path`.tmp and a rename.
	void writeFile(const std::string& path) const;

   private:
	/// Rendered JSON values; a nested object is a placeholder standing for
	/// the next of children_.
	std::vector<std::pair<std::string, std::string>> members_;
	std::vector<JsonObject> children_;
};

/// JSON string literal with escapes.
std::string jsonQuote(const std::string& s);

/// The value of a top-level scalar member of a JSON object written by
/// JsonObject: a string unquoted and unescaped, a number or literal as
/// written; nullopt when absent.
std::optional<std::string> jsonScalar(const std::string& json, const std::string& key);

}  // namespace tfservo::record
