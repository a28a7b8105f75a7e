#pragma once
/// Reproducible random joint positions inside the joint limits.

#include <tfservo/core/joints.h>

#include <cmath>
#include <random>

namespace tfservo::test
{
inline Vector6d randomJoints(const JointLimitsTpl<6>& limits, std::mt19937& rng)
{
	Vector6d q;
	for (int i = 0; i < q.size(); ++i)
		q[i] = std::uniform_real_distribution<double>(limits.q_min[i], limits.q_max[i])(rng);
	return q;
}

/// Uniform inside [lower_i, upper_i] per joint, an infinite bound (a
/// continuous joint's) read as -pi or pi.
template <class Derived>
typename Derived::PlainObject randomWithin(
	const Eigen::MatrixBase<Derived>& lower, const Eigen::MatrixBase<Derived>& upper, std::mt19937& rng)
{
	typename Derived::PlainObject q(lower.size());
	for (Eigen::Index i = 0; i < lower.size(); ++i)
	{
		const double lo = std::isfinite(lower[i]) ? lower[i] : -M_PI;
		const double hi = std::isfinite(upper[i]) ? upper[i] : M_PI;
		q[i] = std::uniform_real_distribution<double>(lo, hi)(rng);
	}
	return q;
}
}  // namespace tfservo::test
