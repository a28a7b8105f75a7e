#pragma once
/// The controller's tests for N joints (TaskFunctionControllerTpl<N>): the
/// gantry (N = 6) and a 7-joint robot made of it, the gantry with a 7th
/// revolute joint that turns the camera about a blend of the wrist's
/// axes, so that a realistic J(q) of rank 6 has one redundant column.

#include <tfservo/robot/GantryOptions.h>
#include <tfservo/robot/afma6_closed_form.h>

#include <cmath>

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

/// Where the controller's other tests drive the gantry: a point and a line.
inline Task pointLineTask()
{
	Task t;
	t.add(Feature::point({0.2, -0.1}, {0, 0}, 1.0, 1.0));
	t.add(Feature::line({0.1, 0.3}, {0, M_PI / 2}, {0, 0.2, 1, -1}, {0, 0, 1, -1}));
	return t;
}

template <int N>
RobotStateTpl<N> robotAt(const JointVector<N>& q)
{
	RobotStateTpl<N> r;
	r.q = q;
	r.J = test::cameraJacobian<N>(q);
	r.det_J = robot::afma6::jacobianDeterminant(q.template head<6>());
	r.ddet_dq = JointVector<N>::Unit(4) * -std::sin(q[4]);
	return r;
}

template <int N>
JointVector<N> gantryStart()
{
	JointVector<N> q = JointVector<N>::Constant(0.3);
	q.template head<6>() = robot::GantryOptions{}.q_init;
	return q;
}

}  // namespace tfservo::control::test
