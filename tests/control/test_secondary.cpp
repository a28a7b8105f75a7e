/// Secondary costs: every g_s against central finite differences of its
/// h_s, every d(g_s)/dt against finite differences in t, continuity across
/// the activation thresholds, the bounds of eq. (9), the thresholds of Table 1.

#include <tfservo/control/secondary.h>

#include <gtest/gtest.h>

#include <functional>

#include "helpers.h"

using namespace tfservo;
using namespace tfservo::control;

namespace
{
constexpr double kStep = 1e-6;

/// Central difference of h in q_i, compared relative to max(1, |g|).
void expectGradient(const std::function<CostValue(const Vector6d&)>& cost, const Vector6d& q, const char* what)
{
	const CostValue c = cost(q);
	for (int i = 0; i < kDefaultJoints; ++i)
	{
		const Vector6d dq = Vector6d::Unit(i) * kStep;
		const double fd = (cost(q + dq).h - cost(q - dq).h) / (2 * kStep);
		EXPECT_LE(std::abs(fd - c.g[i]), 1e-6 * std::max(1.0, std::abs(c.g[i])))
			<< what << " axis " << i << ": fd " << fd << " g " << c.g[i];
	}
}

/// A smooth stand-in for det J(q) with its analytic gradient; crosses zero.
double fakeDet(const Vector6d& q) { return std::cos(q[4]) * (1.0 + 0.3 * q[0]) + 0.1 * std::sin(q[3]); }
Vector6d fakeDetGradient(const Vector6d& q)
{
	Vector6d g = Vector6d::Zero();
	g[0] = 0.3 * std::cos(q[4]);
	g[3] = 0.1 * std::cos(q[3]);
	g[4] = -std::sin(q[4]) * (1.0 + 0.3 * q[0]);
	return g;
}
}  // namespace

TEST(Secondary, PositionGradientMatchesFiniteDifferences)
{
	const JointLimits lim = test::paperLimits();
	test::Random rnd(10);
	for (int k = 0; k < 50; ++k)
		expectGradient([&](const Vector6d& q) { return positionCost(lim, 0.4, q); }, rnd.jointsWithin(lim), "position");
}

TEST(Secondary, PositionGradientWithinHalfBeta)
{
	const JointLimits lim = test::paperLimits();
	const double beta = 0.4;
	test::Random rnd(11);
	for (int k = 0; k < 200; ++k)
	{
		const CostValue c = positionCost(lim, beta, rnd.jointsWithin(lim));
		EXPECT_LE(c.g.lpNorm<Eigen::Infinity>(), beta / 2);
		EXPECT_EQ(c.dg_dt, Vector6d::Zero());
	}
	EXPECT_NEAR(positionCost(lim, beta, lim.q_max).g.minCoeff(), beta / 2, 1e-15);
	EXPECT_NEAR(positionCost(lim, beta, lim.q_min).g.maxCoeff(), -beta / 2, 1e-15);
	EXPECT_EQ(positionCost(lim, beta, lim.middle()).h, 0.0);
}

TEST(Secondary, VelocityGradientAndTimeDerivativeMatchFiniteDifferences)
{
	const JointLimits lim = test::paperLimits();
	test::Random rnd(12);
	const double alpha = 1.3, beta = 0.4, t0 = 0.7;
	for (int k = 0; k < 50; ++k)
	{
		const Vector6d q0 = rnd.jointsWithin(lim);
		const Vector6d q = rnd.jointsWithin(lim);
		const double t = rnd.uniform(t0, t0 + 5);
		expectGradient(
			[&](const Vector6d& qq) { return velocityCost(lim, alpha, beta, q0, t0, qq, t); }, q, "velocity");
		const CostValue c = velocityCost(lim, alpha, beta, q0, t0, q, t);
		const Vector6d fd = (velocityCost(lim, alpha, beta, q0, t0, q, t + kStep).g -
							 velocityCost(lim, alpha, beta, q0, t0, q, t - kStep).g) /
							(2 * kStep);
		EXPECT_LE((fd - c.dg_dt).lpNorm<Eigen::Infinity>(), 1e-6 * std::max(1.0, c.dg_dt.lpNorm<Eigen::Infinity>()));
	}
}

