#pragma once
/// The starts of a [random.NAME] section: each start's q_init and, when
/// asked, where the target is seen in the start's image, drawn from the
/// section's seed alone, so that every method of the section (its grid
/// points) and every section with the same keys gets the same starts.
///
///   starts = uniform            q uniform in the limits, `margin` of each
///                               range kept clear (the draws of every
///                               earlier tfservo: the same seed, the same q)
///   starts = near_limits        near_limits_joints joints drawn inside their
///                               activation zone, within rho (the base's
///                               [controller] rho) of the limit the primary
///                               task drives them to; the others uniform
///   starts = near_singularity   a robot singular at one joint value
///                               (robot::RobotOptions::singularJoint, the
///                               gantry's q5 = 90 deg): that joint within
///                               singularity_band of it, the others
///                               uniform; any robot with
///                               singularity_quantile: q uniform, kept where
///                               the singularity measure is in that lowest
///                               fraction of its values over uniform starts
///   target_in_view_margin_px    the target's centre drawn uniformly in the
///                               initial image, the whole tag at least that
///                               far inside it, at the base pose's depth and
///                               orientation (pose_frame = camera_init)

#include <tfservo/core/enum_names.h>
#include <tfservo/core/joints.h>
#include <tfservo/experiment/ExperimentConfig.h>

#include <atomic>
#include <limits>
#include <optional>
#include <string>
#include <vector>

namespace tfservo::campaign
{
enum class StartKind
{
	Uniform,
	NearLimits,
	NearSingularity
};
constexpr EnumTable<StartKind, 3> enumNames(StartKind)
{
	return {
		{{StartKind::Uniform, "uniform"},
		 {StartKind::NearLimits, "near_limits"},
		 {StartKind::NearSingularity, "near_singularity"}}};
}
using tfservo::toString;

/// The start keys of a [random.NAME] section (SI; NaN: not set).
struct StartOptions
{
	StartKind kind = StartKind::Uniform;
	int count = 0;
	int seed = 1;
	double margin = 0.05;  ///< fraction of each range kept clear (uniform joints)
	int near_limits_joints = 2;
	/// The band around the robot's singular joint value (rad; the gantry's
	/// q5 = 90 deg); 5 deg when neither this nor singularity_quantile is set.
	double singularity_band = std::numeric_limits<double>::quiet_NaN();
	/// The fraction of uniform starts nearest to a singularity (any robot);
	/// 0.05 for an arm when not set.
	double singularity_quantile = std::numeric_limits<double>::quiet_NaN();
	double target_in_view_margin_px = std::numeric_limits<double>::quiet_NaN();
};

/// The uniform starts the quantile of singularity_quantile is taken over.
constexpr int kSingularityCalibrationStarts = 10000;
/// Draws of q (near_singularity by quantile) or of the target's position
/// for one start before the section is refused.
constexpr int kMaxStartTries = 10000;
/// The band around a singular joint value when none is given.
constexpr double kDefaultSingularityBand = 5.0 * M_PI / 180.0;
constexpr double kDefaultSingularityQuantile = 0.05;

struct Start
{
	JointVectorX q;
	/// target.pose (x y z yaw pitch roll, SI) when the target is drawn.
	std::optional<Vector6d> target_pose;

	/// The start as overrides of the base: robot.q_init and, when drawn,
	/// target.pose, in the file's units.
	std::vector<std::string> overrides(const JointUnits& units) const;
};

/// The section's starts from `base` (its limits, rho, camera and target).
/// Throws config::ConfigError naming `file`, `section` and the key when the
/// keys do not fit the base (near_limits_joints beyond its joints, a
/// singularity_band for a robot without a singular joint value or beside
/// singularity_quantile, a band outside that joint's limits, a target that is not a tag in the start's camera
/// frame or that does not fit inside the margin) or when no start is found
/// within kMaxStartTries draws. Once `*stop` is set (may be null) it draws
/// no more: fewer starts than the count.
std::vector<Start> drawStarts(
	const StartOptions& options, const experiment::ExperimentConfig& base, const std::string& file,
	const std::string& section, const std::atomic<bool>* stop = nullptr);

}  // namespace tfservo::campaign
