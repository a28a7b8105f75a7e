/// The redundancy strategies after the paper against ViSP 3.5:
/// - projection = large: P and the joint velocity against vpServo's
///   computeControlLaw() + secondaryTask(e2, de2dt, true) and getLargeP(),
///   on random point and point + line tasks whose error norms fall below
///   large_e0 (sigma = 0), between the thresholds and above large_e1
///   (sigma = 1); e^T H P = 0; P finite at e = 0 (ViSP's is NaN there);
/// - secondary = marey: q2 against vpServo::secondaryTaskJointLimitAvoidance
///   with joints in every zone (safe, between the inner and outer
///   thresholds, beyond the outer ones, on both sides).
/// Both for the gantry and for a 7-joint robot (seven_joints.h).
/// ViSP's switching thresholds are fixed at 0.1 and 0.7: the defaults.

#include <tfservo/control/TaskFunctionController.h>
#include <tfservo/robot/GantryOptions.h>
#include <tfservo/robot/afma6_closed_form.h>

#include <gtest/gtest.h>

#include "helpers.h"
#include "seven_joints.h"
#include "visp_peer.h"

using namespace tfservo;
using namespace tfservo::control;
using test::fromVisp;
using test::toVisp;

namespace
{
/// A random controller set-up, task and robot state, with the task error's
/// norm in `zone` (0: below e0, 1: between e0 and e1, 2: above e1).
template <int N = kDefaultJoints>
struct Case
{
	ControllerParamsTpl<N> p;
	Task task;
	RobotStateTpl<N> robot;
	double t = 0;
	JointVector<N> q0;
};

template <int N>
Case<N> randomCase(test::Random& rnd, bool with_line, InteractionMode mode, int zone, const JointLimitsTpl<N>& lim)
{
	Case<N> c;
	c.p.interaction = mode;
	c.p.depth_source = rnd.integer(0, 1) ? DepthSource::True : DepthSource::Config;
	c.p.depth_m = rnd.uniform(0.5, 3);
	c.p.lambda = rnd.uniform(0.1, 2);
	if (rnd.integer(0, 3) == 0)
	{
		c.p.gain = GainMode::Adaptive;
		c.p.lambda_at_infinity = rnd.uniform(0.1, 1);
		c.p.lambda_at_zero = c.p.lambda_at_infinity + rnd.uniform(0.1, 2);
		c.p.lambda_slope_at_zero = rnd.uniform(1, 50);
	}
	c.p.secondary.joint = static_cast<JointCost>(rnd.integer(0, 3));
	c.p.secondary.beta = rnd.uniform(0.1, 1);
	c.p.secondary.alpha = rnd.uniform(0.2, 3);
	c.p.secondary.rho = rnd.uniform(0.05, 0.3);
	c.p.secondary.singularity_K = rnd.integer(0, 1) ? 0.0005 : 0.0;
	c.p.projection = Projection::Large;

	// The error: a random direction, its norm in the zone.
	const int rows = with_line ? 4 : 2;
	Eigen::Vector4d dir;
	for (int i = 0; i < 4; ++i) dir[i] = rnd.normal(1.0);
	dir.head(rows).normalize();
	const double bounds[3][2] = {{0.005, 0.095}, {0.11, 0.69}, {0.72, 1.3}};
	const Eigen::Vector4d e = rnd.uniform(bounds[zone][0], bounds[zone][1]) * dir;
	const Eigen::Vector2d pd(rnd.uniform(-0.2, 0.2), rnd.uniform(-0.2, 0.2));
	c.task.add(Feature::point(pd + e.head<2>(), pd, rnd.uniform(0.5, 2), rnd.uniform(0.5, 2)));
	if (with_line)
	{
		const Eigen::Vector2d ld(rnd.uniform(-0.4, 0.4), rnd.uniform(-M_PI, M_PI));
		// |e| < pi: the wrapped theta error is e[3] itself.
		c.task.add(Feature::line(ld + e.tail<2>(), ld, rnd.plane(), rnd.plane()));
	}

	c.robot.q = rnd.jointsWithin(lim);
	c.robot.J = test::cameraJacobian<N>(c.robot.q);
	c.robot.det_J = robot::afma6::jacobianDeterminant(c.robot.q.template head<6>());
	c.robot.ddet_dq = JointVector<N>::Unit(4) * -std::sin(c.robot.q[4]);
	c.t = rnd.uniform(0, 5);
	c.q0 = rnd.jointsWithin(lim);
	return c;
}

template <int N>
double maxAbs(const JointMatrix<N>& m)
{
	return m.cwiseAbs().maxCoeff();
}

struct LargeOutcome
{
	int zero = 0, between = 0, one = 0;	 ///< cases by sigma
	double p_diff = 0, qdot_diff = 0;  ///< largest |ours - ViSP| (qdot relative)
	double orthogonality = 0;  ///< largest |e^T H P| / (|e| |H|)
};

template <int N = kDefaultJoints>
void compareLarge(bool with_line, InteractionMode mode, unsigned seed, LargeOutcome& o)
{
	test::Random rnd(seed);
	const JointLimitsTpl<N> lim = test::limitsOf<N>();
	for (int k = 0; k < 120; ++k)
	{
		const Case<N> c = randomCase(rnd, with_line, mode, k % 3, lim);
		TaskFunctionControllerTpl<N> ctl(c.p, lim);
		ctl.reset(c.q0, 0.0);
		const auto& r = ctl.step(c.task, c.robot, c.t);
		(r.sigma == 0 ? o.zero : r.sigma == 1 ? o.one : o.between)++;

		test::ViSPServo peer(c.task, c.p, c.robot.J);
		vpColVector v = peer.servo.computeControlLaw();
		v += peer.servo.secondaryTask(toVisp(r.cost.g), toVisp(JointVector<N>(-r.cost.dg_dt)), true);
		const JointMatrix<N> P = fromVisp<N>(peer.servo.getLargeP());
		o.p_diff = std::max(o.p_diff, maxAbs<N>(P - r.P));
		const double scale = std::max(1.0, r.qdot.cwiseAbs().maxCoeff());
		o.qdot_diff = std::max(o.qdot_diff, (fromVisp<N>(v) - r.qdot).cwiseAbs().maxCoeff() / scale);
		EXPECT_LE(maxAbs<N>(P - r.P), 1e-9) << "case " << k << " sigma " << r.sigma;
		EXPECT_LE((fromVisp<N>(v) - r.qdot).cwiseAbs().maxCoeff(), 1e-9 * scale) << "case " << k;

		// The secondary motion leaves |e| unchanged to first order.
		const double orth = (r.error.transpose() * r.H * r.P).norm() / (r.error.norm() * r.H.norm());
		o.orthogonality = std::max(o.orthogonality, orth);
		EXPECT_LE(orth, 1e-12) << "case " << k;
	}
}
}  // namespace

