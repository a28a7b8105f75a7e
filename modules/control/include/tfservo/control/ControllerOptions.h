#pragma once
/// The [controller] and [kalman] INI sections, read into the plain
/// ControllerParams / KalmanParams that the (MRPT-free) controller takes.

#include <mrpt/config/CLoadableOptions.h>
#include <tfservo/control/TargetMotionKalman.h>
#include <tfservo/control/TaskFunctionController.h>

#include <string>
#include <vector>

namespace tfservo::control
{
struct ControllerOptions : public mrpt::config::CLoadableOptions
{
	ControllerParams params;

	/// Reads [section] and validates it; throws config::ConfigError naming
	/// the key and what was expected. Unknown keys are errors too.
	void loadFromConfigFile(
		const mrpt::config::CConfigFileBase& source,
		const std::string& section) override;
	/// Writes every key, defaults included, so that the file reloads to the
	/// identical options.
	void saveToConfigFile(
		mrpt::config::CConfigFileBase& target,
		const std::string& section) const override;
	void dumpToTextStream(std::ostream& out) const override;

	static const std::vector<std::string>& keys();
};

struct KalmanOptions : public mrpt::config::CLoadableOptions
{
	KalmanParams params;

	void loadFromConfigFile(
		const mrpt::config::CConfigFileBase& source,
		const std::string& section) override;
	void saveToConfigFile(
		mrpt::config::CConfigFileBase& target,
		const std::string& section) const override;
	void dumpToTextStream(std::ostream& out) const override;

	static const std::vector<std::string>& keys();
};

}  // namespace tfservo::control
