/// The three variants of Marey & Chaumette's joint-limit avoidance
/// (marey.h) on constructed cases, one joint past its inner threshold, P the
/// projector I - J+J of a random 2 x 6 task Jacobian:
/// - continuous: zero in the safe zone; continuous in q at q_l0 and q_l1
///   for b in {0.5, 1, 3}; rising monotonically across the transition zone;
///   exactly -(1 + lambda_tune) b P g_i beyond q_l1, so that a joint alone
///   outside its safe zone moves toward its limit at most -lambda_tune times
///   as fast as the visual task drives it;
/// - visp_3.5 skips the joint whenever b >= 1, even beyond q_l1 (the bug);
///   visp_2026 jumps by the factor b at q_l1;
/// - where b < 1 visp_2026 equals visp_3.5 exactly, and continuous equals
///   it beyond q_l1 and within the sigmoid's rescaling (1/(1 + e^6) of the
///   term at q_l1) in the transition zone; where b >= 1 they differ;
/// - b = 1 where |(P g_i)_i| < 10 eps, and a joint of infinite range is
///   never corrected.

#include <tfservo/control/marey.h>

#include <Eigen/Dense>
#include <gtest/gtest.h>

#include <cmath>
#include <random>

using namespace tfservo;
using namespace tfservo::control;

namespace
{
constexpr int kJoint = 2;  // the joint the cases move; the others stay mid-range

struct MareyCase
{
	JointLimitsTpl<6> lim;
	Matrix6d P;
	MareyParams p;
	Vector6d q, dq1;

	explicit MareyCase(unsigned seed)
	{
		std::mt19937 rng(seed);
		std::uniform_real_distribution<double> u(-1, 1);
		lim.q_min << -0.7, -0.7, -0.5, -3.0, -0.1, -1.6;
		lim.q_max << 0.7, 0.6, 0.5, 2.8, 2.4, 1.6;
		Eigen::Matrix<double, 2, 6> J;
		for (int r = 0; r < 2; ++r)
			for (int c = 0; c < 6; ++c) J(r, c) = u(rng);
		P = Matrix6d::Identity() - J.completeOrthogonalDecomposition().pseudoInverse() * J;
		p.rho = 0.1;
		p.rho1 = 0.3;
		p.lambda_tune = 0.7;
		q = lim.middle();
		for (int i = 0; i < 6; ++i) dq1[i] = 0.1 * u(rng);
	}
	double range() const { return lim.q_max[kJoint] - lim.q_min[kJoint]; }
	double l0() const { return lim.q_max[kJoint] - p.rho * range(); }  // the upper side
	double l1() const { return l0() + p.rho * p.rho1 * range(); }
	/// dq1 of the moved joint, toward its upper limit, for the ratio b.
	void setB(double b) { dq1[kJoint] = b * std::abs(P(kJoint, kJoint)); }
	Vector6d at(double q_joint, MareyVariant variant)
	{
		q[kJoint] = q_joint;
		p.variant = variant;
		return mareyJointLimitAvoidance<6>(lim, p, P, q, dq1);
	}
};

const MareyVariant kVariants[] = {MareyVariant::Continuous, MareyVariant::Visp2026, MareyVariant::Visp35};
}  // namespace

TEST(Marey, EnumWordsAreTheKeysValues)
{
	EXPECT_EQ(enumChoices<MareyVariant>(), "continuous | visp_2026 | visp_3.5");
	EXPECT_EQ(MareyParams{}.variant, MareyVariant::Continuous);
}

TEST(Marey, ZeroInTheSafeZoneForEveryVariant)
{
	MareyCase c(1);
	c.setB(3);
	for (const MareyVariant v : kVariants)
		for (const double f : {0.0, 0.3, 0.999999})
			EXPECT_EQ(c.at(c.lim.middle()[kJoint] + f * (c.l0() - c.lim.middle()[kJoint]), v), Vector6d::Zero());
}

TEST(Marey, ContinuousIsContinuousAtBothThresholdsForEveryB)
{
	for (const double b : {0.5, 1.0, 3.0})
	{
		SCOPED_TRACE(b);
		MareyCase c(2);
		c.setB(b);
		const double h = 1e-12 * c.range();
		for (const double threshold : {c.l0(), c.l1()})
		{
			const Vector6d left = c.at(threshold - h, MareyVariant::Continuous);
			const Vector6d right = c.at(threshold + h, MareyVariant::Continuous);
			EXPECT_LT((left - right).cwiseAbs().maxCoeff(), 1e-9) << "at " << threshold;
		}
		// Not an empty claim: the term is of order b (P g_i) at q_l1.
		EXPECT_GT(c.at(c.l1(), MareyVariant::Continuous).norm(), 0.5 * b * c.P.col(kJoint).norm());
	}
	// ViSP's 2026 code jumps there by the factor b, its 3.5 code to nothing.
	MareyCase c(2);
	c.setB(3);
	const double h = 1e-12 * c.range();
	const double jump =
		c.at(c.l1() + h, MareyVariant::Visp2026).norm() / c.at(c.l1() - h, MareyVariant::Visp2026).norm();
	EXPECT_NEAR(jump, 3.0 / (1 / (1 + std::exp(-6.0))), 1e-6);
	EXPECT_EQ(c.at(c.l1() + h, MareyVariant::Visp35), Vector6d::Zero());
}

