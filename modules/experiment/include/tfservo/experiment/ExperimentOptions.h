#pragma once
/// The [experiment] and [output] sections of an experiment INI file: plain
/// structs and their schemas.

#include <tfservo/config/Schema.h>
#include <tfservo/core/units.h>
#include <tfservo/record/ImageStorage.h>

#include <cstddef>
#include <cstdint>
#include <string>

namespace tfservo::experiment
{
/// The longest run name: "<name>.rawlog" and "<name>_Images" must fit a
/// file name (NAME_MAX, 255 bytes).
inline constexpr std::size_t kMaxNameLength = 248;

/// A run or campaign name, which names folders and files: 1 to
/// kMaxNameLength letters, digits, '_', '-' or '.', and not "." or "..".
bool isValidName(const std::string& name);
/// What isValidName accepts, in words.
std::string validNameExpected();

/// The longest frame period the schema takes (a 0.1 Hz camera), which bounds
/// the substeps of a dynamic servo's frame (robot::kMinDynamicSubstep_s).
inline constexpr double kMaxFramePeriod_s = 10;

/// The longest latency the schema takes, 11 hours at 25 Hz: the commands in
/// flight are held in memory, 64 bytes each (64 MB at this bound; 1e9 of
/// them would not fit).
inline constexpr int kMaxLatencyFrames = 1000000;

struct ExperimentOptions
{
	/// Names the output folder and the rawlog: letters, digits, '_', '-', '.'.
	std::string name = "experiment";
	std::string description;
	double frame_period_s = 0.04;  ///< one control iteration per video frame
	int max_frames = 3000;
	/// Point: |P - Pd| in pixels; line: |rho - rho*| * fx.
	double stop_error_px = 1.0;
	double stop_error_theta_rad = radiansFromDegrees(0.1);	///< line only; deg in the file
	/// The target lost for more than this many consecutive frames ends the
	/// run with status target_lost.
	int lost_frames_max = 5;
	std::uint64_t seed = 1;
	/// The command computed at frame k acts from frame k + latency_frames
	/// (the robot holds still before the first one arrives).
	int latency_frames = 0;
	/// The probability that a frame's image is lost (seeded): the detector
	/// sees nothing on it.
	double frame_drop_rate = 0.0;
};

struct OutputOptions
{
	bool rawlog = true;
	record::ImageStorage images = record::ImageStorage::Inline;
	int images_every = 1;  ///< record the image of one frame in this many
	/// Recorded images in colour with the features drawn on them (viz/Overlay.h);
	/// the detectors see the clean image either way.
	bool overlay = true;
	bool csv = true;
	/// Draw the run's figures (tfservo-plot) at its end; needs gnuplot.
	bool plots = false;
	/// <name>.3Dscene at the run's end (viz/RunScene.h).
	bool scene3d = true;
};

const config::Schema<ExperimentOptions>& experimentSchema();
const config::Schema<OutputOptions>& outputSchema();

/// For config::Loadable<...>.
inline const config::Schema<ExperimentOptions>& sectionSchema(const ExperimentOptions*) { return experimentSchema(); }
inline const config::Schema<OutputOptions>& sectionSchema(const OutputOptions*) { return outputSchema(); }

}  // namespace tfservo::experiment
