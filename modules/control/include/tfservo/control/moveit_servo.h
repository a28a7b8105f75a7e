#pragma once
/// The industrial baseline: the safety rules of MoveIt Servo (moveit2,
/// moveit_ros/moveit_servo: Servo::getNextJointState and utils/common.cpp),
/// re-derived from its documented behaviour for tfservo's closed loop.
///
/// The controller's joint velocity (the paper's law, or any of its
/// strategies) is
/// 1. scaled by the condition number kappa = sigma_max / sigma_min of the
///    camera Jacobian J: by 1 below lower_singularity_threshold, by 0 at or
///    beyond hard_stop_singularity_threshold, and in between by
///      1 - (kappa - lower) / (upper - lower),
///    upper = hard_stop when the motion approaches the singularity, and
///    lower + leaving_singularity_threshold_multiplier (hard_stop - lower)
///    when it leaves it (the band widened: slowed down less);
/// 2. scaled down whole to the robot's rate limits (the controller's own
///    rate bound, as MoveIt's jointLimitVelocityScalingFactor);
/// 3. halted where a joint moving toward a bound would end the period
///    within its margin of it: every joint (halt_all_joints, MoveIt's
///    default), or those joints only.
///
/// MoveIt decides "approaching" with a probe step along the least
/// responsive Cartesian direction; the controller sees J at the current q
/// only, so it decides from the condition number's change since the last
/// step: leaving when it fell (the first step of a run counts as
/// approaching, the narrower band).

#include <tfservo/core/joints.h>

#include <Eigen/Core>

#include <cstdint>

namespace tfservo::control
{
/// MoveIt Servo's parameters of the same names, with its defaults; the
/// per-joint margins are ControllerParamsTpl::moveit_joint_limit_margins.
struct MoveitServoParams
{
	double lower_singularity_threshold = 17.0;
	double hard_stop_singularity_threshold = 30.0;
	double leaving_singularity_threshold_multiplier = 2.0;
	bool halt_all_joints = true;
};

/// MoveIt's joint_limit_margins default: 0.1 in each joint's unit (m, rad).
constexpr double kMoveitJointLimitMargin = 0.1;

/// sigma_max / sigma_min of a 6 x N Jacobian (from the eigenvalues of
/// J J^T); +infinity where J has lost rank. Allocation-free.
template <int N>
double conditionNumber(const Eigen::Matrix<double, 6, N>& J);

/// The velocity scale of rule 1 for condition number `kappa`.
double singularityVelocityScale(const MoveitServoParams& p, double kappa, bool leaving);

/// Rule 3: bit i set when joint i, at q and moving at qdot for `period_s`,
/// moves toward a bound and would end within its margin of it.
template <int N>
std::uint8_t jointsToHalt(
	const JointLimitsTpl<N>& limits, const JointVector<N>& margins, const JointVector<N>& q, const JointVector<N>& qdot,
	double period_s);

}  // namespace tfservo::control