namespace
{
/// A third of the cases in each zone of sigma; the agreement, printed.
void reportLarge(const LargeOutcome& o, int joints, int cases)
{
	EXPECT_EQ(o.zero, cases / 3);
	EXPECT_EQ(o.one, cases / 3);
	EXPECT_EQ(o.between, cases / 3);
	std::printf(
		"large vs ViSP, %d joints, %d cases (sigma = 0: %d, in (0, 1): %d, = 1: %d): max |P - P_visp| = %.3g, "
		"max |qdot - qdot_visp| / max(1, |qdot|) = %.3g, max |e^T H P| / (|e| |H|) = %.3g\n",
		joints, cases, o.zero, o.between, o.one, o.p_diff, o.qdot_diff, o.orthogonality);
}
}  // namespace

TEST(ViSPLargeProjection, PAndJointVelocityMatchVpServoInEveryZoneOfSigma)
{
	// 4 x 120 = 480 cases, a third in each zone of |e|.
	LargeOutcome o;
	compareLarge(false, InteractionMode::Desired, 60, o);
	compareLarge(false, InteractionMode::Current, 61, o);
	compareLarge(true, InteractionMode::Desired, 62, o);
	compareLarge(true, InteractionMode::Current, 63, o);
	reportLarge(o, 6, 480);
}

TEST(ViSPLargeProjection, SevenJointsPAndJointVelocityMatchVpServo)
{
	LargeOutcome o;
	compareLarge<7>(false, InteractionMode::Current, 65, o);
	compareLarge<7>(true, InteractionMode::Desired, 66, o);
	reportLarge(o, 7, 240);
}

