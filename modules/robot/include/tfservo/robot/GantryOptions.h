#pragma once
/// What the [robot] section describes: geometry, joint limits, start, speed
/// limits, limit policy and servo model of the gantry. A plain struct, SI
/// throughout; its INI schema (prismatic axes in m, revolute axes in deg, as
/// in the paper's tables) is robotSchema() of tfservo/robot/RobotSchema.h.

#include <tfservo/core/enum_names.h>
#include <tfservo/core/joints.h>
#include <tfservo/robot/GantryGeometry.h>

namespace tfservo::robot
{
/// The Afma6 gantry's joints: q1..q3 prismatic (its slides along the base's
/// x, y, z), q4..q6 revolute (its wrist).
inline constexpr int kGantryJoints = 6;
inline constexpr JointUnits kGantryUnits{kGantryJoints, 0b000111};
/// The gantry's joint limits.
using JointLimits = JointLimitsTpl<kGantryJoints>;

/// The shortest drive period the schema takes: with frame periods of at most
/// 10 s, a frame is at most 1e7 substeps (an int, and a finite run).
inline constexpr double kMinDynamicSubstep_s = 1e-6;

/// What the controller does when an axis reaches a hard stop.
enum class JointLimitPolicy
{
	Stop,  ///< the whole robot halts, as the Afma6 controller does
	Clamp  ///< the axis stays at its limit while pushed into it, others go on
};
constexpr EnumTable<JointLimitPolicy, 2> enumNames(JointLimitPolicy)
{
	return {{{JointLimitPolicy::Stop, "stop"}, {JointLimitPolicy::Clamp, "clamp"}}};
}

/// How a velocity command becomes motion over one frame period.
enum class ServoModel
{
	Ideal,	///< zero-order hold: q(k+1) = q(k) + dt qdot exactly
	Dynamic	 ///< Simbody forward dynamics under a torque-limited velocity loop
};
constexpr EnumTable<ServoModel, 2> enumNames(ServoModel)
{
	return {{{ServoModel::Ideal, "ideal"}, {ServoModel::Dynamic, "dynamic"}}};
}
using tfservo::toString;

struct GantryOptions
{
	JointLimits limits;	 ///< Table 1 of the paper by default
	Vector6d q_init;
	Vector6d dq_max;  ///< per-axis speed limit (m/s, rad/s)
	double wrist_offset_m = -0.06924;
	double coupling_56 = 0.009091;
	Eigen::Vector3d camera_mount_rxyz_rad;	///< R = Rx Ry Rz
	Eigen::Vector3d camera_mount_t_m;
	JointLimitPolicy on_joint_limit = JointLimitPolicy::Stop;
	ServoModel servo = ServoModel::Ideal;

	/// servo = dynamic: mass of each moving body (x carriage, y carriage,
	/// z column, three wrist links), kg; each body's inertia is that of a
	/// sphere of radius dynamic_body_radius_m.
	Vector6d dynamic_masses_kg;
	double dynamic_body_radius_m = 0.1;
	/// Closed-loop bandwidth of each axis velocity loop (Hz).
	Vector6d dynamic_bandwidth_hz;
	/// Drive limit per axis: N for prismatic, N m for revolute axes.
	Vector6d dynamic_effort_max;
	/// The drives' control period (and integration step), s; at least
	/// kMinDynamicSubstep_s.
	double dynamic_substep_s = 0.001;
	Eigen::Vector3d dynamic_gravity_mps2;

	GantryOptions();

	GantryGeometry geometry() const;
};

}  // namespace tfservo::robot