TEST(Secondary, VelocityReferenceSolvesEq10)
{
	const JointLimits lim = test::paperLimits();
	test::Random rnd(13);
	const double alpha = 0.8, t0 = 0.5;
	const Vector6d q0 = rnd.jointsWithin(lim);
	EXPECT_LE((velocityReference(lim, alpha, q0, t0, t0) - q0).norm(), 1e-15);
	for (double t : {0.6, 2.0, 10.0})
	{
		const Vector6d qs = velocityReference(lim, alpha, q0, t0, t);
		const Vector6d dqs =
			(velocityReference(lim, alpha, q0, t0, t + kStep) - velocityReference(lim, alpha, q0, t0, t - kStep)) /
			(2 * kStep);
		// Eq. (10): dq*/dt = -alpha (q* - q_end) / (q_max - q_min).
		const Vector6d rhs = (-alpha * (qs - lim.middle()).array() / lim.range().array()).matrix();
		EXPECT_LE((dqs - rhs).lpNorm<Eigen::Infinity>(), 1e-8);
	}
}

TEST(Secondary, ThresholdGradientMatchesFiniteDifferences)
{
	const JointLimits lim = test::paperLimits();
	test::Random rnd(14);
	int active = 0;
	for (int k = 0; k < 100; ++k)
	{
		const Vector6d q = rnd.jointsWithin(lim);
		expectGradient([&](const Vector6d& qq) { return thresholdCost(lim, 0.4, 0.1, qq); }, q, "thresholds");
		const CostValue c = thresholdCost(lim, 0.4, 0.1, q);
		EXPECT_EQ(c.dg_dt, Vector6d::Zero());
		active += c.g.count() > 0;
	}
	EXPECT_GT(active, 50);	// most draws do activate some axis
}

TEST(Secondary, ThresholdGradientContinuousAcrossThresholds)
{
	const JointLimits lim = test::paperLimits();
	const double rho = 0.1, beta = 0.4;
	const Vector6d mid = lim.middle();
	for (int i = 0; i < kDefaultJoints; ++i)
		for (double edge : {lim.activationMin(rho)[i], lim.activationMax(rho)[i]})
		{
			Vector6d below = mid, above = mid;
			below[i] = edge - 1e-9;
			above[i] = edge + 1e-9;
			const double gb = thresholdCost(lim, beta, rho, below).g[i];
			const double ga = thresholdCost(lim, beta, rho, above).g[i];
			EXPECT_LE(std::abs(gb - ga), 1e-9) << "axis " << i;
			EXPECT_LE(std::abs(gb), 1e-9);
		}
	EXPECT_EQ(thresholdCost(lim, beta, rho, mid).h, 0.0);
}

TEST(Secondary, ThresholdsOfTable1)
{
	// Table 1, "Act. Threshold Max/Min" (mm, deg; the paper rounds to units).
	const JointLimits lim = test::paperLimits();
	const Vector6d hi = defaultJointUnits(kDefaultJoints).toDisplay(lim.activationMax(0.1));
	const Vector6d lo = defaultJointUnits(kDefaultJoints).toDisplay(lim.activationMin(0.1));
	const double paper_hi[] = {601, 501, 400, 129, 126, 72};
	const double paper_lo[] = {-591, -611, -396, -138, 9, -72};
	for (int i = 0; i < kDefaultJoints; ++i)
	{
		EXPECT_LT(std::abs(hi[i] - paper_hi[i]), 1.0) << "axis " << i;
		EXPECT_LT(std::abs(lo[i] - paper_lo[i]), 1.0) << "axis " << i;
	}
	EXPECT_NEAR(hi[0], 601, 1e-9);
	EXPECT_NEAR(lo[0], -591, 1e-9);
}

TEST(Secondary, SingularityGradientMatchesFiniteDifferencesOutsideBand)
{
	const JointLimits lim = test::paperLimits();
	const double eps = 0.1;
	test::Random rnd(15);
	int checked = 0;
	auto cost = [&](const Vector6d& q) { return singularityCost(fakeDet(q), fakeDetGradient(q), eps); };
	for (int k = 0; k < 200 && checked < 50; ++k)
	{
		const Vector6d q = rnd.jointsWithin(lim);
		if (std::abs(fakeDet(q)) < eps + 1e-3) continue;
		expectGradient(cost, q, "singularity");
		EXPECT_EQ(cost(q).dg_dt, Vector6d::Zero());
		++checked;
	}
	EXPECT_EQ(checked, 50);
}

