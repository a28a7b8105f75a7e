/// The stages of TaskFunctionControllerTpl::step(), each alone against a
/// closed form or a property:
/// - taskError: each feature's error stacked, a line's theta wrapped;
/// - TaskFactorization: the Moore-Penrose conditions and Eigen's complete
///   orthogonal decomposition for H+, by QR at full row rank and by SVD
///   below it (the rank counted), an orthogonal basis splitting the row
///   space of H from Ker H, the projectors, eq. (4)'s e1;
/// - taskFunctionLaw: H qdot = -lambda (P - Pd) - d(P - Pd)/dt_hat whatever
///   the secondary terms, the defining property of eq. (6);
/// - TargetMotionKalman::track / remember: the robot's own motion H qdot is
///   no target motion, a target's constant velocity is measured exactly, a
///   line's theta crossing +-pi is small, no measurement without a
///   remembered step of the same rows or a later time;
/// - the velocity terms: Marey's, beyond the outer threshold with P = I,
///   cancels the joint's motion toward its limit by (1 + lambda_tune);
/// - the limit policies: SNS within its box and in the task's direction, or
///   the law unchanged; MoveIt Servo's scale of J's condition number,
///   approaching then leaving, and its halting after the rate bound;
/// - boundRates: the whole command scaled onto its tightest bound.

#include <tfservo/control/TaskFunctionController.h>

#include <Eigen/QR>
#include <gtest/gtest.h>

#include "helpers.h"

using namespace tfservo;
using namespace tfservo::control;

namespace
{
/// A random m x N matrix of rank `rank` (a product of random factors).
template <int N>
TaskJacobian<N> randomJacobian(test::Random& rnd, int m, int rank)
{
	Eigen::MatrixXd A(m, rank), B(rank, N);
	for (int i = 0; i < m; ++i)
		for (int j = 0; j < rank; ++j) A(i, j) = rnd.uniform(-1, 1);
	for (int i = 0; i < rank; ++i)
		for (int j = 0; j < N; ++j) B(i, j) = rnd.uniform(-1, 1);
	return A * B;
}

TaskVector randomTaskVector(test::Random& rnd, int m)
{
	TaskVector v(m);
	for (int i = 0; i < m; ++i) v[i] = rnd.uniform(-1, 1);
	return v;
}

/// The four Penrose conditions of X = H+, relative to the sizes of H and X.
template <int N>
void expectPseudoInverse(const TaskJacobian<N>& H, const typename TaskFactorizationTpl<N>::Pinv& X)
{
	const Eigen::MatrixXd h = H, x = X;
	const double scale = (1 + h.norm()) * (1 + x.norm());
	EXPECT_LE((h * x * h - h).norm(), 1e-12 * scale * h.norm());
	EXPECT_LE((x * h * x - x).norm(), 1e-12 * scale * x.norm());
	EXPECT_LE((h * x - (h * x).transpose()).norm(), 1e-12 * scale);
	EXPECT_LE((x * h - (x * h).transpose()).norm(), 1e-12 * scale);
	// Eigen's complete orthogonal decomposition, its rank decided well
	// above rounding: another route to the same H+.
	Eigen::CompleteOrthogonalDecomposition<Eigen::MatrixXd> cod;
	cod.setThreshold(1e-9);
	cod.compute(h);
	const Eigen::MatrixXd reference = cod.pseudoInverse();
	EXPECT_LE((x - reference).norm(), 1e-10 * scale);
}

template <int N>
void expectBasisSplitsRowSpaceAndKernel(const TaskJacobian<N>& H, const TaskFactorizationTpl<N>& f)
{
	const JointMatrix<N>& B = f.basis();
	const int r = f.rank();
	EXPECT_LE((B.transpose() * B - JointMatrix<N>::Identity()).norm(), 1e-12);
	EXPECT_LE((H * B.rightCols(N - r)).norm(), 1e-12 * (1 + H.norm()));
	// The row space: H's rows are combinations of the first r columns.
	const Eigen::MatrixXd W = B.leftCols(r);
	EXPECT_LE((Eigen::MatrixXd(H) * (Eigen::MatrixXd::Identity(N, N) - W * W.transpose())).norm(), 1e-12 * H.norm());
}

template <int N>
void factorizationOfRandomMatrices(unsigned seed)
{
	test::Random rnd(seed);
	int by_qr = 0, by_svd = 0;
	for (int k = 0; k < 300; ++k)
	{
		const int m = 2 * rnd.integer(1, 4);
		const int full = std::min(m, N);
		// A third of them rank deficient.
		const int rank = k % 3 == 0 ? rnd.integer(1, full - 1) : full;
		const TaskJacobian<N> H = randomJacobian<N>(rnd, m, rank);
		TaskFactorizationTpl<N> f;
		f.compute(H);
		EXPECT_EQ(f.rank(), rank) << "m " << m;
		// The QR route only where it can prove full row rank.
		if (f.fullRowRank())
		{
			EXPECT_EQ(rank, m);
		}
		by_qr += f.fullRowRank();
		by_svd += !f.fullRowRank();
		expectPseudoInverse<N>(H, f.pinv());
		expectBasisSplitsRowSpaceAndKernel<N>(H, f);
	}
	EXPECT_GT(by_qr, 100);
	EXPECT_GT(by_svd, 100);
}

/// A report of the stages before the law on a random full-row-rank task.
template <int N>
StepReportTpl<N> reportBeforeTheLaw(test::Random& rnd, int m, TaskFactorizationTpl<N>& f)
{
	StepReportTpl<N> r;
	r.H = randomJacobian<N>(rnd, m, m);
	r.rows = m;
	r.error = randomTaskVector(rnd, m);
	f.compute(r.H);
	r.rank = f.rank();
	f.primaryTask(r.error, r.primary, r.e1);
	f.projectors(r.WpW, r.I_WpW);
	r.P = r.I_WpW;
	for (int i = 0; i < N; ++i)
	{
		r.cost.g[i] = rnd.uniform(-1, 1);
		r.cost.dg_dt[i] = rnd.uniform(-1, 1);
	}
	r.target_motion = randomTaskVector(rnd, m);
	r.lambda = rnd.uniform(0.1, 2);
	return r;
}
}  // namespace

