/// The joint velocity of eq. (6) against ViSP's vpServo (EYEINHAND_L_cVe_eJe,
/// PSEUDO_INVERSE, cVe = I, eJe = our camera Jacobian, so that ViSP's task
/// Jacobian J1 = L cVe eJe is our H) with our secondary costs fed through
/// vpServo::secondaryTask(e2, de2dt), for the gantry (eJe 6 x 6) and for a
/// 7-joint robot (eJe 6 x 7, seven_joints.h), down to a four-point task of
/// rank 6 that leaves the 7-joint robot one DOF.
///
/// ViSP returns -lambda W+W J1+ (s - s*) - lambda (I - W+W) e2
/// + (I - W+W) de2dt, whereas eq. (6) subtracts (I - W+W) d(g_s)/dt: the
/// same law with e2 = g_s and de2dt = -d(g_s)/dt.

#include <tfservo/control/TaskFunctionController.h>
#include <tfservo/robot/GantryOptions.h>
#include <tfservo/robot/afma6_closed_form.h>

#include <gtest/gtest.h>

#include "controller_cases.h"
#include "helpers.h"
#include "seven_joints.h"
#include "visp_peer.h"

using namespace tfservo;
using namespace tfservo::control;
using test::toVisp;

namespace
{
struct Outcome
{
	double diff = 0, scale = 0;
	double secondary = 0;  ///< |(I - W+W) (lambda g_s + d(g_s)/dt)|
};

/// `extra_points` more points after the point (and line): 3 for a tag's
/// corners, 8 rows of rank 6.
template <int N>
Outcome compareOne(test::Random& rnd, bool with_line, InteractionMode mode, int extra_points = 0)
{
	const JointLimitsTpl<N> lim = test::limitsOf<N>();

	ControllerParamsTpl<N> p;
	p.interaction = mode;
	p.depth_source = rnd.integer(0, 1) ? DepthSource::True : DepthSource::Config;
	p.depth_m = rnd.uniform(0.5, 3);
	p.lambda = rnd.uniform(0.1, 2);
	if (rnd.integer(0, 3) == 0)
	{
		p.gain = GainMode::Adaptive;
		p.lambda_at_infinity = rnd.uniform(0.1, 1);
		p.lambda_at_zero = p.lambda_at_infinity + rnd.uniform(0.1, 2);
		p.lambda_slope_at_zero = rnd.uniform(1, 50);
	}
	p.secondary.joint = static_cast<JointCost>(rnd.integer(0, 3));
	p.secondary.beta = rnd.uniform(0.1, 1);
	p.secondary.alpha = rnd.uniform(0.2, 3);
	p.secondary.rho = rnd.uniform(0.05, 0.3);
	const double Ks[] = {0.0, 0.0005, 0.01};
	p.secondary.singularity_K = Ks[rnd.integer(0, 2)];
	p.secondary.singularity_epsilon = rnd.uniform(0.05, 0.2);

	Task task;
	task.add(Feature::point(
		{rnd.uniform(-0.4, 0.4), rnd.uniform(-0.4, 0.4)}, {rnd.uniform(-0.2, 0.2), rnd.uniform(-0.2, 0.2)},
		rnd.uniform(0.5, 2), rnd.uniform(0.5, 2)));
	if (with_line)
		task.add(Feature::line(
			{rnd.uniform(-0.4, 0.4), rnd.uniform(-M_PI, M_PI)}, {rnd.uniform(-0.4, 0.4), rnd.uniform(-M_PI, M_PI)},
			rnd.plane(), rnd.plane()));
	for (int k = 0; k < extra_points; ++k)
		task.add(Feature::point(
			{rnd.uniform(-0.4, 0.4), rnd.uniform(-0.4, 0.4)}, {rnd.uniform(-0.2, 0.2), rnd.uniform(-0.2, 0.2)},
			rnd.uniform(0.5, 2), rnd.uniform(0.5, 2)));

	RobotStateTpl<N> robot;
	robot.q = rnd.jointsWithin(lim);
	robot.J = test::cameraJacobian<N>(robot.q);
	robot.det_J = robot::afma6::jacobianDeterminant(robot.q.template head<6>());
	robot.ddet_dq = JointVector<N>::Unit(4) * -std::sin(robot.q[4]);
	const double t = rnd.uniform(0, 5);

	TaskFunctionControllerTpl<N> c(p, lim);
	const JointVector<N> q0 = rnd.jointsWithin(lim);
	c.reset(q0, 0.0);
	const auto& r = c.step(task, robot, t);

	// ViSP on identical inputs.
	test::ViSPServo peer(task, p, robot.J);
	vpServo& servo = peer.servo;
	vpColVector v = servo.computeControlLaw();
	v += servo.secondaryTask(toVisp(r.cost.g), toVisp(JointVector<N>(-r.cost.dg_dt)));

	Outcome o;
	EXPECT_EQ(v.size(), static_cast<unsigned>(N));
	for (int i = 0; i < N; ++i)
	{
		o.diff = std::max(o.diff, std::abs(v[i] - r.qdot[i]));
		o.scale = std::max(o.scale, std::abs(r.qdot[i]));
	}
	o.secondary = (r.I_WpW * (r.lambda * r.cost.g + r.cost.dg_dt)).norm();
	if (test::controllerCasesFile())
		test::writeControllerCase<N>(p, lim, task, robot, t, q0, std::vector<double>(v.data, v.data + v.size()));
	EXPECT_EQ(static_cast<int>(servo.getTaskRank()), r.rank);
	return o;
}

template <int N = kDefaultJoints>
void crossCheck(bool with_line, InteractionMode mode, unsigned seed, int extra_points = 0)
{
	test::Random rnd(seed);
	int with_secondary = 0;
	double worst = 0;
	for (int k = 0; k < 120; ++k)
	{
		const Outcome o = compareOne<N>(rnd, with_line, mode, extra_points);
		EXPECT_LE(o.diff, 1e-9 * std::max(1.0, o.scale)) << "case " << k;
		worst = std::max(worst, o.diff / std::max(1.0, o.scale));
		with_secondary += o.secondary > 1e-3;
	}
	std::printf(
		"vpServo, %d joints, %d rows, 120 cases: max |qdot - qdot_visp| / max(1, |qdot|) = %.3g, secondary task active "
		"in %d\n",
		N, 2 * (1 + with_line + extra_points), worst, with_secondary);
	// The secondary task really contributes in most cases.
	EXPECT_GT(with_secondary, 60);
}
}  // namespace