TEST(ViSPLargeProjection, FiniteAtZeroErrorWhereViSPIsNaN)
{
	const JointLimits lim = test::paperLimits();
	test::Random rnd(64);
	Case<> c = randomCase(rnd, true, InteractionMode::Current, 0, lim);
	for (int i = 0; i < c.task.size(); ++i) c.task[i].s = c.task[i].s_star;
	TaskFunctionController ctl(c.p, lim);
	ctl.reset(c.q0, 0.0);
	const StepReport& r = ctl.step(c.task, c.robot, c.t);
	EXPECT_EQ(r.error.norm(), 0.0);
	EXPECT_EQ(r.sigma, 0.0);
	EXPECT_TRUE(r.P == r.I_WpW);  // exactly, hence finite
	EXPECT_TRUE(r.qdot.allFinite());

	// ViSP evaluates P_|e| = I - H^T e e^T H / 0 and keeps 0 times it.
	test::ViSPServo peer(c.task, c.p, c.robot.J);
	peer.servo.computeControlLaw();
	peer.servo.secondaryTask(toVisp(r.cost.g), toVisp(Vector6d(-r.cost.dg_dt)), true);
	EXPECT_TRUE(std::isnan(peer.servo.getLargeP()[0][0]));
}

namespace
{
/// Joint positions in given zones: 0 safe, 1 (2) between the inner and the
/// outer threshold (beyond the outer) below, 3 (4) the same above.
template <int N>
JointVector<N> jointsInZones(test::Random& rnd, const JointLimitsTpl<N>& lim, const MareyParams& m, int zones[N])
{
	JointVector<N> q;
	for (int i = 0; i < N; ++i)
	{
		const double r = lim.q_max[i] - lim.q_min[i];
		const double l0_min = lim.q_min[i] + m.rho * r, l0_max = lim.q_max[i] - m.rho * r;
		const double l1_min = l0_min - m.rho * m.rho1 * r, l1_max = l0_max + m.rho * m.rho1 * r;
		zones[i] = rnd.integer(0, 4);
		const double span[5][2] = {
			{l0_min, l0_max}, {l1_min, l0_min}, {lim.q_min[i], l1_min}, {l0_max, l1_max}, {l1_max, lim.q_max[i]}};
		q[i] = rnd.uniform(span[zones[i]][0], span[zones[i]][1]);
	}
	return q;
}

struct MareyOutcome
{
	int zone_count[5] = {0, 0, 0, 0, 0}, active = 0, whole_equal = 0, carried = 0;
	double diff = 0, qdot_diff = 0;
};

/// q2 and the joint velocity of `cases` random steps with secondary = marey
/// against ViSP.
template <int N>
MareyOutcome compareMarey(unsigned seed, int cases)
{
	const JointLimitsTpl<N> lim = test::limitsOf<N>();
	test::Random rnd(seed);
	MareyOutcome o;
	auto& [zone_count, active, whole_equal, carried, diff, qdot_diff] = o;
	for (int k = 0; k < cases; ++k)
	{
		Case<N> c =
			randomCase(rnd, k % 2 == 1, k % 4 < 2 ? InteractionMode::Desired : InteractionMode::Current, k % 3, lim);
		c.p.setJointLimitAvoidance(test::kMarey);
		c.p.secondary.singularity_K = 0;
		c.p.marey.rho = rnd.uniform(0.05, 0.3);
		c.p.marey.rho1 = rnd.uniform(0.1, 1.0);
		c.p.marey.lambda_tune = rnd.uniform(0, 1);
		c.p.marey.variant = MareyVariant::Visp35;  // what ViSP 3.5 computes
		int zones[N];
		c.robot.q = jointsInZones<N>(rnd, lim, c.p.marey, zones);
		for (int z : zones) ++zone_count[z];
		c.robot.J = test::cameraJacobian<N>(c.robot.q);

		TaskFunctionControllerTpl<N> ctl(c.p, lim);
		ctl.reset(c.q0, 0.0);
		const auto& r = ctl.step(c.task, c.robot, c.t);

		test::ViSPServo peer(c.task, c.p, c.robot.J);
		const vpColVector v = peer.servo.computeControlLaw();  // dq: the primary task
		const vpColVector qmin = toVisp(lim.q_min), qmax = toVisp(lim.q_max), q = toVisp(c.robot.q);
		const auto& m = c.p.marey;
		// ViSP reuses the last active joint's term for a joint in a zone with
		// b >= 1 (q2_i is not reset): one joint in its zones per call gives
		// each joint's own term, summed here.
		JointVector<N> reference = JointVector<N>::Zero();
		for (int i = 0; i < N; ++i)
		{
			vpColVector lo = q, hi = q;
			for (int j = 0; j < N; ++j)
			{
				lo[j] = j == i ? qmin[j] : q[j] - 1e3;
				hi[j] = j == i ? qmax[j] : q[j] + 1e3;
			}
			const JointVector<N> term =
				fromVisp<N>(peer.servo.secondaryTaskJointLimitAvoidance(q, v, lo, hi, m.rho, m.rho1, m.lambda_tune));
			active += term.squaredNorm() > 0;
			reference += term;
		}
		const JointVector<N> whole =
			fromVisp<N>(peer.servo.secondaryTaskJointLimitAvoidance(q, v, qmin, qmax, m.rho, m.rho1, m.lambda_tune));
		const bool same = (whole - reference).cwiseAbs().maxCoeff() <= 1e-12 * std::max(1.0, reference.norm());
		whole_equal += same;
		if (!same)
		{
			// Only ViSP's carry-over: some joint in a zone with b >= 1.
			const JointMatrix<N> P = fromVisp<N>(peer.servo.getLargeP());
			bool carry = false;
			for (int i = 0; i < N; ++i) carry |= zones[i] != 0 && !(std::abs(v[i]) / std::abs(P(i, i)) < 1.0);
			EXPECT_TRUE(carry) << "case " << k;
			carried += carry;
		}

		const double scale = std::max(1.0, reference.cwiseAbs().maxCoeff());
		diff = std::max(diff, (r.q2 - reference).cwiseAbs().maxCoeff() / scale);
		EXPECT_LE((r.q2 - reference).cwiseAbs().maxCoeff(), 1e-9 * scale) << "case " << k;
		// The whole step: ViSP's v + q2 (its cost part is zero: K = 0).
		const JointVector<N> visp_qdot = fromVisp<N>(v) + reference;
		const double qscale = std::max(1.0, visp_qdot.cwiseAbs().maxCoeff());
		qdot_diff = std::max(qdot_diff, (r.qdot - visp_qdot).cwiseAbs().maxCoeff() / qscale);
		EXPECT_LE((r.qdot - visp_qdot).cwiseAbs().maxCoeff(), 1e-9 * qscale) << "case " << k;
	}
	return o;
}
}  // namespace

