#pragma once
/// What every simulated robot does with a velocity command, whatever its
/// kinematics: the speed limit scales the whole command, and the hard stops
/// keep every joint within [q_min, q_max] (on_joint_limit = stop halts the
/// robot at the first contact, clamp holds the joint there). The Gantry and
/// the URDF arms step through these, for N = 6 and for a run-time N.

#include <tfservo/core/joints.h>
#include <tfservo/robot/GantryOptions.h>

#include <array>
#include <cstdint>
#include <limits>
#include <stdexcept>
#include <string>

namespace tfservo::robot
{
/// What happened during one step of a robot with N joints.
template <int N>
struct StepReportTpl
{
	/// The command after velocity saturation (what the drives were given).
	JointVector<N> qdot_applied = JointVector<N>::Zero(N == Eigen::Dynamic ? 0 : N);
	/// min_i(dq_max_i / |qdot_i|) when saturating, else 1.
	double saturation_scale = 1.0;
	/// Bit i set: a hard stop blocked joint i during this step.
	std::uint8_t hit_mask = 0;
	/// Time within the step at which each hit happened (s); NaN where none.
	std::array<double, kMaxJoints> hit_time_s;
	/// on_joint_limit = stop has halted the robot (this step or before).
	bool halted = false;

	StepReportTpl() { hit_time_s.fill(std::numeric_limits<double>::quiet_NaN()); }
	bool hit(int axis) const { return (hit_mask >> axis) & 1u; }
	bool anyHit() const { return hit_mask != 0; }
};
using StepReport = StepReportTpl<kGantryJoints>;
using StepReportX = StepReportTpl<Eigen::Dynamic>;

/// The drives of servo = dynamic for N joints: per joint a velocity loop
/// whose effort is limited.
template <int N>
struct DriveSettings
{
	JointVector<N> bandwidth_hz;  ///< closed-loop bandwidth of each velocity loop
	JointVector<N> effort_max;	///< per joint: N (prismatic), N m (revolute)
	double substep_s = 0.001;  ///< the drives' control period = integration step
};

/// Scales the whole vector by min_i(dq_max_i / |qdot_i|) when any component
/// exceeds its limit, so the direction of motion is kept. Returns the scale.
template <int N>
double saturateVelocity(const JointVector<N>& qdot, const JointVector<N>& dq_max, JointVector<N>& saturated);

/// The hard stops of a robot between steps: halted (stop policy) and the
/// joints held against a stop (clamp policy).
struct HardStops
{
	bool halted = false;
	/// clamp policy: +1 held at max, -1 at min, 0 free.
	std::array<int, kMaxJoints> held{};

	void clear()
	{
		halted = false;
		held.fill(0);
	}
	/// A held joint is released as soon as the command leaves its stop.
	template <int N>
	void release(const JointVector<N>& qdot_applied)
	{
		for (int i = 0; i < qdot_applied.size(); ++i)
			if (held[i] * qdot_applied[i] < 0) held[i] = 0;
	}

	/// Clamps q_new to the limits given the motion from q_old over
	/// [t0, t0 + h] of the step; returns the fraction of h at the first hit
	/// (1 if none) and records the hits in `report`.
	template <int N>
	double apply(
		const JointLimitsTpl<N>& limits, JointLimitPolicy policy, const JointVector<N>& q_old, JointVector<N>& q_new,
		JointVector<N>& qdot_new, const JointVector<N>& qdot_cmd, double t0, double h, StepReportTpl<N>& report);
};

/// What every step starts with: the command checked (one finite rate per
/// joint, dt > 0; std::invalid_argument naming `robot` otherwise) and
/// saturated into report.qdot_applied, the held joints it pulls away from
/// released. Returns false when the robot is halted: nothing moves then
/// (qdot_applied zero, report.halted set).
template <int N>
bool beginStep(
	const char* robot, const JointVector<N>& qdot_cmd, double dt, const JointVector<N>& dq_max, HardStops& stops,
	StepReportTpl<N>& report)
{
	if (qdot_cmd.size() != dq_max.size() || !qdot_cmd.allFinite())
		throw std::invalid_argument(
			std::string(robot) + " step: the command must hold " + std::to_string(dq_max.size()) +
			" finite joint rates");
	if (!(dt > 0)) throw std::invalid_argument(std::string(robot) + " step: dt must be > 0");
	report.saturation_scale = saturateVelocity(qdot_cmd, dq_max, report.qdot_applied);
	if (stops.halted)
	{
		report.halted = true;
		report.qdot_applied.setZero();
		return false;
	}
	stops.release(report.qdot_applied);
	return true;
}

/// servo = ideal: q + dt qdot_cmd exactly, then the hard stops; the
/// position and rates after the step in q_new, qdot_new.
template <int N>
void idealStep(
	const JointLimitsTpl<N>& limits, JointLimitPolicy policy, HardStops& stops, const JointVector<N>& q,
	const JointVector<N>& qdot_cmd, double dt, JointVector<N>& q_new, JointVector<N>& qdot_new,
	StepReportTpl<N>& report)
{
	q_new = q + dt * qdot_cmd;
	qdot_new = qdot_cmd;
	stops.apply(limits, policy, q, q_new, qdot_new, qdot_cmd, 0.0, dt, report);
}

}  // namespace tfservo::robot
