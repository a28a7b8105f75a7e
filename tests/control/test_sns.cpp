/// SNS (sns.h) on random tasks, against independent references:
/// - the braking speed against a step-by-step simulation of the braking;
/// - on >= 1000 random (H, task velocity, box) cases: every bound holds; the
///   unconstrained solution H+ xdot (SVD) is returned unchanged when it is
///   within the box; H qdot = s xdot with 0 < s <= 1; the secondary motion
///   never changes H qdot;
/// - the task scale against a brute-force enumeration of the saturation sets
///   (each joint free, at its min or at its max: 3^6 candidates; for each,
///   the min-norm solution of the free joints at the largest scale that
///   keeps them within their bounds): how often SNS finds the best scale,
///   and the worst ratio, printed; the same for 7 joints (3^7 sets).

#include <tfservo/control/sns.h>

#include <Eigen/SVD>
#include <gtest/gtest.h>

#include "helpers.h"

using namespace tfservo;
using namespace tfservo::control;

namespace
{
using RowMatrix = SnsSolver::RowMatrix;
using RowVector = SnsSolver::RowVector;

Eigen::MatrixXd pinv(const Eigen::MatrixXd& M)
{
	Eigen::JacobiSVD<Eigen::MatrixXd> svd(M, Eigen::ComputeThinU | Eigen::ComputeThinV);
	Eigen::VectorXd inv = svd.singularValues();
	const double tol = 1e-12 * (inv.size() ? inv[0] : 0.0);
	for (int i = 0; i < inv.size(); ++i) inv[i] = inv[i] > tol ? 1.0 / inv[i] : 0.0;
	return svd.matrixV() * inv.asDiagonal() * svd.matrixU().transpose();
}

/// The largest s in (0, 1] with lo <= s a + b <= hi (0 if none).
double bestScale(
	const Eigen::VectorXd& a, const Eigen::VectorXd& b, const Eigen::VectorXd& lo, const Eigen::VectorXd& hi)
{
	double smin = 0.0, smax = 1.0;
	for (int i = 0; i < a.size(); ++i)
	{
		if (a[i] == 0.0)
		{
			if (b[i] < lo[i] - 1e-12 || b[i] > hi[i] + 1e-12) return 0.0;
			continue;
		}
		double l = (lo[i] - b[i]) / a[i], u = (hi[i] - b[i]) / a[i];
		if (a[i] < 0) std::swap(l, u);
		smin = std::max(smin, l);
		smax = std::min(smax, u);
	}
	return smin <= smax + 1e-12 ? smax : 0.0;
}

/// Brute force over the 3^N saturation sets.
template <int N>
double bruteForceScale(const Eigen::MatrixXd& H, const Eigen::VectorXd& xdot, const VelocityBoxTpl<N>& box)
{
	const int m = static_cast<int>(H.rows());
	double best = 0.0;
	const int sets = static_cast<int>(std::pow(3, N));
	for (int code = 0; code < sets; ++code)
	{
		int c = code;
		std::vector<int> freeJoints;
		Eigen::VectorXd qs = Eigen::VectorXd::Zero(N);
		for (int j = 0; j < N; ++j, c /= 3)
		{
			if (c % 3 == 0)
				freeJoints.push_back(j);
			else
				qs[j] = c % 3 == 1 ? box.lo[j] : box.hi[j];
		}
		const int k = static_cast<int>(freeJoints.size());
		if (k < m) continue;
		Eigen::MatrixXd HF(m, k);
		Eigen::VectorXd lo(k), hi(k);
		for (int i = 0; i < k; ++i)
		{
			HF.col(i) = H.col(freeJoints[i]);
			lo[i] = box.lo[freeJoints[i]];
			hi[i] = box.hi[freeJoints[i]];
		}
		Eigen::JacobiSVD<Eigen::MatrixXd> svd(HF);
		if (svd.singularValues()[m - 1] < 1e-9 * svd.singularValues()[0]) continue;	 // not exact for every s
		const Eigen::MatrixXd HFp = pinv(HF);
		const Eigen::VectorXd a = HFp * xdot, b = -HFp * (H * qs);
		best = std::max(best, bestScale(a, b, lo, hi));
	}
	return best;
}

/// A task of m rows for N joints.
template <int N = kDefaultJoints>
struct RandomProblem
{
	Eigen::MatrixXd H;
	Eigen::VectorXd xdot;
	VelocityBoxTpl<N> box;
	JointVector<N> qdot2 = JointVector<N>::Zero();
};

template <int N = kDefaultJoints>
RandomProblem<N> randomProblem(test::Random& rnd, int m, double demand, bool secondary)
{
	RandomProblem<N> p;
	p.H = Eigen::MatrixXd(m, N);
	for (int i = 0; i < m; ++i)
		for (int j = 0; j < N; ++j) p.H(i, j) = rnd.uniform(-1, 1);
	for (int j = 0; j < N; ++j)
	{
		p.box.lo[j] = -rnd.uniform(0.05, 1.0);
		p.box.hi[j] = rnd.uniform(0.05, 1.0);
	}
	// The task velocity, so that H+ xdot overshoots the box by about `demand`.
	Eigen::VectorXd x(m);
	for (int i = 0; i < m; ++i) x[i] = rnd.normal(1.0);
	const Eigen::VectorXd q = pinv(p.H) * x;
	p.xdot = x * (demand / q.cwiseAbs().maxCoeff());
	if (secondary)
		for (int j = 0; j < N; ++j) p.qdot2[j] = rnd.normal(0.5);
	return p;
}

template <int N>
SnsResultTpl<N> solve(SnsSolverTpl<N>& sns, const RandomProblem<N>& p)
{
	const typename SnsSolverTpl<N>::RowMatrix A = p.H;
	const typename SnsSolverTpl<N>::RowVector y = p.xdot;
	return sns.solve(A, y, p.qdot2, p.box);
}
}  // namespace

