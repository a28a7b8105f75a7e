#include "tfservo/robot/RobotSchema.h"

#include <tfservo/config/JointKeys.h>
#include <tfservo/config/paths.h>

#include <map>
#include <mutex>
#include <tuple>

namespace tfservo::robot
{
namespace
{
namespace fs = std::filesystem;
using config::ConfigError;
using config::ElementRule;
using config::field;
using config::JointSign;
using config::jointVector;
using config::Range;
namespace units = config::units;

using O = RobotOptions;

std::string displayValue(const O& o, int joint, double si)
{
	return formatDouble(o.units.toDisplay(joint, si)) + " " + o.units.displayName(joint);
}

ElementRule positive(const char* what) { return {Range::positive(), what}; }

/// What a URDF arm's file says of joint i's `attribute` (velocity, effort)
/// when it gives none.
std::string urdfLimitSays(const O& o, int i, const char* attribute)
{
	if (!o.chain) return o.jointName(i) + " has none";
	const UrdfJoint& j = o.chain->joints[static_cast<std::size_t>(i)];
	const double value = std::string(attribute) == "velocity" ? j.velocity : j.effort;
	return "<joint name=\"" + j.name + "\"> of " + o.chain->file + " gives " + attribute + " " + formatDouble(value) +
		   " (0 or less, or no <limit>: none)";
}

/// A key of the gantry's own, which says nothing of an arm: set with
/// model = urdf it would be ignored, and the user misled. `differs` tells
/// whether the file changed it from the gantry's default.
void afma6Only(
	config::Schema<O>& s, const std::string& key, bool (*differs)(const GantryOptions&, const GantryOptions&))
{
	s.check(key, [key, differs](const O& o) -> std::optional<std::string> {
		if (o.model != RobotModel::Urdf || !differs(o.afma6, GantryOptions())) return std::nullopt;
		return "no " + key + " with model = urdf (an afma6 key: the arm's geometry and masses are its URDF's)";
	});
}

/// The chains loaded so far, by file, its time and size, and the two links:
/// a campaign's thousands of variants parse each file once.
std::shared_ptr<const UrdfChain> cachedChain(const fs::path& path, const std::string& base, const std::string& tip)
{
	static std::mutex mutex;
	static std::map<
		std::tuple<std::string, std::string, std::string, std::int64_t, std::uintmax_t>,
		std::shared_ptr<const UrdfChain>>
		chains;
	std::error_code ec;
	const auto time = fs::last_write_time(path, ec).time_since_epoch().count();
	const auto size = fs::file_size(path, ec);
	const auto key = std::make_tuple(path.string(), base, tip, static_cast<std::int64_t>(time), size);
	{
		const std::lock_guard<std::mutex> lock(mutex);
		if (const auto it = chains.find(key); it != chains.end()) return it->second;
	}
	auto chain = std::make_shared<const UrdfChain>(loadUrdfChain(path.string(), base, tip));
	const std::lock_guard<std::mutex> lock(mutex);
	return chains.emplace(key, std::move(chain)).first->second;
}

/// urdf_file as effective.ini writes it, to find the same file from the run's
/// folder: a shipped arm by its name, any other file by its absolute path.
std::string writtenUrdfFile(const O& o)
{
	if (o.urdf_path.empty() || o.urdf_path == (config::sharedDataDir() / "robots" / o.urdf_file).string())
		return o.urdf_file;
	return fs::absolute(o.urdf_path).lexically_normal().string();
}

/// model = urdf: the chain of urdf_file between base_link and camera_link,
/// and with it the joint space the keys after it are read in.
void loadChain(O& o, const mrpt::config::CConfigFileBase& source, const std::string& section)
{
	const std::string ini = config::sourceName(source);
	if (o.model == RobotModel::Afma6)
	{
		if (!o.urdf_file.empty())
			throw ConfigError(ini, section, "urdf_file", o.urdf_file, "no file with model = afma6 (or model = urdf)");
		return;
	}
	if (o.urdf_file.empty())
		throw ConfigError(ini, section, "urdf_file", "", "a URDF file with model = urdf (e.g. panda.urdf)");
	const fs::path path = resolveUrdfFile(o.urdf_file, ini);
	try
	{
		o.adoptChain(cachedChain(path, o.base_link, o.camera_link));
	}
	catch (const std::exception& e)	 // UrdfError among them
	{
		throw ConfigError(ini, section, "urdf_file", o.urdf_file, "a URDF arm; " + std::string(e.what()));
	}
	o.urdf_path = path.string();
}
}  // namespace

fs::path resolveUrdfFile(const std::string& urdf_file, const std::string& ini)
{
	const fs::path file(urdf_file);
	if (file.is_absolute()) return file;
	// A name the system refuses (too long, say) exists nowhere: the loader's
	// error names it, instead of a filesystem_error from here.
	std::error_code ec;
	const fs::path beside_ini = fs::path(ini).parent_path() / file;
	if (fs::exists(beside_ini, ec)) return beside_ini;
	const fs::path shipped = config::sharedDataDir() / "robots" / file;
	if (fs::exists(shipped, ec)) return shipped;
	return beside_ini;
}

const config::Schema<RobotOptions>& robotSchema()
{
	return config::schemaOnce<O>("robot", [](config::Schema<O>& s) {
		s.choice("model", field(&O::model), "the Afma6 gantry of the paper, or a serial arm from urdf_file");
		s.custom(
			"urdf_file", "", "a file name (empty with model = afma6)",
			"model = urdf: the arm's file, relative to this file, then share/tfservo/robots/ (viper850.urdf, "
			"ur5e.urdf, panda.urdf, iiwa14.urdf)",
			[](O& o, const std::string& text) { o.urdf_file = text; }, writtenUrdfFile);
		s.text(
			"base_link", field(&O::base_link), "model = urdf: the link the arm stands on (the base frame)", {},
			"a link of urdf_file");
		s.text(
			"camera_link", field(&O::camera_link), "model = urdf: the link carrying the camera (end of the chain)", {},
			"a link of urdf_file");
		s.derive(loadChain);
		jointVector(
			s, "q_min", field(&O::limits, &JointLimitsX::q_min),
			"lower joint limits (afma6: Table 1 of the paper; urdf: its <limit>s)", config::kJointPosition,
			JointSign::Any);
		jointVector(
			s, "q_max", field(&O::limits, &JointLimitsX::q_max),
			"upper joint limits (afma6: Table 1 of the paper; urdf: its <limit>s)", config::kJointPosition,
			JointSign::Any);
		s.check("q_max", [](const O& o) -> std::optional<std::string> {
			for (int i = 0; i < o.joints(); ++i)
				if (!std::isfinite(o.limits.q_min[i]) || !std::isfinite(o.limits.q_max[i]))
					return "finite limits on every joint (" + o.jointName(i) +
						   " is continuous: give it limits in q_min and q_max; the strategies and the margins "
						   "measure against them)";
			for (int i = 0; i < o.joints(); ++i)
				if (!(o.limits.q_min[i] < o.limits.q_max[i]))
					return "q_max > q_min on every joint (" + o.jointName(i) + ": max " +
						   displayValue(o, i, o.limits.q_max[i]) + ", min " + displayValue(o, i, o.limits.q_min[i]) +
						   ")";
			return std::nullopt;
		});
		jointVector(
			s, "q_init", field(&O::q_init), "joint position at the start (urdf: the middle of the limits by default)",
			config::kJointPosition, JointSign::Any);
		s.check("q_init", [](const O& o) -> std::optional<std::string> {
			const JointLimitsX& l = o.limits;
			for (int i = 0; i < o.joints(); ++i)
				if (!(o.q_init[i] >= l.q_min[i] && o.q_init[i] <= l.q_max[i]))
					return "every joint within [q_min, q_max] (" + o.jointName(i) + " = " +
						   displayValue(o, i, o.q_init[i]) + " outside [" + displayValue(o, i, l.q_min[i]) + ", " +
						   displayValue(o, i, l.q_max[i]) + "])";
			return std::nullopt;
		});
		jointVector(
			s, "dq_max", field(&O::dq_max),
			"speed limit per joint; a faster command is scaled down whole (urdf: its <limit> velocity)",
			config::kJointRate, JointSign::Positive);
		s.check("dq_max", [](const O& o) -> std::optional<std::string> {
			for (int i = 0; i < o.joints(); ++i)
				if (!std::isfinite(o.dq_max[i]))
					return "a speed limit for every joint: " + urdfLimitSays(o, i, "velocity") +
						   ", so dq_max in [robot] must give one (" + std::to_string(o.joints()) + " numbers, " +
						   config::kJointRate.names(o.units) + ")";
			return std::nullopt;
		});
		// Bounds of the robot's size: beyond them Simbody's inertia
		// arithmetic overflows (NaN inertia: an exception in the run).
		s.number(
			"wrist_offset_m", field(&O::afma6, &GantryOptions::wrist_offset_m), "afma6: L between the q5 and q6 axes",
			Range::closed(-10, 10), units::m);
		s.number(
			"coupling_56", field(&O::afma6, &GantryOptions::coupling_56), "afma6: gamma: the wrist turns q6 - gamma q5",
			Range::open(-1, 1));
		s.vector<3>(
			"camera_mount_rxyz_deg", field(&O::camera_mount_rxyz_rad),
			"end effector (urdf: camera_link) -> camera rotation, R = Rx Ry Rz (urdf: 0 0 0 by default)",
			units::degrees3);
		s.vector<3>(
			"camera_mount_t_m", field(&O::camera_mount_t_m),
			"end effector (urdf: camera_link) -> camera translation (urdf: 0 0 0 by default)", units::metres3);
		s.vector<3>(
			"controller_mount_error_rxyz_deg", field(&O::controller_mount_error_rxyz_rad),
			"what the controller believes: the camera mount composed with this rotation, R = Rx Ry Rz (its camera "
			"Jacobian; the robot moves the true camera)",
			units::degrees3);
		s.vector<3>(
			"controller_mount_error_t_m", field(&O::controller_mount_error_t_m),
			"what the controller believes: the camera mount composed with this translation (in the camera frame)",
			units::metres3);
		jointVector(
			s, "joint_encoder_noise", field(&O::joint_encoder_noise),
			"Gaussian noise (sd) on each joint position the controller reads, drawn per frame", config::kJointPosition,
			JointSign::NonNegative);
		jointVector(
			s, "joint_encoder_bias", field(&O::joint_encoder_bias),
			"constant error of each joint position the controller reads", config::kJointPosition, JointSign::Any);
		s.choice(
			"on_joint_limit", field(&O::on_joint_limit), "a joint at a hard stop halts the robot, or stays clamped");
		s.choice(
			"servo", field(&O::servo),
			"exact zero-order hold, or Simbody dynamics under a velocity loop per joint (urdf: with its <inertial>s)");
		s.vector<6>(
			"dynamic_masses_kg", field(&O::afma6, &GantryOptions::dynamic_masses_kg),
			"afma6, servo = dynamic: x carriage, y carriage, z column, wrist links (urdf: its <inertial>s)",
			{units::kg, units::kg, units::kg, units::kg, units::kg, units::kg}, positive("6 positive masses (kg)"));
		s.number(
			"dynamic_body_radius_m", field(&O::afma6, &GantryOptions::dynamic_body_radius_m),
			"afma6, servo = dynamic: inertia of a sphere of this radius", Range::closed(1e-3, 10), units::m);
		afma6Only(s, "wrist_offset_m", [](const GantryOptions& a, const GantryOptions& d) {
			return a.wrist_offset_m != d.wrist_offset_m;
		});
		afma6Only(s, "coupling_56", [](const GantryOptions& a, const GantryOptions& d) {
			return a.coupling_56 != d.coupling_56;
		});
		afma6Only(s, "dynamic_masses_kg", [](const GantryOptions& a, const GantryOptions& d) {
			return a.dynamic_masses_kg != d.dynamic_masses_kg;
		});
		afma6Only(s, "dynamic_body_radius_m", [](const GantryOptions& a, const GantryOptions& d) {
			return a.dynamic_body_radius_m != d.dynamic_body_radius_m;
		});
		jointVector(
			s, "dynamic_bandwidth_hz", field(&O::dynamic_bandwidth_hz),
			"servo = dynamic: velocity-loop bandwidth per joint (urdf: 8 Hz each by default)", config::kJointBandwidth,
			JointSign::Positive);
		jointVector(
			s, "dynamic_effort_max", field(&O::dynamic_effort_max),
			"servo = dynamic: drive limit per joint (urdf: its <limit> effort; 0: none, refused by servo = dynamic)",
			config::kJointEffort, JointSign::NonNegative);
		s.number(
			"dynamic_substep_s", field(&O::dynamic_substep_s), "servo = dynamic: drive period = integration step",
			Range::closed(kMinDynamicSubstep_s, 0.1), units::s);
		s.vector<3>(
			"dynamic_gravity_mps2", field(&O::dynamic_gravity_mps2),
			"servo = dynamic: gravity in the base frame (afma6: z down; urdf: z up, 0 0 -9.81 by default)",
			{config::Unit{"m/s^2"}, config::Unit{"m/s^2"}, config::Unit{"m/s^2"}},
			{Range::closed(-1000, 1000), "3 numbers in [-1000, 1000] (m/s^2, 100 g)"});
		s.check("dynamic_effort_max", [](const O& o) -> std::optional<std::string> {
			if (o.servo != ServoModel::Dynamic) return std::nullopt;
			for (int i = 0; i < o.joints(); ++i)
				if (!(o.dynamic_effort_max[i] > 0))
					return "a drive limit > 0 for every joint with servo = dynamic (" + urdfLimitSays(o, i, "effort") +
						   "; dynamic_effort_max in [robot] gives them)";
			return std::nullopt;
		});
		s.check("servo", [](const O& o) -> std::optional<std::string> {
			if (o.servo != ServoModel::Dynamic || !o.chain) return std::nullopt;
			if (const std::string gap = missingInertial(*o.chain); !gap.empty())
				return "servo = ideal, or an <inertial> with a mass and a positive-definite inertia on every moving "
					   "body of the arm (" +
					   gap + ")";
			return std::nullopt;
		});
	});
}

}  // namespace tfservo::robot
