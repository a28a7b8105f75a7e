#pragma once
/// A whole experiment INI file: every section, parsed and validated once,
/// before anything runs. Unknown sections and keys are errors; so are bad
/// values (config::ConfigError names file, section, key, value, expectation).
/// Each section is a plain option struct with its schema; forEachSection()
/// is the one list of them that loading, saving and the key list share.

#include <tfservo/config/ConfigText.h>
#include <tfservo/control/ControllerSchema.h>
#include <tfservo/experiment/ExperimentOptions.h>
#include <tfservo/experiment/KeyConditions.h>
#include <tfservo/robot/RobotSchema.h>
#include <tfservo/vision/VisionSchema.h>

#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace tfservo::experiment
{
struct ExperimentConfig
{
	ExperimentOptions experiment;
	OutputOptions output;
	robot::RobotOptions robot;
	/// For the robot's joints (read after [robot]).
	control::ControllerOptions controller;
	control::KalmanParams kalman;
	vision::CameraOptions camera;
	vision::TargetOptions target;
	vision::FeatureOptions features;
	/// The keys set where they have no effect (KeyConditions.h), for the
	/// commands to show: the run goes on without them.
	std::vector<KeyWarning> warnings;

	/// Calls visit(options, schema) for every section, in file order.
	template <class Self, class Visit>
	static void forEachSection(Self& self, Visit&& visit)
	{
		visit(self.experiment, experimentSchema());
		visit(self.output, outputSchema());
		visit(self.robot, robot::robotSchema());
		visit(self.controller, control::controllerSchema());
		visit(self.kalman, control::kalmanSchema());
		visit(self.camera, vision::cameraSchema());
		visit(self.target, vision::targetSchema());
		visit(self.features, vision::featuresSchema());
	}

	/// Before a section is read: its defaults as the sections before it
	/// decide them ([controller]'s joint-space keys are the robot's joints).
	template <class Options>
	void prepareSection(Options&) const
	{}
	void prepareSection(control::ControllerOptions& o) const { o = control::ControllerOptions(robot.units); }
	/// Reads `path`, applies the `--set section.key=value` overrides, and
	/// validates everything.
	static ExperimentConfig load(const std::string& path, const std::vector<std::string>& overrides = {});
	/// The same from INI text; `name` stands for the file in errors.
	static ExperimentConfig fromText(
		const std::string& text, const std::string& name, const std::vector<std::string>& overrides = {});

	/// Every section and key, defaults included, exactly reloadable:
	/// `tfservo-run effective.ini` reproduces the run.
	std::string effectiveIni() const;
	/// One key's value as effective.ini writes it; nullopt for a key no
	/// section has.
	std::optional<std::string> value(const std::string& section, const std::string& key) const;
	/// The conditions of a real cell this run has on ("section.key", value
	/// as the file writes it), in the order of the sections: what the
	/// controller believes apart from the truth, the camera's and the
	/// loop's defects. Empty for an ideal run.
	std::vector<std::pair<std::string, std::string>> perturbations() const;

	/// The section names of an experiment file, in file order.
	static const std::vector<std::string>& sectionNames();
	/// Throws config::ConfigError naming the file and the first section of
	/// `text` that is none of these (a misspelt one would read as defaults).
	static void checkSections(const config::ConfigText& text);

	/// Every key of every section with its default, unit, accepted values
	/// and doc: a text list (`tfservo-run --list-keys`) or the Markdown key
	/// tables of docs/experiments.md.
	static std::string keyList();
	static std::string keyTablesMarkdown();
};

/// One experiment file with overrides, read and validated once, and its
/// variants by a few more overrides: variant(more) is exactly
/// ExperimentConfig::load(path, overrides + more) (same values, same
/// errors) but reads again only the sections that `more` names, about ten
/// times faster (a campaign's random starts differ by q_init and name only).
class ExperimentVariants
{
   public:
	/// Throws config::ConfigError for a file that cannot be read; a file
	/// whose configuration is invalid as it stands is not an error here,
	/// since more overrides may mend it (variant() then loads it whole).
	ExperimentVariants(const std::string& path, std::vector<std::string> overrides);
	ExperimentConfig variant(const std::vector<std::string>& more) const;
	/// variant(more).effectiveIni() of the `variant` it gave, written again
	/// only for the sections `more` names: a campaign hashes every run's.
	std::string effectiveIni(const ExperimentConfig& variant, const std::vector<std::string>& more) const;

   private:
	/// Whether variant(more) reads again only the sections `more` names.
	bool readsOnlyItsSections(const std::vector<std::string>& more) const;
	/// Whether `variant` (by `more`, read up to `section`) reads `section`
	/// again: `more` names it, or it is [controller] and the robot's joints
	/// changed (prepareSection).
	bool readsAgain(
		const std::string& section, const std::vector<std::string>& more, const ExperimentConfig& variant) const;

	std::string path_;
	std::vector<std::string> overrides_;
	config::ConfigText text_;  ///< the file with overrides_ applied
	std::optional<ExperimentConfig> parsed_;  ///< of text_, if valid
	std::vector<std::string> section_texts_;  ///< of parsed_, in forEachSection's order
};

}  // namespace tfservo::experiment
