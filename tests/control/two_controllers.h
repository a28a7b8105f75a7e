#pragma once
/// Two controllers on the same inputs over a servo of the gantry (or the
/// 7-joint robot): the user seams' tests compare one with a user's part to
/// one without (test_user_cost.cpp, test_user_strategies.cpp).

#include <tfservo/control/TaskFunctionController.h>

#include <gtest/gtest.h>

#include "seven_joints.h"

namespace tfservo::control::test
{
/// From gantryStart(), 150 steps of pointLineTask() whose features shrink,
/// the robot moved by the first's command; check(a, b, q, k) on the two
/// reports of step k at q, both Ok.
template <int N, class Check>
void servoTwo(
	const ControllerParamsTpl<N>& first, const ControllerParamsTpl<N>& second, const MotionBoundsTpl<N>& bounds,
	const char* what, Check check)
{
	const JointLimitsTpl<N> lim = limitsOf<N>();
	TaskFunctionControllerTpl<N> ca(first, lim, {}, bounds), cb(second, lim, {}, bounds);
	RobotStateTpl<N> robot = robotAt<N>(gantryStart<N>());
	ca.reset(robot.q, 0.0);
	cb.reset(robot.q, 0.0);
	Task task = pointLineTask();
	for (int k = 0; k < 150; ++k)
	{
		const double t = bounds.period_s * k;
		const StepReportTpl<N> a = ca.step(task, robot, t);
		const StepReportTpl<N>& b = cb.step(task, robot, t);
		ASSERT_EQ(a.status, StepStatus::Ok) << what << " step " << k;
		ASSERT_EQ(b.status, StepStatus::Ok) << what << " step " << k;
		check(a, b, robot.q, k);
		robot = robotAt<N>(robot.q + bounds.period_s * a.qdot);
		robot.qdot = a.qdot;
		for (int i = 0; i < task.size(); ++i) task[i].s *= 0.98;
	}
}

}  // namespace tfservo::control::test
