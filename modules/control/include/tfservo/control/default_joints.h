#pragma once
/// The joints the controller assumes where its user names none: the joint
/// count of the aliases without one (ControllerParams, TaskFunctionController,
/// ...) and the kinds of joints its defaults are for. A robot's own joints
/// are its own (modules/robot); the controller is told them.

#include <tfservo/core/joints.h>

#include <cstdint>

namespace tfservo::control
{
/// 6: the camera Jacobian (6 x N) is square, det J exists.
inline constexpr int kDefaultJoints = 6;
/// The joint limits of the aliases without a joint count.
using JointLimits = JointLimitsTpl<kDefaultJoints>;

/// The joints' kinds the defaults are for when none are given: for 6
/// joints q1..q3 prismatic and q4..q6 revolute (the paper's robot, whose
/// parameters are the defaults), otherwise every joint revolute.
constexpr JointUnits defaultJointUnits(int joints)
{
	return {joints, static_cast<std::uint8_t>(joints == kDefaultJoints ? 0b000111 : 0)};
}

}  // namespace tfservo::control