TEST(Marey, ContinuousRisesMonotonicallyAcrossTheTransitionZone)
{
	for (const double b : {0.5, 1.0, 3.0})
	{
		SCOPED_TRACE(b);
		MareyCase c(3);
		c.setB(b);
		double previous = 0;
		for (int k = 1; k <= 200; ++k)
		{
			const double q = c.l0() + (c.l1() - c.l0()) * k / 200.0;
			// The term is a multiple of -P g_i: its size along P g_i.
			const double size = -c.at(q, MareyVariant::Continuous).dot(c.P.col(kJoint));
			EXPECT_GE(size, previous) << "step " << k;
			previous = size;
		}
	}
}

TEST(Marey, BeyondTheOuterThresholdTheJointNeverMovesTowardItsLimit)
{
	for (const double b : {0.5, 1.0, 3.0})
	{
		SCOPED_TRACE(b);
		MareyCase c(4);
		c.setB(b);
		const double q = c.l1() + 0.5 * (c.lim.q_max[kJoint] - c.l1());
		const Vector6d q2 = c.at(q, MareyVariant::Continuous);
		const Vector6d expected = -(1 + c.p.lambda_tune) * b * c.P.col(kJoint);
		EXPECT_LT((q2 - expected).cwiseAbs().maxCoeff(), 1e-15);
		EXPECT_EQ(c.at(q, MareyVariant::Visp2026), q2);
		// The joint's total rate toward its upper limit.
		const double toward = c.dq1[kJoint] + q2[kJoint];
		EXPECT_LE(toward, -c.p.lambda_tune * c.dq1[kJoint] + 1e-15);
		EXPECT_GT(c.dq1[kJoint], 0);  // the visual task drives it there
	}
}

TEST(Marey, VariantsAgreeWhereBIsBelowOneAndDifferOnlyAboveIt)
{
	std::mt19937 rng(5);
	std::uniform_real_distribution<double> u(0, 1);
	int below = 0, above = 0;
	for (int k = 0; k < 2000; ++k)
	{
		MareyCase c(100 + k);
		const double b = 2.5 * u(rng);
		c.setB(b);
		// Anywhere from q_l0 to the limit, the transition zone half the time.
		const bool transition = k % 2 == 0;
		const double q =
			transition ? c.l0() + u(rng) * (c.l1() - c.l0()) : c.l1() + u(rng) * (c.lim.q_max[kJoint] - c.l1());
		const Vector6d old = c.at(q, MareyVariant::Visp35), fixed = c.at(q, MareyVariant::Visp2026),
					   continuous = c.at(q, MareyVariant::Continuous);
		if (b < 1)
		{
			++below;
			EXPECT_EQ(fixed, old);
			const double sigmoid_at_l0 = 1 / (1 + std::exp(6.0));
			// |weight - sigmoid| <= s0 / (1 - 2 s0) of the term at q_l1.
			const double full = (1 + c.p.lambda_tune) * b * c.P.col(kJoint).norm();
			const double bound = transition ? sigmoid_at_l0 / (1 - 2 * sigmoid_at_l0) * full : 0.0;
			EXPECT_LE((continuous - old).norm(), bound + 1e-15);
		}
		else
		{
			++above;
			EXPECT_EQ(old, Vector6d::Zero());  // ViSP 3.5 skips the joint
			EXPECT_GT(fixed.norm(), 0.0);
			if (!transition)
			{
				EXPECT_EQ(continuous, fixed);
			}
		}
	}
	EXPECT_GT(below, 500);
	EXPECT_GT(above, 500);
}

TEST(Marey, VanishingProjectionGivesBOneAndAnInfiniteRangeNoTerm)
{
	MareyCase c(6);
	c.P.col(kJoint).setConstant(0.3);
	c.P(kJoint, kJoint) = 1e-17;
	c.dq1[kJoint] = 0.2;
	const double q = c.l1() + 0.1 * (c.lim.q_max[kJoint] - c.l1());
	for (const MareyVariant v : {MareyVariant::Continuous, MareyVariant::Visp2026})
	{
		const Vector6d q2 = c.at(q, v);
		EXPECT_TRUE(q2.allFinite());
		EXPECT_LT((q2 + (1 + c.p.lambda_tune) * c.P.col(kJoint)).cwiseAbs().maxCoeff(), 1e-15);
	}
	MareyCase open(7);
	open.setB(0.5);
	open.lim.q_max[kJoint] = std::numeric_limits<double>::infinity();
	for (const MareyVariant v : kVariants) EXPECT_EQ(open.at(1e9, v), Vector6d::Zero());
}