namespace
{
/// brakingSpeed as it was, counting the number of braking periods n up and
/// down from the quadratic's root in steps of 1.0: exact where it ends, and
/// it never ends once n + 1.0 == n (a hang reached from valid limits).
double brakingSpeedByCounting(double d, double A, double T)
{
	if (!(d > 0.0)) return 0.0;
	const double x = d / (A * T * T);
	double n = std::max(1.0, std::ceil(0.5 * (std::sqrt(1.0 + 8.0 * x) - 1.0)));
	while (0.5 * n * (n + 1.0) < x) n += 1.0;
	while (n > 1.0 && 0.5 * n * (n - 1.0) >= x) n -= 1.0;
	if (n == 1.0) return d / T;
	return (d / T + 0.5 * A * T * n * (n - 1.0)) / n;
}
}  // namespace

TEST(Sns, BrakingSpeedInClosedFormEqualsTheCountAndEndsOnAnyDistance)
{
	// Where the count ends and is exact (n (n + 1) below 2^53): at every
	// boundary of n, the triangular numbers and their neighbours, for
	// n up to 10^6, and at random distances.
	const double A = 1.0, T = 1.0;
	int compared = 0;
	for (double n = 1; n <= 1e6; n += 1)
	{
		const double x = 0.5 * n * (n + 1.0);
		for (const double d : {x, std::nextafter(x, 0.0), std::nextafter(x, 2 * x)})
		{
			ASSERT_EQ(brakingSpeed(d, A, T), brakingSpeedByCounting(d, A, T)) << "d " << d;
			++compared;
		}
	}
	test::Random rnd(81);
	for (int k = 0; k < 100000; ++k)
	{
		const double d = std::pow(10.0, rnd.uniform(-8, 1)), a = rnd.uniform(1e-3, 10), t = rnd.uniform(1e-3, 0.1);
		ASSERT_EQ(brakingSpeed(d, a, t), brakingSpeedByCounting(d, a, t)) << d << " " << a << " " << t;
		++compared;
	}
	EXPECT_EQ(compared, 3000000 + 100000);
	// Past what the count can do (an acceleration bound of 1e-29, a range of
	// 1e30 m, both valid INI values): an answer, finite and at most d / T,
	// the continuous sqrt(2 A d) to 1e-6; infinite for an infinite distance.
	for (const double d : {1e20, 1e100, 1e250, 1e300, 1.7e308})
		for (const double a : {1e-29, 1.0})
		{
			const double v = brakingSpeed(d, a, 0.04);
			EXPECT_TRUE(std::isfinite(v)) << d << " " << a;
			EXPECT_LE(v, d / 0.04);
			EXPECT_NEAR(v / (std::sqrt(2 * a) * std::sqrt(d)), 1.0, 1e-6) << d << " " << a;
		}
	EXPECT_EQ(
		brakingSpeed(std::numeric_limits<double>::infinity(), 1.0, 0.04), std::numeric_limits<double>::infinity());
	EXPECT_NEAR(brakingSpeed(1.0, 1e-300, 1e-10) / std::sqrt(2e-300), 1.0, 1e-12);	// A T^2 underflows
}

