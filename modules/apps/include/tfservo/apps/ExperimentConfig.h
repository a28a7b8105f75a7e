#pragma once
/// A whole experiment INI file: every section, parsed and validated once,
/// before anything runs. Unknown sections and keys are errors; so are bad
/// values (config::ConfigError names file, section, key, value, expectation).

#include <tfservo/apps/ExperimentOptions.h>
#include <tfservo/control/ControllerOptions.h>
#include <tfservo/robot/GantryOptions.h>
#include <tfservo/vision/CameraOptions.h>
#include <tfservo/vision/FeatureOptions.h>
#include <tfservo/vision/TargetOptions.h>

#include <string>
#include <vector>

namespace tfservo::apps
{
struct ExperimentConfig
{
	ExperimentOptions experiment;
	OutputOptions output;
	robot::GantryOptions robot;
	control::ControllerOptions controller;
	control::KalmanOptions kalman;
	vision::CameraOptions camera;
	vision::TargetOptions target;
	vision::FeatureOptions features;

	/// Reads `path`, applies the `--set section.key=value` overrides, and
	/// validates everything.
	static ExperimentConfig load(
		const std::string& path, const std::vector<std::string>& overrides = {});
	/// The same from INI text; `name` stands for the file in errors.
	static ExperimentConfig fromText(
		const std::string& text, const std::string& name,
		const std::vector<std::string>& overrides = {});

	/// Every section and key, defaults included, exactly reloadable:
	/// `tfservo-run effective.ini` reproduces the run.
	std::string effectiveIni() const;

	/// The section names of an experiment file, in file order.
	static const std::vector<std::string>& sectionNames();
};

}  // namespace tfservo::apps