TEST(Stages, TaskErrorStacksEachFeaturesErrorAndWrapsTheta)
{
	Task t;
	t.add(Feature::point({0.2, -0.1}, {0.05, 0.3}, 1.0, 1.0));
	t.add(Feature::line({0.1, 3.1}, {0.3, -3.1}, {0, 0, 1, -1}, {0, 0, 1, -1}));
	TaskVector e;
	taskError(t, e);
	ASSERT_EQ(e.size(), 4);
	EXPECT_DOUBLE_EQ(e[0], 0.15);
	EXPECT_DOUBLE_EQ(e[1], -0.4);
	EXPECT_DOUBLE_EQ(e[2], -0.2);
	EXPECT_NEAR(e[3], 6.2 - 2 * M_PI, 1e-15);  // not 6.2
}

TEST(TaskFactorization, PseudoInverseAndBasesOfRandomMatricesOfEveryRank)
{
	factorizationOfRandomMatrices<6>(91);
	factorizationOfRandomMatrices<7>(92);
}

TEST(TaskFactorization, ProjectorsSplitTheJointSpaceAndVanishAtFullRank)
{
	test::Random rnd(93);
	for (int m : {2, 4, 6})
	{
		const TaskJacobian<6> H = randomJacobian<6>(rnd, m, m);
		TaskFactorizationTpl<6> f;
		f.compute(H);
		Matrix6d WpW, I_WpW;
		f.projectors(WpW, I_WpW);
		EXPECT_LE((WpW + I_WpW - Matrix6d::Identity()).norm(), 1e-12);
		EXPECT_LE((WpW * WpW - WpW).norm(), 1e-12);
		EXPECT_LE((H * I_WpW).norm(), 1e-12 * H.norm());
		if (m == 6)
		{
			// Exactly, not to rounding: no secondary task at all.
			EXPECT_TRUE(I_WpW == Matrix6d::Zero());
			EXPECT_TRUE(WpW == Matrix6d::Identity());
		}
		// Eq. (4): W+ e1 = H+ e, |e1| = |W+ e1| (W's rows orthonormal and
		// H+ e in the row space).
		const TaskVector e = randomTaskVector(rnd, m);
		Vector6d primary;
		TaskVector e1;
		f.primaryTask(e, primary, e1);
		EXPECT_EQ(e1.size(), m);
		// Relative to |H+ e|: a random H can be ill-conditioned.
		const double tolerance = 1e-13 * (1 + primary.norm());
		EXPECT_LE((primary - Eigen::MatrixXd(f.pinv()) * e).norm(), tolerance);
		EXPECT_NEAR(e1.norm(), primary.norm(), tolerance);
		EXPECT_LE((f.basis().leftCols(m) * e1 - primary).norm(), tolerance);
	}
}

