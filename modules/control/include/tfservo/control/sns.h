#pragma once
/// Hard joint limits by Saturation in the Null Space (SNS): Flacco, De Luca,
/// Khatib, "Control of Redundant Robots Under Hard Joint Constraints:
/// Saturation in the Null Space", IEEE T-RO 31(3), 2015.
///
/// Bounds. Each frame the joint position, velocity and acceleration bounds
/// become one box on the joint velocity of the coming frame period T
/// (T-RO section III.A, with the braking distance made exact for a
/// zero-order hold, velocityBox()).
///
/// Task. A r x N matrix A (N joints) of full row rank and a task velocity y: the joint
/// velocity must satisfy A qdot = s y with the task scale s in (0, 1] as
/// large as possible (1: the task exact). Algorithm 1 of the paper: start
/// with every joint free; while the solution
///   qdot = qdot_N + (A W)# (s y - A qdot_N)                     (T-RO eq. 11)
/// (W: diagonal, 1 for a free joint; qdot_N: the saturated joints' values,
/// 0 for the free ones) leaves the box, compute the largest scale that the
/// free joints allow for qdot(s) = s a + b, a = (A W)# y, b = qdot - a
/// (Algorithm 2), remember the set with the largest scale so far, saturate
/// the most critical joint (the one that limits that scale) at the bound it
/// exceeds and go on; when A W loses rank no joint is left to keep the task
/// exact: the remembered set with its scale is the answer.
///
/// Secondary motion. A joint velocity qdot_2 of lower priority (the paper's
/// treatment of a further task, here with Jacobian I): after the task, the
/// same iteration adds s_2 N qdot_2, N = W - (A W)# A W the projector onto
/// the motions of the free joints that leave A qdot unchanged, with its own
/// scale s_2 in [0, 1] and its own saturations, while the task keeps its
/// scale s; s_2 = 0 is the task's solution, so the result is always within
/// the box when the task's is.
///
/// The unconstrained solution A# y + (I - A# A) qdot_2 is returned unchanged
/// (s = s_2 = 1) whenever it is within the box. When no scale > 0 is
/// feasible, SNS has no answer: the box excludes qdot = 0 (through the
/// acceleration bound), or the task needs an axis to move past a bound it
/// sits at and no free joint can make up for it (a task of rank 6, e.g. a
/// tag's 4 corners, with an axis on its position bound). qdot is then the
/// unconstrained solution clamped into the box (every bound kept, the task
/// direction not), with s = 0 and feasible = false: a halt would keep the
/// robot where the task can never progress. No heap allocation.

#include <tfservo/control/default_joints.h>
#include <tfservo/core/enum_names.h>
#include <tfservo/core/joints.h>

#include <Eigen/QR>

#include <cstdint>

namespace tfservo::control
{
/// How the joint limits are enforced.
enum class LimitMode
{
	Soft,  ///< only through the secondary task (the paper)
	Sns,  ///< hard bounds on position, velocity and acceleration (SNS)
	MoveitServo	 ///< MoveIt Servo's singularity scaling and joint halting (moveit_servo.h)
};
constexpr EnumTable<LimitMode, 3> enumNames(LimitMode)
{
	return {{{LimitMode::Soft, "soft"}, {LimitMode::Sns, "sns"}, {LimitMode::MoveitServo, "moveit_servo"}}};
}
using tfservo::toString;

/// The default joint acceleration bound: 1 m/s^2 on a prismatic joint, pi
/// rad/s^2 on a revolute one; `units` say which is which (by default those
/// of defaultJointUnits: of 6 joints for N = Eigen::Dynamic).
template <int N>
JointVector<N> defaultAccelerationBound(
	const JointUnits& units = defaultJointUnits(N == Eigen::Dynamic ? kDefaultJoints : N))
{
	JointVector<N> a = JointVector<N>::Zero(units.joints);
	for (int i = 0; i < units.joints; ++i) a[i] = units.isPrismatic(i) ? 1.0 : M_PI;
	return a;
}

template <int N>
struct SnsParamsTpl
{
	/// Joint acceleration bound (m/s^2, rad/s^2): the velocity changes by at
	/// most ddq_max T per frame, and an axis must be able to brake before its
	/// limit.
	JointVector<N> ddq_max = defaultAccelerationBound<N>();
	/// Kept free at both ends of each axis, as a fraction of its range, so
	/// that an axis riding its bound stays strictly inside its hard stops.
	double margin = 1e-6;
};
using SnsParams = SnsParamsTpl<kDefaultJoints>;
using SnsParamsX = SnsParamsTpl<Eigen::Dynamic>;

/// lo <= qdot <= hi.
template <int N>
struct VelocityBoxTpl
{
	using Vector = JointVector<N>;
	Vector lo = Vector::Constant(-std::numeric_limits<double>::infinity());
	Vector hi = Vector::Constant(std::numeric_limits<double>::infinity());