// 4 x 120 = 480 random cases in all, and as many for 7 joints.
TEST(ViSPServo, PointTaskDesiredInteraction) { crossCheck(false, InteractionMode::Desired, 50); }
TEST(ViSPServo, PointTaskCurrentInteraction) { crossCheck(false, InteractionMode::Current, 51); }
TEST(ViSPServo, PointAndLineTaskDesiredInteraction) { crossCheck(true, InteractionMode::Desired, 52); }
TEST(ViSPServo, PointAndLineTaskCurrentInteraction) { crossCheck(true, InteractionMode::Current, 53); }

// A 7-joint robot: J 6 x 7, the task's rank at most 6, so that a secondary
// task always has one DOF left; vpServo takes an eJe of any width.
TEST(ViSPServo, SevenJointsPointTaskDesiredInteraction) { crossCheck<7>(false, InteractionMode::Desired, 54); }
TEST(ViSPServo, SevenJointsPointTaskCurrentInteraction) { crossCheck<7>(false, InteractionMode::Current, 55); }
TEST(ViSPServo, SevenJointsPointAndLineTaskDesiredInteraction) { crossCheck<7>(true, InteractionMode::Desired, 56); }
TEST(ViSPServo, SevenJointsPointAndLineTaskCurrentInteraction) { crossCheck<7>(true, InteractionMode::Current, 57); }
// Four points, 8 rows: rank 6, the SVD's path; for the gantry no DOF is
// left (I - W+W = 0), for 7 joints one.
TEST(ViSPServo, SevenJointsFourPointTaskOfRankSix) { crossCheck<7>(false, InteractionMode::Current, 58, 3); }