TEST(Sns, BrakingSpeedStopsWithinTheDistanceAndNoFaster)
{
	test::Random rnd(80);
	for (int k = 0; k < 2000; ++k)
	{
		const double A = rnd.uniform(0.1, 10), T = rnd.uniform(0.001, 0.1);
		const double d = std::pow(10.0, rnd.uniform(-6, 0));
		const double v = brakingSpeed(d, A, T);
		// Simulated braking: each period holds the speed, which then drops by
		// A T until a stop is allowed (speed <= A T).
		auto distance = [&](double speed) {
			double s = 0;
			for (double w = speed; w > 0; w -= A * T) s += w * T;
			return s;
		};
		EXPECT_LE(distance(v), d * (1 + 1e-12)) << k;
		EXPECT_GT(distance(v * (1 + 1e-6) + 1e-12), d) << k;
		EXPECT_LE(v, d / T * (1 + 1e-12));
		// Recursively feasible: from v, the next period still can brake.
		EXPECT_GE(brakingSpeed(d - v * T, A, T), v - A * T - 1e-12 * (1 + v)) << k;
	}
	// Far from the limit, the continuous sqrt(2 A d), minus about A T / 2.
	EXPECT_NEAR(brakingSpeed(1.0, 1.0, 0.001), std::sqrt(2.0) - 0.0005, 1e-6);
	EXPECT_EQ(brakingSpeed(0.0, 1.0, 0.04), 0.0);
	EXPECT_EQ(brakingSpeed(0.001, 1.0, 0.04), 0.001 / 0.04);  // A T^2 = 1.6 mm
}

TEST(Sns, VelocityBoxHoldsThePositionVelocityAndAccelerationBounds)
{
	const JointLimits lim = test::paperLimits();
	test::Random rnd(81);
	SnsParams p;
	const double T = 0.04;
	const Vector6d dq_max = (Vector6d() << 0.3, 0.3, 0.3, 0.5, 0.5, 0.5).finished();
	for (int k = 0; k < 1000; ++k)
	{
		const Vector6d q = rnd.jointsWithin(lim);
		Vector6d prev;
		for (int i = 0; i < 6; ++i) prev[i] = rnd.uniform(-0.5, 0.5);
		const VelocityBox box = velocityBox(lim, q, prev, dq_max, p, T);
		for (int i = 0; i < 6; ++i)
		{
			ASSERT_LE(box.lo[i], box.hi[i]);
			const double keep = p.margin * (lim.q_max[i] - lim.q_min[i]);
			// Within the shrunk limits after one period, whatever the command.
			EXPECT_LE(q[i] + T * box.hi[i], lim.q_max[i] - keep + 1e-15);
			EXPECT_GE(q[i] + T * box.lo[i], lim.q_min[i] + keep - 1e-15);
			EXPECT_LE(box.hi[i], dq_max[i]);
			EXPECT_GE(box.lo[i], -dq_max[i]);
			// The acceleration bound, unless it contradicts the others: then
			// the box is the single admissible speed nearest to it.
			const bool reachable = box.hi[i] >= prev[i] - p.ddq_max[i] * T && box.lo[i] <= prev[i] + p.ddq_max[i] * T;
			if (box.lo[i] < box.hi[i])
			{
				EXPECT_TRUE(reachable);
				EXPECT_GE(box.lo[i], prev[i] - p.ddq_max[i] * T - 1e-15);
				EXPECT_LE(box.hi[i], prev[i] + p.ddq_max[i] * T + 1e-15);
			}
		}
	}
}