	bool contains(const Vector& qdot, double tolerance = 0.0) const
	{
		return ((qdot - lo).array() >= -tolerance).all() && ((hi - qdot).array() >= -tolerance).all();
	}
};
using VelocityBox = VelocityBoxTpl<kDefaultJoints>;

/// The largest speed v >= 0 from which an axis at distance d >= 0 from its
/// limit can stop before it, commanding a velocity held over each period T
/// and changing it by at most A T per period: the stopping distance of the
/// sequence v, v - A T, v - 2 A T, ... (positive terms), T times their sum,
/// is piecewise linear in v and is inverted exactly. It is at most d / T
/// (the limit reached within one period) and tends to sqrt(2 A d) for
/// A T^2 << d. Unlike sqrt(2 A d), it is recursively feasible: from
/// v <= V(d), v - A T <= V(d - v T) next period.
double brakingSpeed(double d, double A, double T);

/// The box of the coming period: with the limits shrunk by `margin` of each
/// range, d_max = q_max - q, d_min = q - q_min,
///   lo = max(-V(d_min), -dq_max, qdot_prev - ddq_max T)
///   hi = min( V(d_max),  dq_max, qdot_prev + ddq_max T)
/// V = brakingSpeed. The acceleration bound is relaxed on an axis where it
/// contradicts the others (only after a command that did not respect the
/// previous box): the position limits come first.
template <int N>
VelocityBoxTpl<N> velocityBox(
	const JointLimitsTpl<N>& lim, const JointVector<N>& q, const JointVector<N>& qdot_prev,
	const JointVector<N>& dq_max, const SnsParamsTpl<N>& p, double T);

template <int N>
struct SnsResultTpl
{
	JointVector<N> qdot = JointVector<N>::Zero();
	double task_scale = 1.0;  ///< s
	double secondary_scale = 1.0;  ///< s_2
	std::uint8_t saturated = 0;	 ///< bit i: joint i at a bound (not free)
	bool feasible = true;  ///< qdot is within the box with s > 0
};
using SnsResult = SnsResultTpl<kDefaultJoints>;

/// SNS for a robot with N <= 8 joints (the saturation set is a byte).
template <int N>
class SnsSolverTpl
{
	static_assert(N >= 1 && N <= 8, "a saturation set is one bit per joint in a byte");

   public:
	using Vector = JointVector<N>;
	using Box = VelocityBoxTpl<N>;
	using Result = SnsResultTpl<N>;
	/// Row-space matrices of the task: r x N, r <= N.
	using RowMatrix = Eigen::Matrix<double, Eigen::Dynamic, N, 0, N, N>;
	using RowVector = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, N, 1>;

	/// `rank_threshold`: A W counts as rank deficient when an upper bound on
	/// its condition number, |R|_F |R^-1|_F of its QR factors, reaches
	/// 1 / (2 rank_threshold) (the controller's rule for H).
	explicit SnsSolverTpl(double rank_threshold = 1e-6) : rank_threshold_(rank_threshold) {}

	/// A: r x N of full row rank, y: r; qdot_2: the secondary motion (zero
	/// for none).
	const Result& solve(const RowMatrix& A, const RowVector& y, const Vector& qdot_2, const Box& box);

	const Result& result() const { return result_; }

   private:
	/// (A W)# for the free set: false when A W has lost rank.
	bool factor(std::uint8_t free);
	/// The factors of the best saturation set so far, kept so that going
	/// back to it costs no factorization.
	void saveFactors();
	void restoreFactors(std::uint8_t free);
	/// (A W)# v.
	Vector solveFree(const RowVector& v) const;
	/// The task at scale s with the current saturations: qN + (AW)#(s y - A qN).
	Vector taskSolution(double s) const;
	/// The secondary motion N qdot_2 of the current free set.
	Vector nullMotion(const Vector& qdot_2) const;

	using Gram = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, N, N>;
	using Factors = Eigen::HouseholderQR<Eigen::Matrix<double, N, Eigen::Dynamic, 0, N, N>>;

	double rank_threshold_;
	Result result_;
	// The current problem and saturation set: A W, the QR factors of its
	// transpose (R^-1 explicit), the saturated joints' values qN_.
	const RowMatrix* A_ = nullptr;
	const RowVector* y_ = nullptr;
	std::uint8_t free_ = 0;
	RowMatrix AW_;
	Factors qr_;
	Gram Rinv_;
	Vector qN_ = Vector::Zero();
	RowMatrix saved_AW_;
	Factors saved_qr_;
	Gram saved_Rinv_;
};
using SnsSolver = SnsSolverTpl<kDefaultJoints>;

}  // namespace tfservo::control
