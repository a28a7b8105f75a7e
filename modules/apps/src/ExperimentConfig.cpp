#include <tfservo/apps/ExperimentConfig.h>
#include <tfservo/config/ConfigText.h>
#include <tfservo/config/readers.h>

#include <algorithm>

namespace tfservo::apps
{
using config::ConfigError;
using config::ConfigText;

namespace
{
ExperimentConfig parse(const ConfigText& text)
{
	const auto& known = ExperimentConfig::sectionNames();
	for (const auto& section : text.sections())
		if (std::find(known.begin(), known.end(), section) == known.end())
			throw ConfigError(
				text.name(), section, "", "",
				"a known section (did you mean [" +
					config::closestMatch(section, known) + "]?)");
	if (!text.keyExists("experiment", "name"))
		throw ConfigError(
			text.name(), "experiment", "name", "",
			"an experiment file with at least [experiment] name = ...");

	ExperimentConfig c;
	ExperimentConfig::forEachSection(c, [&](auto& options, const auto& schema) { schema.load(options, text); });
	// The rule over several sections, once they are all read.
	if (const auto expected = vision::desiredFeatureOutsideImage(c.features, c.target.type, c.camera.intrinsics))
		throw ConfigError(
			text.name(), "features", "desired",
			config::rawValue(text, "features", "desired").value_or(config::formatVector<2>(c.features.desired) + " (default)"),
			*expected);
	return c;
}

ExperimentConfig withOverrides(
	ConfigText text, const std::vector<std::string>& overrides)
{
	for (const auto& o : overrides) text.applyOverride(o);
	try
	{
		return parse(text);
	}
	catch (const ConfigError& e)
	{
		// Say so when the offending value (or section) came from the
		// command line: the last --set of a key is the one in effect.
		const std::string prefix = e.section() + "." + (e.key().empty() ? "" : e.key() + "=");
		for (auto o = overrides.rbegin(); o != overrides.rend(); ++o)
			if (o->rfind(prefix, 0) == 0)
				throw ConfigError(
					e.file() + " (--set " + *o + ")", e.section(), e.key(),
					e.found(), e.expected());
		throw;
	}
}

/// A Markdown table cell: '|' would end it, '<' start an HTML tag.
std::string cell(const std::string& s)
{
	std::string out;
	for (const char c : s) out += c == '|' ? "\\|" : c == '<' ? "&lt;"
												 : c == '>'	  ? "&gt;"
															  : std::string(1, c);
	return out;
}
}  // namespace

const std::vector<std::string>& ExperimentConfig::sectionNames()
{
	static const std::vector<std::string> names = [] {
		std::vector<std::string> n;
		const ExperimentConfig c;
		forEachSection(c, [&](const auto&, const auto& schema) { n.push_back(schema.section()); });
		return n;
	}();
	return names;
}

ExperimentConfig ExperimentConfig::load(
	const std::string& path, const std::vector<std::string>& overrides)
{
	return withOverrides(ConfigText::fromFile(path), overrides);
}

ExperimentConfig ExperimentConfig::fromText(
	const std::string& text, const std::string& name,
	const std::vector<std::string>& overrides)
{
	return withOverrides(ConfigText::fromText(text, name), overrides);
}

std::string ExperimentConfig::effectiveIni() const
{
	std::string out =
		"# tfservo effective configuration: every key, defaults included.\n"
		"# `tfservo-run` on this file reproduces the run.\n";
	forEachSection(*this, [&](const auto& options, const auto& schema) { out += "\n" + schema.text(options); });
	return out;
}

std::string ExperimentConfig::keyList()
{
	std::string out;
	const ExperimentConfig c;
	forEachSection(c, [&](const auto&, const auto& schema) {
		out += "[" + schema.section() + "]\n";
		for (const config::KeyDoc& k : schema.docs())
		{
			out += "  " + k.key + " = " + k.default_value;
			if (!k.unit.empty()) out += " (" + k.unit + ")";
			out += "\n      " + k.doc + " (accepted: " + k.accepted + ")\n";
		}
	});
	return out;
}

std::string ExperimentConfig::keyTablesMarkdown()
{
	std::string out;
	const ExperimentConfig c;
	forEachSection(c, [&](const auto&, const auto& schema) {
		out += "### [" + schema.section() + "]\n\n| key | default | unit | accepted | meaning |\n| --- | --- | --- | --- | --- |\n";
		for (const config::KeyDoc& k : schema.docs())
			out += "| `" + k.key + "` | " + (k.default_value.empty() ? "(empty)" : "`" + k.default_value + "`") + " | " + cell(k.unit) + " | " + cell(k.accepted) + " | " +
				   cell(k.doc) + " |\n";
		out += "\n";
	});
	return out;
}

}  // namespace tfservo::apps
