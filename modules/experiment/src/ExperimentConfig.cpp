#include "tfservo/experiment/ExperimentConfig.h"

#include <tfservo/config/ConfigText.h>
#include <tfservo/config/readers.h>
#include <tfservo/experiment/KeyConditions.h>

#include <algorithm>

namespace tfservo::experiment
{
using config::ConfigError;
using config::ConfigText;

namespace
{
/// [features] desired and desired_pose against [target] type, the one rule
/// across sections.
void checkFeaturesForTarget(const ExperimentConfig& c, const ConfigText& text)
{
	const auto& f = c.features;
	const std::string type = vision::toString(c.target.type);
	auto fail = [&](const std::string& key, const std::string& expected, const std::string& why) {
		const std::string found = text.read_string(
			"features", key, key == "desired" ? config::formatVector(f.desired.data(), f.desired.size()) : "[]");
		throw ConfigError(
			text.name(), "features", key, found, expected + " with [target] type = " + type + " (" + why + ")");
	};
	if (c.target.type == vision::TargetType::Line && f.noise_px != 0)
		throw ConfigError(
			text.name(), "features", "noise_px", text.read_string("features", "noise_px", ""),
			"0 with [target] type = line (a line's noise is the image's: [camera] noise_std)");
	if (c.target.type != vision::TargetType::Corners)
	{
		if (f.desired.size() != 2) fail("desired", "2 numbers", "8 are the corners of type = corners");
		if (f.desired_pose) fail("desired_pose", "[]", "a desired pose is for type = corners");
	}
	else if (f.desired_pose && f.desired.size() == 8)
		fail("desired_pose", "[]", "8 desired values are listed: one or the other");
	else if (!f.desired_pose && f.desired.size() != 8)
		fail("desired", "8 numbers", "the 4 corners, or a desired_pose");
}

/// [controller] against the robot's joint count.
void checkControllerForRobot(const ExperimentConfig& c, const ConfigText& text)
{
	const int n = c.robot.joints();
	if (!c.robot.jacobianIsSquare() && c.controller.secondary.singularity_measure == SingularityMeasure::Det)
		throw ConfigError(
			text.name(), "controller", "singularity_measure",
			config::rawValue(text, "controller", "singularity_measure").value_or("det (default)"),
			"manipulability with a robot of " + std::to_string(n) + " joints (det J needs a square J: 6 joints)");
}

/// The rules over several sections, once they are all read.
void checkAcrossSections(const ExperimentConfig& c, const ConfigText& text)
{
	checkFeaturesForTarget(c, text);
	checkControllerForRobot(c, text);
	if (const auto expected = vision::desiredFeatureOutsideImage(c.features, c.target.type, c.camera.intrinsics))
	{
		std::string value;
		for (const double v : c.features.desired) value += (value.empty() ? "[" : " ") + config::formatDouble(v);
		throw ConfigError(
			text.name(), "features", "desired",
			config::rawValue(text, "features", "desired").value_or(value + "] (default)"), *expected);
	}
}

ExperimentConfig parse(const ConfigText& text)
{
	ExperimentConfig::checkSections(text);
	if (!text.keyExists("experiment", "name"))
		throw ConfigError(
			text.name(), "experiment", "name", "", "an experiment file with at least [experiment] name = ...");

	ExperimentConfig c;
	ExperimentConfig::forEachSection(c, [&](auto& options, const auto& schema) {
		c.prepareSection(options);
		schema.load(options, text);
	});
	checkAcrossSections(c, text);
	return c;
}

/// `e`, naming the override it came from when there is one.
[[noreturn]] void rethrowNamingOverride(const ConfigError& e, const std::vector<std::string>& overrides)
{
	// Say so when the offending value (or section) came from the command
	// line: the last --set of a key is the one in effect.
	const std::string prefix = e.section() + "." + (e.key().empty() ? "" : e.key() + "=");
	for (auto o = overrides.rbegin(); o != overrides.rend(); ++o)
		if (o->rfind(prefix, 0) == 0)
			throw ConfigError(e.file() + " (--set " + *o + ")", e.section(), e.key(), e.found(), e.expected());
	throw e;
}

ExperimentConfig withOverrides(ConfigText text, const std::vector<std::string>& overrides)
{
	for (const auto& o : overrides) text.applyOverride(o);
	try
	{
		ExperimentConfig c = parse(text);
		c.warnings = inertKeyWarnings(c, text, overrides);
		return c;
	}
	catch (const ConfigError& e)
	{
		rethrowNamingOverride(e, overrides);
	}
}

/// The section an override "section.key=value" names.
std::string overrideSection(const std::string& o) { return o.substr(0, o.find('.')); }

/// A Markdown table cell: '|' would end it, '<' start an HTML tag.
std::string cell(const std::string& s)
{
	std::string out;
	for (const char c : s) out += c == '|' ? "\\|" : c == '<' ? "&lt;" : c == '>' ? "&gt;" : std::string(1, c);
	return out;
}

/// The effective INI: its header, then each section's text as
/// section_text(index, options, schema) gives it.
template <typename SectionText>
std::string effectiveText(const ExperimentConfig& c, SectionText&& section_text)
{
	std::string out =
		"# tfservo effective configuration: every key, defaults included.\n"
		"# `tfservo-run` on this file reproduces the run.\n";
	std::size_t index = 0;
	ExperimentConfig::forEachSection(
		c, [&](const auto& options, const auto& schema) { out += "\n" + section_text(index++, options, schema); });
	return out;
}

}  // namespace

void ExperimentConfig::checkSections(const ConfigText& text)
{
	const auto& known = sectionNames();
	for (const auto& section : text.sections())
		if (std::find(known.begin(), known.end(), section) == known.end())
			throw ConfigError(
				text.name(), section, "", "",
				"a known section (did you mean [" + config::closestMatch(section, known) + "]?)");
}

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

ExperimentConfig ExperimentConfig::load(const std::string& path, const std::vector<std::string>& overrides)
{
	return withOverrides(ConfigText::fromFile(path), overrides);
}

ExperimentConfig ExperimentConfig::fromText(
	const std::string& text, const std::string& name, const std::vector<std::string>& overrides)
{
	return withOverrides(ConfigText::fromText(text, name), overrides);
}

ExperimentVariants::ExperimentVariants(const std::string& path, std::vector<std::string> overrides)
	: path_(path), overrides_(std::move(overrides)), text_(ConfigText::fromFile(path))
{
	for (const auto& o : overrides_) text_.applyOverride(o);
	try
	{
		parsed_ = parse(text_);
	}
	catch (const ConfigError&)
	{
		// variant() loads every variant whole and reports its own error.
		return;
	}
	ExperimentConfig::forEachSection(
		*parsed_, [&](const auto& options, const auto& schema) { section_texts_.push_back(schema.text(options)); });
}

bool ExperimentVariants::readsOnlyItsSections(const std::vector<std::string>& more) const
{
	const auto& known = ExperimentConfig::sectionNames();
	return parsed_ && std::all_of(more.begin(), more.end(), [&](const std::string& o) {
			   return std::find(known.begin(), known.end(), overrideSection(o)) != known.end();
		   });
}

bool ExperimentVariants::readsAgain(
	const std::string& section, const std::vector<std::string>& more, const ExperimentConfig& variant) const
{
	const bool named =
		std::any_of(more.begin(), more.end(), [&](const std::string& o) { return overrideSection(o) == section; });
	return named || (section == "controller" && variant.robot.units != parsed_->robot.units);
}

ExperimentConfig ExperimentVariants::variant(const std::vector<std::string>& more) const
{
	std::vector<std::string> all = overrides_;
	all.insert(all.end(), more.begin(), more.end());
	// A section the file does not have yet, or an invalid base: the whole
	// path, which reports the error.
	if (!readsOnlyItsSections(more)) return withOverrides(text_, all);

	ConfigText text = text_;
	for (const auto& o : more) text.applyOverride(o);
	ExperimentConfig c = *parsed_;
	try
	{
		// parse() as it reads these sections: defaults, then the file.
		ExperimentConfig::forEachSection(c, [&](auto& options, const auto& schema) {
			if (!readsAgain(schema.section(), more, c)) return;
			options = {};
			c.prepareSection(options);
			schema.load(options, text);
		});
		checkAcrossSections(c, text);
	}
	catch (const ConfigError& e)
	{
		rethrowNamingOverride(e, all);
	}
	c.warnings = inertKeyWarnings(c, text, all);
	return c;
}

std::string ExperimentVariants::effectiveIni(
	const ExperimentConfig& variant, const std::vector<std::string>& more) const
{
	if (!readsOnlyItsSections(more)) return variant.effectiveIni();
	// The sections variant() did not read again are parsed_'s.
	return effectiveText(variant, [&](std::size_t index, const auto& options, const auto& schema) {
		return readsAgain(schema.section(), more, variant) ? schema.text(options) : section_texts_[index];
	});
}

std::string ExperimentConfig::effectiveIni() const
{
	return effectiveText(
		*this, [](std::size_t, const auto& options, const auto& schema) { return schema.text(options); });
}

std::optional<std::string> ExperimentConfig::value(const std::string& section, const std::string& key) const
{
	std::optional<std::string> v;
	forEachSection(*this, [&](const auto& options, const auto& schema) {
		if (schema.section() == section) v = schema.value(options, key);
	});
	return v;
}

std::vector<std::pair<std::string, std::string>> ExperimentConfig::perturbations() const
{
	const std::vector<std::pair<std::string, bool>> on = {
		{"experiment.latency_frames", experiment.latency_frames != 0},
		{"experiment.frame_drop_rate", experiment.frame_drop_rate != 0},
		{"robot.controller_mount_error_rxyz_deg", !robot.controller_mount_error_rxyz_rad.isZero(0)},
		{"robot.controller_mount_error_t_m", !robot.controller_mount_error_t_m.isZero(0)},
		{"robot.joint_encoder_noise", !robot.joint_encoder_noise.isZero(0)},
		{"robot.joint_encoder_bias", !robot.joint_encoder_bias.isZero(0)},
		{"controller.depth_scale", controller.depth_scale != 1},
		{"camera.controller_intrinsics_error", !camera.controller_intrinsics_error.isZero(0)},
		{"camera.noise_std", camera.noise_std != 0},
		{"camera.blur_sigma_px", camera.blur_sigma_px != 0},
		{"camera.gain", camera.gain != 1},
		{"camera.offset", camera.offset != 0},
		{"features.noise_px", features.noise_px != 0}};
	std::vector<std::pair<std::string, std::string>> list;
	forEachSection(*this, [&](const auto& options, const auto& schema) {
		for (const auto& [name, active] : on)
		{
			if (!active || name.rfind(schema.section() + ".", 0) != 0) continue;
			// One that has no effect here is no condition of the run.
			const std::string key = name.substr(schema.section().size() + 1);
			if (!inertReason(*this, schema.section(), key)) list.emplace_back(name, *schema.value(options, key));
		}
	});
	return list;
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
		out += "### [" + schema.section() +
			   "]\n\n| key | default | unit | accepted | meaning |\n| --- | --- | --- | --- | --- |\n";
		for (const config::KeyDoc& k : schema.docs())
			out += "| `" + k.key + "` | " + (k.default_value.empty() ? "(empty)" : "`" + k.default_value + "`") +
				   " | " + cell(k.unit) + " | " + cell(k.accepted) + " | " + cell(k.doc) + " |\n";
		out += "\n";
	});
	return out;
}

}  // namespace tfservo::experiment
