#pragma once
/// Shared fixtures of the control tests: the paper's Table 1 limits, random
/// draws with fixed seeds.

#include <tfservo/control/TaskFunctionController.h>
#include <tfservo/core/joints.h>

#include <cmath>
#include <random>

namespace tfservo::control::test
{
/// secondary = marey: Marey & Chaumette's velocity term, no cost.
inline constexpr JointLimitAvoidance kMarey{JointCost::None, VelocityTerm::Marey};

/// Table 1 of the paper, SI.
inline JointLimits paperLimits()
{
	const double d = M_PI / 180;
	JointLimits l;
	l.q_max << 0.750, 0.640, 0.500, 162 * d, 141 * d, 90 * d;
	l.q_min << -0.740, -0.750, -0.496, -171 * d, -5 * d, -90 * d;
	return l;
}

class Random
{
   public:
	explicit Random(unsigned seed) : gen_(seed) {}
	double uniform(double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(gen_); }
	int integer(int lo, int hi) { return std::uniform_int_distribution<int>(lo, hi)(gen_); }
	double normal(double sigma) { return std::normal_distribution<double>(0.0, sigma)(gen_); }
	template <int N>
	JointVector<N> jointsWithin(const JointLimitsTpl<N>& l, double margin = 0.0)
	{
		JointVector<N> q;
		for (int i = 0; i < N; ++i)
		{
			const double r = l.q_max[i] - l.q_min[i];
			q[i] = uniform(l.q_min[i] + margin * r, l.q_max[i] - margin * r);
		}
		return q;
	}
	template <int R, int C>
	Eigen::Matrix<double, R, C> matrix()
	{
		Eigen::Matrix<double, R, C> m;
		for (int i = 0; i < R; ++i)
			for (int j = 0; j < C; ++j) m(i, j) = uniform(-1, 1);
		return m;
	}
	/// A plane A X + B Y + C Z + D = 0 not through the optical centre.
	Eigen::Vector4d plane() { return {uniform(-1, 1), uniform(-1, 1), uniform(-1, 1), -uniform(0.5, 3.0)}; }

   private:
	std::mt19937 gen_;
};

}  // namespace tfservo::control::test