TEST(Stages, TheLawDrivesTheErrorAtRateLambdaWhateverTheSecondaryTerms)
{
	test::Random rnd(94);
	for (int k = 0; k < 100; ++k)
	{
		TaskFactorizationTpl<7> f;
		StepReportTpl<7> r = reportBeforeTheLaw<7>(rnd, 2 * rnd.integer(1, 3), f);
		taskFunctionLaw<7>(f, r);
		// H P = 0 and H H+ = I: eq. (6) gives Pdot = H qdot = -lambda (P - Pd)
		// - d(P - Pd)/dt_hat, and eq. (5) H e = P - Pd.
		const TaskVector expected = -r.lambda * r.error - r.target_motion;
		EXPECT_LE((r.H * r.qdot - expected).norm(), 1e-11 * (1 + expected.norm()));
		EXPECT_LE((r.H * r.e - r.error).norm(), 1e-11 * (1 + r.error.norm()));
		// Off the task: -P (lambda g + d(g)/dt).
		const JointVector<7> secondary = -r.P * (r.lambda * r.cost.g + r.cost.dg_dt);
		EXPECT_LE((r.I_WpW * r.qdot - secondary).norm(), 1e-12 * (1 + secondary.norm()));
	}
}

TEST(Stages, ThePrimaryJointVelocityIsTheLawWithoutSecondaryTerms)
{
	test::Random rnd(95);
	TaskFactorizationTpl<6> f;
	StepReportTpl<6> r = reportBeforeTheLaw<6>(rnd, 4, f);
	const Vector6d dq1 = f.primaryJointVelocity(r.lambda, r.primary, r.target_motion);
	EXPECT_LE((r.H * dq1 + r.lambda * r.error + r.target_motion).norm(), 1e-12);
	EXPECT_LE((r.I_WpW * dq1).norm(), 1e-12);
}

namespace
{
/// One step of a point task in track/remember: the error moved by H qdot dt
/// (the robot) plus v dt (the target) since the remembered step.
struct TrackedPoint
{
	TargetMotionKalman filter{KalmanParams{}};
	Task task;
	TaskVector error = TaskVector::Zero(2);
	TaskJacobian<6> H = TaskJacobian<6>::Zero(2, 6);
	Vector6d qdot = Vector6d::Zero();
	double t = 0;

	TrackedPoint()
	{
		task.add(Feature::point({0.1, 0.2}, {0, 0}, 1, 1));
		H.row(0) << 1, 0, 0.5, 0, 0, 0;
		H.row(1) << 0, -1, 0, 0, 0.2, 0;
		qdot << 0.1, -0.2, 0.05, 0, 0.3, 0;
	}

	TaskVector step(const Eigen::Vector2d& v, double dt)
	{
		filter.remember<6>(error, H, qdot, t);
		error += dt * (H * qdot + v);
		t += dt;
		TaskVector motion;
		filter.track(task, error, t, motion);
		return motion;
	}
};
}  // namespace

TEST(TargetMotion, TheRobotsOwnMotionIsNoneAndATargetsVelocityIsMeasured)
{
	TrackedPoint p;
	TaskVector motion;
	p.filter.track(p.task, p.error, 0.0, motion);
	EXPECT_TRUE(motion == TaskVector::Zero(2));	 // nothing remembered yet
	EXPECT_LE(p.step(Eigen::Vector2d::Zero(), 0.04).norm(), 1e-14);
	TrackedPoint q;
	const Eigen::Vector2d v(0.03, -0.01);
	// The first measurement initialises the filter's velocity: exactly v.
	EXPECT_LE((q.step(v, 0.04) - v).norm(), 1e-14);
	for (int k = 0; k < 50; ++k) EXPECT_LE((q.step(v, 0.04) - v).norm(), 1e-12) << k;
}

