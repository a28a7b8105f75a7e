#pragma once
/// Joint-space vocabulary of a robot with N joints for the controller
/// (JointVector<N>, JointLimitsTpl<N>), and of a robot whose N is known at
/// run time only (JointVectorX: up to kMaxJoints, never on the heap), as
/// records and files hold it; which joint is prismatic and which revolute
/// (JointUnits). SI everywhere; mm/deg only through the display helpers
/// below, at the edges (INI files, tables, plots). A robot's own constants
/// (the gantry's joints and limits) are modules/robot's.

#include <Eigen/Core>

#include <cmath>
#include <cstdint>

namespace tfservo
{
/// The most joints a robot may have: the controller is built for 6 and 7.
inline constexpr int kMaxJoints = 7;
using Vector6d = Eigen::Matrix<double, 6, 1>;
using Matrix6d = Eigen::Matrix<double, 6, 6>;
/// The capacity of a joint vector: N, or kMaxJoints for N = Eigen::Dynamic.
/// A class, not a ?: on Eigen::Dynamic, whose internal linkage would give
/// every function template over JointVector<N> internal linkage too.
template <int N>
struct JointCapacity
{
	static constexpr int value = N;
};
template <>
struct JointCapacity<Eigen::Dynamic>
{
	static constexpr int value = kMaxJoints;
};
/// Joint-space vectors and matrices of a robot with N joints; N =
/// Eigen::Dynamic sizes them at run time within kMaxJoints, without heap.
template <int N>
using JointVector = Eigen::Matrix<double, N, 1, 0, JointCapacity<N>::value, 1>;
template <int N>
using JointMatrix = Eigen::Matrix<double, N, N>;
using JointVectorX = JointVector<Eigen::Dynamic>;

/// Which joints are prismatic (m) and which revolute (rad): what a joint's
/// numbers mean at the edges (m or deg in the INI files, mm or deg in
/// tables).
struct JointUnits
{
	int joints = 0;
	std::uint8_t prismatic_mask = 0;  ///< bit i: joint i is prismatic

	bool isPrismatic(int joint) const { return (prismatic_mask >> joint) & 1u; }
	/// The paper's table units: mm for a prismatic joint, degrees for a revolute one.
	double toDisplay(int joint, double si) const { return isPrismatic(joint) ? si * 1e3 : si * (180.0 / M_PI); }
	const char* displayName(int joint) const { return isPrismatic(joint) ? "mm" : "deg"; }
	template <class Vector>
	JointVectorX toDisplay(const Vector& q) const
	{
		JointVectorX d(q.size());
		for (int i = 0; i < q.size(); ++i) d[i] = toDisplay(i, q[i]);
		return d;
	}
	bool operator==(const JointUnits& o) const { return joints == o.joints && prismatic_mask == o.prismatic_mask; }
	bool operator!=(const JointUnits& o) const { return !(*this == o); }
};
/// Joint limits [q_min, q_max] of each axis (SI), for N joints (N =
/// Eigen::Dynamic: sized at run time, JointLimitsX).
template <int N>
struct JointLimitsTpl
{
	using Vector = JointVector<N>;
	Vector q_min = Vector::Zero(N == Eigen::Dynamic ? 0 : N);
	Vector q_max = Vector::Zero(N == Eigen::Dynamic ? 0 : N);

	JointLimitsTpl() = default;
	/// The same limits with another compile-time size (the sizes must agree).
	template <int M>
	JointLimitsTpl(const JointLimitsTpl<M>& other) : q_min(other.q_min), q_max(other.q_max)
	{}

	int joints() const { return static_cast<int>(q_min.size()); }

	/// q_end of eq. (7): the middle of each axis range.
	Vector middle() const { return 0.5 * (q_max + q_min); }
	Vector range() const { return q_max - q_min; }

	bool contains(const Vector& q) const
	{
		return (q.array() >= q_min.array()).all() && (q.array() <= q_max.array()).all();
	}

	/// Activation thresholds of eq. (15), 0 < rho < 1/2:
	/// q~_min = q_min + rho (q_max - q_min), q~_max = q_max - rho (q_max - q_min).
	Vector activationMin(double rho) const { return q_min + rho * range(); }
	Vector activationMax(double rho) const { return q_max - rho * range(); }

	/// The figures' normalized position (q - q_end) / (q_max - q_end), in [-1, 1].
	Vector normalized(const Vector& q) const { return ((q - middle()).array() / (q_max - middle()).array()).matrix(); }

	/// Distance to the nearest limit over the range, per axis (0 at a limit,
	/// 0.5 in the middle).
	Vector margin(const Vector& q) const
	{
		return ((q - q_min).cwiseMin(q_max - q).array() / range().array()).matrix();
	}
};
using JointLimitsX = JointLimitsTpl<Eigen::Dynamic>;

/// The joint vectors of a robot with the limits' N joints, in a parameter
/// list where N is deduced from the limits alone (so that Eigen expressions
/// convert).
template <int N>
using JointsOf = typename JointLimitsTpl<N>::Vector;

}  // namespace tfservo