TEST(Secondary, SingularityBandKeepsTrueDerivativeAndDeterministicSign)
{
	const double eps = 0.1;
	Vector6d dd = Vector6d::Zero();
	dd[4] = -1.0;  // Afma6: d(cos q5)/dq5 at q5 = 90 deg
	const CostValue at0 = singularityCost(0.0, dd, eps);
	EXPECT_EQ(at0.h, 1 / eps);
	// sign(0) := +1: g = -d(det)/dq / eps^2, so -g pushes det up.
	EXPECT_EQ(at0.g[4], 1 / (eps * eps));
	const CostValue neg = singularityCost(-0.05, dd, eps);
	EXPECT_EQ(neg.h, 1 / eps);
	EXPECT_EQ(neg.g[4], -1 / (eps * eps));
	// Continuous at |det| = epsilon.
	for (double s : {1.0, -1.0})
	{
		const CostValue in = singularityCost(s * (eps - 1e-12), dd, eps);
		const CostValue out = singularityCost(s * (eps + 1e-12), dd, eps);
		EXPECT_NEAR(in.h, out.h, 1e-9);
		EXPECT_NEAR(in.g[4], out.g[4], 1e-7);
	}
	// Bounded below by 1/|det|: the 1/det of eq. (19) is not.
	EXPECT_GT(singularityCost(-0.5, dd, eps).h, 0.0);
}

TEST(Secondary, GlobalCostIsJointPlusKSingularity)
{
	const JointLimits lim = test::paperLimits();
	test::Random rnd(16);
	SecondaryParams p;
	p.joint = JointCost::Velocity;
	p.singularity_K = 0.0005;
	p.singularity_epsilon = 0.1;
	SecondaryTask task(p, lim);
	const Vector6d q0 = rnd.jointsWithin(lim);
	task.reset(q0, 1.0);
	const Vector6d q = rnd.jointsWithin(lim);
	const double det = fakeDet(q);
	const CostValue c = task.evaluate(q, 2.5, det, fakeDetGradient(q));
	const CostValue j = velocityCost(lim, p.alpha, p.beta, q0, 1.0, q, 2.5);
	const CostValue s = singularityCost(det, fakeDetGradient(q), 0.1);
	EXPECT_DOUBLE_EQ(c.h, j.h + 0.0005 * s.h);
	EXPECT_LE((c.g - (j.g + 0.0005 * s.g)).norm(), 1e-15);
	EXPECT_LE((c.dg_dt - j.dg_dt).norm(), 1e-15);

	p.joint = JointCost::None;
	p.singularity_K = 0.0;
	const CostValue none = SecondaryTask(p, lim).evaluate(q, 0, 0.0, Vector6d::Zero());
	EXPECT_EQ(none.h, 0.0);
	EXPECT_EQ(none.g, Vector6d::Zero());
}

TEST(Secondary, EverySecondaryTaskAgainstFiniteDifferencesInQAndT)
{
	// Through SecondaryTask, every joint cost with the singularity term on,
	// det J(q) a smooth function of q: g against d(h)/dq, d(g)/dt against
	// the time difference of g at fixed q.
	const JointLimits lim = test::paperLimits();
	test::Random rnd(17);
	for (JointCost joint : {JointCost::None, JointCost::Position, JointCost::Velocity, JointCost::Thresholds})
	{
		SecondaryParams p;
		p.joint = joint;
		p.singularity_K = 0.0005;
		SecondaryTask task(p, lim);
		task.reset(rnd.jointsWithin(lim), 0.3);
		for (int k = 0; k < 20; ++k)
		{
			const Vector6d q = rnd.jointsWithin(lim);
			if (std::abs(fakeDet(q)) < p.singularity_epsilon + 1e-3) continue;
			const double t = rnd.uniform(0.3, 4);
			expectGradient(
				[&](const Vector6d& qq) { return task.evaluate(qq, t, fakeDet(qq), fakeDetGradient(qq)); }, q,
				toString(joint));
			const double det = fakeDet(q);
			const Vector6d dd = fakeDetGradient(q);
			const CostValue c = task.evaluate(q, t, det, dd);
			const Vector6d fd =
				(task.evaluate(q, t + kStep, det, dd).g - task.evaluate(q, t - kStep, det, dd).g) / (2 * kStep);
			EXPECT_LE((fd - c.dg_dt).lpNorm<Eigen::Infinity>(), 1e-6 * std::max(1.0, c.dg_dt.lpNorm<Eigen::Infinity>()))
				<< toString(joint);
		}
	}
}