TEST(ViSPMarey, JointLimitAvoidanceMatchesVpServoInEveryZone)
{
	const int cases = 480;
	const MareyOutcome o = compareMarey<6>(70, cases);
	const auto& [zone_count, active, whole_equal, carried, diff, qdot_diff] = o;
	for (int z = 0; z < 5; ++z) EXPECT_GT(zone_count[z], 400) << "zone " << z;
	EXPECT_GT(active, 800);	 // joints whose term is not zero
	std::printf(
		"marey vs ViSP, %d cases, joints by zone (safe, inner band low, beyond low, inner band high, beyond high) "
		"%d %d %d %d %d, %d active terms: max |q2 - q2_visp| / max(1, |q2|) = %.3g, max |qdot - qdot_visp| rel = %.3g; "
		"ViSP's whole call equal to its per-joint sum in %d cases, %d differ by its carry-over\n",
		cases, zone_count[0], zone_count[1], zone_count[2], zone_count[3], zone_count[4], active, diff, qdot_diff,
		whole_equal, carried);
}

TEST(ViSPMarey, SevenJointsJointLimitAvoidanceMatchesVpServo)
{
	const MareyOutcome o = compareMarey<7>(71, 240);
	for (int z = 0; z < 5; ++z) EXPECT_GT(o.zone_count[z], 200) << "zone " << z;
	EXPECT_GT(o.active, 400);
	std::printf(
		"marey vs ViSP, 7 joints, 240 cases, %d active terms: max |q2 - q2_visp| rel = %.3g, max |qdot - qdot_visp| "
		"rel = %.3g\n",
		o.active, o.diff, o.qdot_diff);
}
