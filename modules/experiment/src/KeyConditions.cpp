#include "tfservo/experiment/KeyConditions.h"

#include <tfservo/experiment/ExperimentConfig.h>

#include <algorithm>

namespace tfservo::experiment
{
namespace
{
using Reason = std::optional<std::string>;

/// The reason of a key that acts only where `acts`: "with NOW (it acts with
/// WHERE)".
Reason unless(bool acts, const std::string& now, const std::string& where)
{
	if (acts) return std::nullopt;
	return "with " + now + " (it acts with " + where + ")";
}

/// The first reason of several conditions.
Reason firstOf(Reason a, Reason b) { return a ? a : b; }

template <class E>
std::string setting(const char* key, E value)
{
	return std::string(key) + " = " + toString(value);
}

bool fromImages(const ExperimentConfig& c) { return c.features.source == vision::FeatureSource::Image; }

Reason imagesOnly(const ExperimentConfig& c)
{
	return unless(fromImages(c), "[features] source = projection (no image)", "[features] source = image");
}

Reason tagOnly(const ExperimentConfig& c)
{
	return unless(
		vision::isTag(c.target.type), setting("[target] type", c.target.type), "[target] type = point or corners");
}

Reason lineOnly(const ExperimentConfig& c)
{
	return unless(
		c.target.type == vision::TargetType::Line, setting("[target] type", c.target.type), "[target] type = line");
}

/// What draws the target: the rendered images, or the 3D scene.
Reason drawnOnly(const ExperimentConfig& c)
{
	return unless(
		fromImages(c) || c.output.scene3d,
		"[features] source = projection and [output] scene3d = false (nothing draws the target)",
		"[features] source = image or [output] scene3d = true");
}

Reason recordedImagesOnly(const ExperimentConfig& c)
{
	return firstOf(
		unless(c.output.rawlog, "rawlog = false", "rawlog = true"),
		firstOf(
			imagesOnly(c),
			unless(c.output.images != record::ImageStorage::None, "images = none", "images = inline or external")));
}

Reason dynamicOnly(const ExperimentConfig& c)
{
	return unless(c.robot.servo == robot::ServoModel::Dynamic, "[robot] servo = ideal", "[robot] servo = dynamic");
}

Reason adaptiveOnly(const ExperimentConfig& c)
{
	return unless(c.controller.gain == control::GainMode::Adaptive, "gain = constant", "gain = adaptive");
}

Reason secondaryOnly(const ExperimentConfig& c, const control::JointLimitAvoidance& avoidance)
{
	const control::JointLimitAvoidance now = c.controller.jointLimitAvoidance();
	return unless(now == avoidance, setting("secondary", now), setting("secondary", avoidance));
}

Reason largeOnly(const ExperimentConfig& c)
{
	return unless(
		c.controller.projection == control::Projection::Large, setting("projection", c.controller.projection),
		"projection = large");
}

Reason limitsOnly(const ExperimentConfig& c, control::LimitMode mode)
{
	return unless(c.controller.limits == mode, setting("limits", c.controller.limits), setting("limits", mode));
}

Reason kalmanOnly(const ExperimentConfig& c)
{
	return unless(
		c.controller.target_motion == control::TargetMotion::Kalman,
		setting("[controller] target_motion", c.controller.target_motion), "[controller] target_motion = kalman");
}

/// Whether anything of the run draws from the seed.
bool random(const ExperimentConfig& c)
{
	const bool image_noise =
		fromImages(c) && (c.camera.noise_std > 0 || c.target.background == vision::Background::Texture);
	return image_noise || c.experiment.frame_drop_rate > 0 || !c.robot.joint_encoder_noise.isZero(0) ||
		   c.features.noise_px > 0;
}

/// The keys of a section that act only where `inert` says nothing.
struct Condition
{
	const char* section;
	std::vector<const char*> keys;
	Reason (*inert)(const ExperimentConfig&);
};

/// The keys that act only in some configurations; every other key acts in
/// all of them (or, unrecordedKeys, in none).
const std::vector<Condition>& conditions()
{
	using C = const ExperimentConfig&;
	using control::JointCost;
	using control::LimitMode;
	static const std::vector<Condition> table = {
		{"experiment", {"stop_error_theta_deg"}, [](C c) { return lineOnly(c); }},
		{"experiment",
		 {"seed"},
		 [](C c) {
			 return unless(
				 random(c), "nothing random in the run",
				 "[camera] noise_std > 0 or [target] background = texture with features from images, [experiment] "
				 "frame_drop_rate > 0, [robot] joint_encoder_noise > 0 or [features] noise_px > 0");
		 }},
		// images = none and overlay = false ask for what happens anyway.
		{"output",
		 {"images"},
		 [](C c) -> Reason {
			 if (c.output.images == record::ImageStorage::None) return std::nullopt;
			 return firstOf(unless(c.output.rawlog, "rawlog = false", "rawlog = true"), imagesOnly(c));
		 }},
		{"output", {"images_every"}, [](C c) { return recordedImagesOnly(c); }},
		{"output", {"overlay"}, [](C c) { return c.output.overlay ? recordedImagesOnly(c) : std::nullopt; }},
		{"robot",
		 {"base_link", "camera_link"},
		 [](C c) { return unless(c.robot.fromUrdf(), setting("model", c.robot.model), "model = urdf"); }},
		{"robot",
		 {"dynamic_masses_kg", "dynamic_body_radius_m", "dynamic_bandwidth_hz", "dynamic_effort_max",
		  "dynamic_substep_s", "dynamic_gravity_mps2"},
		 [](C c) { return dynamicOnly(c); }},
		{"controller",
		 {"lambda"},
		 [](C c) {
			 return unless(c.controller.gain == control::GainMode::Constant, "gain = adaptive", "gain = constant");
		 }},
		{"controller",
		 {"lambda_at_zero", "lambda_at_infinity", "lambda_slope_at_zero"},
		 [](C c) { return adaptiveOnly(c); }},
		{"controller",
		 {"depth_m"},
		 [](C c) {
			 return unless(
				 c.controller.depth_source == control::DepthSource::Config, "depth_source = true",
				 "depth_source = config");
		 }},
		{"controller",
		 {"beta"},
		 [](C c) {
			 const JointCost j = c.controller.secondary.joint;
			 return unless(
				 j == JointCost::Position || j == JointCost::Velocity || j == JointCost::Thresholds,
				 setting("secondary", c.controller.jointLimitAvoidance()),
				 "secondary = position, velocity or thresholds");
		 }},
		{"controller", {"alpha"}, [](C c) { return secondaryOnly(c, {JointCost::Velocity}); }},
		{"controller", {"rho"}, [](C c) { return secondaryOnly(c, {JointCost::Thresholds}); }},
		{"controller",
		 {"singularity_epsilon"},
		 [](C c) {
			 return unless(c.controller.secondary.singularity_K != 0, "singularity_K = 0", "singularity_K > 0");
		 }},
		{"controller", {"large_e0", "large_e1"}, [](C c) { return largeOnly(c); }},
		{"controller",
		 {"marey_variant", "marey_rho", "marey_rho1", "marey_lambda_tune"},
		 [](C c) {
			 return secondaryOnly(c, {JointCost::None, control::VelocityTerm::Marey});
		 }},
		{"controller", {"sns_ddq_max", "sns_margin"}, [](C c) { return limitsOnly(c, LimitMode::Sns); }},
		{"controller",
		 {"moveit_lower_singularity_threshold", "moveit_hard_stop_singularity_threshold",
		  "moveit_leaving_singularity_threshold_multiplier", "moveit_joint_limit_margins", "moveit_halt_all_joints"},
		 [](C c) { return limitsOnly(c, LimitMode::MoveitServo); }},
		{"kalman",
		 {"markov_time_s", "process_noise", "measurement_noise", "initial_acceleration_std"},
		 [](C c) { return kalmanOnly(c); }},
		{"camera", {"noise_std", "blur_sigma_px", "gain", "offset"}, [](C c) { return imagesOnly(c); }},
		{"target", {"tag_family", "tag_id"}, [](C c) { return firstOf(tagOnly(c), drawnOnly(c)); }},
		{"target", {"line_width_m"}, [](C c) { return firstOf(lineOnly(c), drawnOnly(c)); }},
		{"target", {"background", "background_grey"}, [](C c) { return imagesOnly(c); }},
		{"target", {"light_grey", "dark_grey"}, [](C c) { return drawnOnly(c); }},
		{"features",
		 {"apriltag_decimate", "apriltag_refine_edges", "apriltag_sigma_px", "roi_margin_px"},
		 [](C c) { return firstOf(tagOnly(c), imagesOnly(c)); }},
		{"features",
		 {"line_band_px", "line_canny_low", "line_canny_high", "line_hough_votes", "line_hough_window_deg"},
		 [](C c) { return firstOf(lineOnly(c), imagesOnly(c)); }},
		{"features", {"line_min_length_px"}, [](C c) { return lineOnly(c); }},
	};
	return table;
}

/// The defaults of `c`'s robot: what its keys are when the file leaves them
/// out (an arm's from its URDF, the controller's in its joints).
ExperimentConfig defaultsOf(const ExperimentConfig& c)
{
	ExperimentConfig d;
	if (c.robot.chain)
	{
		d.robot.model = c.robot.model;
		d.robot.adoptChain(c.robot.chain);
	}
	// tfservo.Controller's joints are no robot's (no chain).
	d.robot.units = c.robot.units;
	d.prepareSection(d.controller);
	return d;
}
}  // namespace

std::optional<std::string> inertReason(const ExperimentConfig& c, const std::string& section, const std::string& key)
{
	for (const Condition& k : conditions())
		for (const char* name : k.keys)
			if (section == k.section && key == name) return k.inert(c);
	return std::nullopt;
}

const std::vector<UnrecordedKey>& unrecordedKeys()
{
	static const std::vector<UnrecordedKey> keys = {
		{"features", "apriltag_threads", "the detector's threads: how fast it searches an image, not what it finds"},
	};
	return keys;
}

bool actsAsSet(const ExperimentConfig& c, const std::string& section, const std::string& key)
{
	return !inertReason(c, section, key) && c.value(section, key) != defaultsOf(c).value(section, key);
}

std::vector<KeyWarning> inertKeyWarnings(
	const ExperimentConfig& c, const config::ConfigText& text, const std::vector<std::string>& overrides)
{
	std::vector<KeyWarning> lines;
	std::optional<ExperimentConfig> defaults;
	// A key the text leaves out is at its default: most conditions are not
	// even asked (a campaign plans thousands of variants).
	for (const Condition& k : conditions())
	{
		if (std::none_of(k.keys.begin(), k.keys.end(), [&](const char* key) { return text.keyExists(k.section, key); }))
			continue;
		const Reason why = k.inert(c);
		if (!why) continue;
		if (!defaults) defaults = defaultsOf(c);
		for (const char* key : k.keys)
		{
			if (!text.keyExists(k.section, key)) continue;
			const auto value = c.value(k.section, key);
			if (value == defaults->value(k.section, key)) continue;
			// The last --set of the key is the one in effect, as ConfigError says.
			std::string where = text.name();
			const std::string prefix = std::string(k.section) + "." + key + "=";
			for (auto o = overrides.rbegin(); o != overrides.rend(); ++o)
				if (o->rfind(prefix, 0) == 0)
				{
					where += " (--set " + *o + ")";
					break;
				}
			lines.push_back(
				{k.section, key,
				 where + ": [" + k.section + "] " + key + " = '" + value.value_or("") + "' has no effect " + *why});
		}
	}
	return lines;
}

}  // namespace tfservo::experiment