namespace
{
/// `cases` random tasks of 2 and 4 rows for N joints against brute force.
template <int N>
void randomTasksAgainstBruteForce(unsigned seed, int cases)
{
	test::Random rnd(seed);
	SnsSolverTpl<N> sns;
	int unconstrained = 0, scaled = 0, best_found = 0, saturated_all = 0;
	double worst_ratio = 1.0, worst_bound = 0.0, worst_task = 0.0;
	for (int k = 0; k < cases; ++k)
	{
		const int m = k % 3 == 0 ? 4 : 2;
		const double demand = std::pow(10.0, rnd.uniform(-1.0, 1.0));
		const RandomProblem<N> p = randomProblem<N>(rnd, m, demand, false);
		const SnsResultTpl<N> r = solve(sns, p);
		ASSERT_TRUE(r.feasible) << k;  // 0 is in every box
		// Every bound.
		const double over = std::max((p.box.lo - r.qdot).maxCoeff(), (r.qdot - p.box.hi).maxCoeff());
		worst_bound = std::max(worst_bound, over);
		EXPECT_LE(over, 1e-12) << k;
		// The task, scaled: H qdot = s xdot.
		EXPECT_GT(r.task_scale, 0.0) << k;
		EXPECT_LE(r.task_scale, 1.0) << k;
		const double task = (p.H * r.qdot - r.task_scale * p.xdot).cwiseAbs().maxCoeff();
		worst_task = std::max(worst_task, task);
		EXPECT_LE(task, 1e-9) << k;
		// The unconstrained solution, when feasible, unchanged.
		const Eigen::VectorXd q_star = pinv(p.H) * p.xdot;
		const bool inside = ((q_star.array() >= p.box.lo.array()) && (q_star.array() <= p.box.hi.array())).all();
		if (inside)
		{
			++unconstrained;
			EXPECT_LE((r.qdot - q_star).cwiseAbs().maxCoeff(), 1e-12) << k;
			EXPECT_EQ(r.task_scale, 1.0);
		}
		scaled += r.task_scale < 1.0;
		saturated_all += __builtin_popcount(r.saturated) == N - m;
		// Against brute force.
		const double best = bruteForceScale(p.H, p.xdot, p.box);
		EXPECT_LE(r.task_scale, best + 1e-9) << k;	// a scale above the best cannot be exact and feasible
		const double ratio = best > 0 ? r.task_scale / best : 1.0;
		worst_ratio = std::min(worst_ratio, ratio);
		best_found += ratio >= 1.0 - 1e-9;
	}
	EXPECT_GT(unconstrained, cases / 12);
	EXPECT_GT(scaled, cases / 4);
	EXPECT_GT(saturated_all, cases / 12);
	std::printf(
		"sns: %d random cases (H 2x%d and 4x%d), %d unconstrained feasible, %d scaled, %d with every free joint "
		"saturated; worst bound excess %.3g, worst |H qdot - s xdot| %.3g; best scale (brute force, 3^%d sets) "
		"found in %d of %d (%.1f %%), worst ratio s / s_best = %.4f\n",
		cases, N, N, unconstrained, scaled, saturated_all, worst_bound, worst_task, N, best_found, cases,
		100.0 * best_found / cases, worst_ratio);
}
}  // namespace

TEST(Sns, RandomTasksKeepEveryBoundAndTheTaskDirectionAgainstBruteForce) { randomTasksAgainstBruteForce<6>(82, 1200); }

TEST(Sns, SevenJointsKeepEveryBoundAndTheTaskDirectionAgainstBruteForce) { randomTasksAgainstBruteForce<7>(84, 400); }

