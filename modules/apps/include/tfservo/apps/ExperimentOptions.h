#pragma once
/// The [experiment] and [output] sections of an experiment INI file.

#include <mrpt/config/CLoadableOptions.h>
#include <tfservo/record/RawlogWriter.h>

#include <cstdint>
#include <string>
#include <vector>

namespace tfservo::apps
{
struct ExperimentOptions : public mrpt::config::CLoadableOptions
{
	/// Names the output folder and the rawlog: letters, digits, '_', '-', '.'.
	std::string name = "experiment";
	std::string description;
	double frame_period_s = 0.04;  ///< one control iteration per video frame
	int max_frames = 3000;
	/// Point: |P - Pd| in pixels; line: |rho - rho*| * fx.
	double stop_error_px = 1.0;
	double stop_error_theta_rad;  ///< line only; deg in the file
	/// The target lost for more than this many consecutive frames ends the
	/// run with status target_lost.
	int lost_frames_max = 5;
	std::uint64_t seed = 1;

	ExperimentOptions();

	void loadFromConfigFile(
		const mrpt::config::CConfigFileBase& source,
		const std::string& section) override;
	void saveToConfigFile(
		mrpt::config::CConfigFileBase& target,
		const std::string& section) const override;
	void dumpToTextStream(std::ostream& out) const override;
	static const std::vector<std::string>& keys();
};

struct OutputOptions : public mrpt::config::CLoadableOptions
{
	bool rawlog = true;
	record::ImageStorage images = record::ImageStorage::Inline;
	int images_every = 1;  ///< record the image of one frame in this many
	bool csv = true;
	/// Draw the run's figures (tfservo-plot) at its end; needs gnuplot.
	bool plots = false;

	void loadFromConfigFile(
		const mrpt::config::CConfigFileBase& source,
		const std::string& section) override;
	void saveToConfigFile(
		mrpt::config::CConfigFileBase& target,
		const std::string& section) const override;
	void dumpToTextStream(std::ostream& out) const override;
	static const std::vector<std::string>& keys();
};

}  // namespace tfservo::apps
