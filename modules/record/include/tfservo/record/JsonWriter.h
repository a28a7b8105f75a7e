#pragma once
/// summary.json's text from an nlohmann::ordered_json document, in the
/// layout tfservo has always written (the invariance check hashes it):
/// an object's members one per line in insertion order, indented by two
/// spaces a level; arrays on one line, "[1, 2]"; doubles as %.17g, which
/// reads back to the same bits, NaN and infinities as null (JSON has
/// neither); strings escaped by nlohmann, invalid UTF-8 replaced by U+FFFD,
/// so the file is valid UTF-8 JSON whatever bytes a description holds.
/// Read it back with nlohmann::json::parse.

#include <nlohmann/json_fwd.hpp>

#include <string>

namespace tfservo::record
{
/// The document as text, without a final newline.
std::string jsonText(const nlohmann::ordered_json& document);

/// The same values on one line, `{"a": 1, "b": [1, 2]}` (a line of a JSON
/// Lines file such as a campaign's runs.jsonl; strings never hold a raw
/// newline, nlohmann escapes it).
std::string jsonLine(const nlohmann::ordered_json& document);

/// jsonText and a newline, written atomically and fsync'd
/// (writeFileAtomically, Durability::Synced): a JSON file is a run's result.
void writeJsonFile(const nlohmann::ordered_json& document, const std::string& path);

}  // namespace tfservo::record