TEST(Sns, SecondaryMotionKeepsTheTaskAndTheBounds)
{
	test::Random rnd(83);
	SnsSolver sns;
	int with_room = 0;
	for (int k = 0; k < 1000; ++k)
	{
		const int m = k % 2 == 0 ? 2 : 4;
		const RandomProblem<> p = randomProblem(rnd, m, std::pow(10.0, rnd.uniform(-1.0, 0.7)), true);
		const SnsResult r = solve(sns, p);
		ASSERT_TRUE(r.feasible);
		EXPECT_LE(std::max((p.box.lo - r.qdot).maxCoeff(), (r.qdot - p.box.hi).maxCoeff()), 1e-12) << k;
		EXPECT_LE((p.H * r.qdot - r.task_scale * p.xdot).cwiseAbs().maxCoeff(), 1e-9) << k;
		EXPECT_GE(r.secondary_scale, 0.0);
		EXPECT_LE(r.secondary_scale, 1.0);
		// The secondary motion is of lower priority: the task keeps the scale
		// it has alone, unless the unconstrained solution with the secondary
		// motion is within the box (returned unchanged, s = 1).
		RandomProblem<> alone = p;
		alone.qdot2.setZero();
		if (solve(sns, alone).task_scale != r.task_scale)
		{
			const Eigen::MatrixXd Hp = pinv(p.H);
			const Eigen::VectorXd q = Hp * p.xdot + (Eigen::MatrixXd::Identity(6, 6) - Hp * p.H) * p.qdot2;
			EXPECT_TRUE(((q.array() >= p.box.lo.array()) && (q.array() <= p.box.hi.array())).all()) << k;
			EXPECT_EQ(r.task_scale, 1.0);
		}
		with_room += r.secondary_scale > 0.0;
	}
	EXPECT_GT(with_room, 300);
}

TEST(Sns, EmptyBoxAtRestIsReportedInfeasibleAndClamped)
{
	// A box that excludes 0 and every exact solution: one row, H = e1^T, and
	// joint 1 bounded away from the task's sign.
	RowMatrix A(1, 6);
	A << 1, 0, 0, 0, 0, 0;
	RowVector y(1);
	y << 1.0;
	VelocityBox box;
	box.lo.setConstant(-1);
	box.hi.setConstant(1);
	box.lo[0] = -0.5;
	box.hi[0] = -0.2;
	SnsSolver sns;
	const SnsResult& r = sns.solve(A, y, Vector6d::Zero(), box);
	EXPECT_FALSE(r.feasible);
	EXPECT_EQ(r.task_scale, 0.0);
	EXPECT_TRUE(box.contains(r.qdot));
}

TEST(Sns, FullRankTaskIntoABoundItSitsAtIsClampedWithScaleZero)
{
	// A task of rank 6 (no redundancy) that needs joint 3 to move below a
	// bound of 0 (the axis on its position limit): no scale > 0 is feasible,
	// though 0 is in the box. The answer: A^-1 y clamped into the box.
	test::Random rnd(84);
	RowMatrix A(6, 6);
	for (int i = 0; i < 6; ++i)
		for (int j = 0; j < 6; ++j) A(i, j) = rnd.normal(1.0) + (i == j ? 3.0 : 0.0);
	Vector6d wanted;
	wanted << 0.1, -0.2, -0.3, 0.05, 0.5, -0.05;
	const RowVector y = A * wanted;
	VelocityBox box;
	box.lo.setConstant(-0.4);
	box.hi.setConstant(0.4);
	box.lo[2] = 0.0;
	SnsSolver sns;
	const SnsResult& r = sns.solve(A, y, Vector6d::Zero(), box);
	EXPECT_FALSE(r.feasible);
	EXPECT_EQ(r.task_scale, 0.0);
	Vector6d clamped = wanted;
	clamped[2] = 0.0;
	clamped[4] = 0.4;
	EXPECT_LE((r.qdot - clamped).cwiseAbs().maxCoeff(), 1e-12);
}