TEST(TargetMotion, NoMeasurementWithoutALaterStepOfTheSameRows)
{
	TrackedPoint p;
	const Eigen::Vector2d v(0.03, -0.01);
	const TaskVector first = p.step(v, 0.04);
	// Time did not advance: the estimate kept, whatever the error says.
	TaskVector motion;
	p.filter.remember<6>(p.error, p.H, p.qdot, p.t);
	p.filter.track(p.task, p.error + TaskVector::Constant(2, 1.0), p.t, motion);
	EXPECT_TRUE(motion == first);
	// A forgotten step (a failed one): no measurement either.
	p.filter.forgetStep();
	p.filter.track(p.task, p.error + TaskVector::Constant(2, 1.0), p.t + 0.04, motion);
	EXPECT_TRUE(motion == first);
	// Other rows: no estimate of them.
	Task two = p.task;
	two.add(Feature::point({0, 0}, {0, 0}, 1, 1));
	p.filter.remember<6>(p.error, p.H, p.qdot, p.t);
	p.filter.track(two, TaskVector::Zero(4), p.t + 0.08, motion);
	EXPECT_TRUE(motion == TaskVector::Zero(4));
}

TEST(TargetMotion, ALineThetaCrossingPiIsASmallMotion)
{
	TargetMotionKalman filter{KalmanParams{}};
	Task t;
	t.add(Feature::line({0.1, M_PI - 0.01}, {0.1, 0}, {0, 0, 1, -1}, {0, 0, 1, -1}));
	TaskVector e;
	taskError(t, e);
	filter.remember<6>(e, TaskJacobian<6>::Zero(2, 6), Vector6d::Zero(), 0.0);
	t[0].s[1] = -M_PI + 0.01;  // turned by +0.02 rad through +-pi
	taskError(t, e);
	TaskVector motion;
	filter.track(t, e, 0.04, motion);
	EXPECT_NEAR(motion[0], 0.0, 1e-15);
	EXPECT_NEAR(motion[1], 0.02 / 0.04, 1e-9);
}

TEST(VelocityTerms, MareyBeyondTheOuterThresholdOutrunsTheJointsMotionTowardItsLimit)
{
	const JointLimits lim = test::paperLimits();
	test::Random rnd(96);
	TaskFactorizationTpl<6> f;
	StepReport r = reportBeforeTheLaw<6>(rnd, 2, f);
	r.P.setIdentity();
	r.target_motion.setZero(2);
	MareyParams p;
	Vector6d q = lim.middle();
	// Joint 2 beyond its outer threshold near q_max, the others in the middle.
	q[2] = lim.q_max[2] - 0.5 * p.rho * (1 - p.rho1) * lim.range()[2];
	const Vector6d dq1 = -r.lambda * r.primary;
	r.qdot = dq1;
	const Vector6d before = r.qdot;
	MareyTermTpl<6>(lim, p).add(q, 0.0, f, r);
	// P = I: b = |dq1_2| / P_22, lambda_l = 1, g = +e_2.
	Vector6d expected = Vector6d::Zero();
	expected[2] = -(1 + p.lambda_tune) * std::abs(dq1[2]);
	EXPECT_LE((r.q2 - expected).norm(), 1e-15);
	EXPECT_TRUE(r.qdot == before + r.q2);
	EXPECT_LE(r.qdot[2], -p.lambda_tune * std::abs(dq1[2]) + 1e-15);

	StepReport unchanged = r;
	NoVelocityTermTpl<6>{}.add(q, 0.0, f, unchanged);
	EXPECT_TRUE(unchanged.qdot == r.qdot);
}

TEST(LimitPolicies, SnsKeepsItsBoxAndTheTaskDirectionOrTheLawAsItIs)
{
	const JointLimits lim = test::paperLimits();
	test::Random rnd(97);
	MotionBounds bounds;
	bounds.dq_max.setConstant(0.05);
	SnsLimitsTpl<6> sns(lim, SnsParams{}, bounds, 1e-6);
	int scaled = 0, unchanged = 0;
	for (int k = 0; k < 100; ++k)
	{
		TaskFactorizationTpl<6> f;
		StepReport r = reportBeforeTheLaw<6>(rnd, 2, f);
		if (k % 2)
		{
			// A small law, likely within the box.
			r.lambda *= 0.01;
			r.cost.g *= 1e-3;
			r.cost.dg_dt *= 1e-3;
			r.target_motion *= 1e-3;
		}
		taskFunctionLaw<6>(f, r);
		RobotState robot;
		robot.q = rnd.jointsWithin(lim, 0.2);
		robot.qdot = r.qdot.cwiseMax(-0.04).cwiseMin(0.04);
		const Vector6d law = r.qdot;
		sns.limit(robot, f, r);
		EXPECT_TRUE(r.bounds.contains(r.qdot, 1e-12)) << k;
		if (r.bounds.contains(law))
		{
			EXPECT_TRUE(r.qdot == law);
			EXPECT_EQ(r.task_scale, 1.0);
			++unchanged;
			continue;
		}
		// The task part W qdot is the primary velocity's, at scale s > 0
		// (s = 0: no scale was feasible, the law clamped).
		if (r.task_scale == 0) continue;
		const Eigen::MatrixXd W = f.basis().leftCols(f.rank()).transpose();
		const Vector6d dq1 = f.primaryJointVelocity(r.lambda, r.primary, r.target_motion);
		EXPECT_LE((W * r.qdot - r.task_scale * W * dq1).norm(), 1e-9 * (1 + dq1.norm())) << k;
		scaled += r.task_scale < 1;
	}
	EXPECT_GT(unchanged, 10);
	EXPECT_GT(scaled, 10);
}

