#pragma once
/// The controller's tests for N joints (TaskFunctionControllerTpl<N>): the
/// gantry (N = 6) and a 7-joint robot made of it, the gantry with a 7th
/// revolute joint that turns the camera about a blend of the wrist's
/// axes, so that a realistic J(q) of rank 6 has one redundant column.

#include <tfservo/robot/GantryOptions.h>
#include <tfservo/robot/afma6_closed_form.h>

#include "helpers.h"

namespace tfservo::control::test
{
/// Table 1's limits; for N = 7 a 7th joint of +-170 deg.
template <int N>
JointLimitsTpl<N> limitsOf()
{
	static_assert(N == 6 || N == 7);
	if constexpr (N == kDefaultJoints)
		return paperLimits();
	else
	{
		const JointLimits six = paperLimits();
		JointLimitsTpl<N> l;
		l.q_min << six.q_min, -170 * M_PI / 180;
		l.q_max << six.q_max, 170 * M_PI / 180;
		return l;
	}
}

/// The camera Jacobian (6 x N) at q.
template <int N>
Eigen::Matrix<double, 6, N> cameraJacobian(const JointVector<N>& q)
{
	const Matrix6d J6 = robot::afma6::cameraJacobian(robot::GantryOptions{}.geometry(), q.template head<6>());
	if constexpr (N == kDefaultJoints)
		return J6;
	else
	{
		Eigen::Matrix<double, 6, N> J;
		J << J6, std::cos(q[6]) * J6.col(3) + std::sin(q[6]) * J6.col(5);
		return J;
	}
}

}  // namespace tfservo::control::test