TEST(LimitPolicies, MoveitServoScalesByTheConditionNumberThenHaltsAfterTheRateBound)
{
	const JointLimits lim = test::paperLimits();
	MoveitServoParams p;
	const Vector6d margins = Vector6d::Constant(kMoveitJointLimitMargin);
	MoveitServoLimitsTpl<6> moveit(lim, p, margins, 0.04);
	TaskFactorizationTpl<6> f;
	RobotState robot;
	robot.q = lim.middle();
	StepReport r;
	const double lower = p.lower_singularity_threshold, hard = p.hard_stop_singularity_threshold;
	// J = diag(1, ..., 1, 1 / kappa): condition number kappa; the scale
	// falls linearly from lower to `upper`.
	const auto expectScale = [&](double kappa, double upper) {
		robot.J = Matrix6d::Identity();
		robot.J(5, 5) = 1 / kappa;
		r.qdot.setConstant(0.01);
		moveit.limit(robot, f, r);
		EXPECT_NEAR(r.condition_number, kappa, 1e-8 * kappa);
		EXPECT_NEAR(r.singularity_scale, 1 - (kappa - lower) / (upper - lower), 1e-8);
		EXPECT_TRUE(r.qdot == Vector6d::Constant(0.01 * r.singularity_scale));
	};
	// Approaching (the first step counts as such), then leaving: the band
	// widened to lower + multiplier (hard - lower).
	expectScale(20, hard);
	expectScale(19, lower + p.leaving_singularity_threshold_multiplier * (hard - lower));
	moveit.reset();
	expectScale(19, hard);

	// Joint 0 ends the period within its margin of q_max, moving toward it.
	robot.q[0] = lim.q_max[0] - 0.05;
	r.qdot.setConstant(0.01);
	moveit.afterRateBound(robot, r);
	EXPECT_EQ(r.halted, 1u);
	EXPECT_TRUE(r.qdot == Vector6d::Zero());
	p.halt_all_joints = false;
	r.qdot.setConstant(0.01);
	MoveitServoLimitsTpl<6>(lim, p, margins, 0.04).afterRateBound(robot, r);
	Vector6d others = Vector6d::Constant(0.01);
	others[0] = 0;
	EXPECT_TRUE(r.qdot == others);
}

TEST(RateBound, TheWholeCommandIsScaledOntoItsTightestBound)
{
	Vector6d dq_max;
	dq_max << 1, 1, 1, 2, 2, 2;
	Vector6d qdot;
	qdot << 0.5, -3, 0, 1, 0, 0;
	double scale = 0;
	EXPECT_EQ(boundRates<6>(dq_max, qdot, scale), nullptr);
	EXPECT_DOUBLE_EQ(scale, 1.0 / 3);
	Vector6d expected;
	expected << 0.5 / 3, -1, 0, 1.0 / 3, 0, 0;
	EXPECT_LE((qdot - expected).norm(), 1e-15);

	const Vector6d within = expected;
	EXPECT_EQ(boundRates<6>(dq_max, qdot, scale), nullptr);
	EXPECT_EQ(scale, 1.0);
	EXPECT_TRUE(qdot == within);

	qdot[2] = std::nan("");
	EXPECT_STREQ(boundRates<6>(dq_max, qdot, scale), "qdot (not finite)");
	const Vector6d unbounded = Vector6d::Constant(INFINITY);
	qdot.setZero();
	qdot[4] = 2 * kMaxJointRate;
	EXPECT_STREQ(boundRates<6>(unbounded, qdot, scale), "qdot (beyond kMaxJointRate)");
}
