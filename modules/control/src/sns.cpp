#include "tfservo/control/sns.h"

#include <algorithm>
#include <cmath>

namespace tfservo::control
{
double brakingSpeed(double d, double A, double T)
{
	if (!(d > 0.0)) return 0.0;
	// The stopping distance D(v) = T sum_{j=0}^{n-1} (v - j A T) for
	// v in ((n-1) A T, n A T] reaches A T^2 n (n + 1) / 2 at v = n A T.
	const double x = d / (A * T * T);
	// Beyond any count of periods (A T^2 underflows, or d is vast): the
	// continuous limit, infinite for an infinite d.
	if (!std::isfinite(x)) return std::sqrt(2.0 * A) * std::sqrt(d);
	// n: the least integer >= 1 with n (n + 1) / 2 >= x, from the quadratic's
	// root. sqrt is correctly rounded, so the ceiling is off by one at most:
	// one step each way mends it, where counting up in steps of 1.0 stalls
	// once n + 1.0 == n (past 2^53).
	// (8 x overflows past 2e307: there sqrt(8 x) is the root to the last bit.)
	const double root = x < 1e300 ? std::sqrt(1.0 + 8.0 * x) : std::sqrt(8.0) * std::sqrt(x);
	double n = std::max(1.0, std::ceil(0.5 * (root - 1.0)));
	if (0.5 * n * (n + 1.0) < x) n += 1.0;
	if (n > 1.0 && 0.5 * n * (n - 1.0) >= x) n -= 1.0;
	if (n == 1.0) return d / T;	 // A T^2 >= d: the limit within one period
	if (n > 1e150) return d / (T * n) + 0.5 * A * T * (n - 1.0);  // n (n - 1) would overflow
	return (d / T + 0.5 * A * T * n * (n - 1.0)) / n;
}

template <int N>
VelocityBoxTpl<N> velocityBox(
	const JointLimitsTpl<N>& lim, const JointVector<N>& q, const JointVector<N>& qdot_prev,
	const JointVector<N>& dq_max, const SnsParamsTpl<N>& p, double T)
{
	VelocityBoxTpl<N> box;
	for (int i = 0; i < N; ++i)
	{
		const double keep = p.margin * (lim.q_max[i] - lim.q_min[i]);
		const double A = p.ddq_max[i];
		const double lo = std::max(-brakingSpeed(q[i] - lim.q_min[i] - keep, A, T), -dq_max[i]);
		const double hi = std::min(brakingSpeed(lim.q_max[i] - keep - q[i], A, T), dq_max[i]);
		// [lo, hi] holds 0; the acceleration bound may not (and, after a
		// command outside the last box, may miss [lo, hi]: then the speed of
		// [lo, hi] nearest to it).
		box.lo[i] = std::clamp(qdot_prev[i] - A * T, lo, hi);
		box.hi[i] = std::clamp(qdot_prev[i] + A * T, lo, hi);
	}
	return box;
}

template <int N>
bool SnsSolverTpl<N>::factor(std::uint8_t free)
{
	free_ = free;
	// Fewer free joints than rows: A W has lost rank, no QR needed to see it.
	if (__builtin_popcount(free) < A_->rows()) return false;
	AW_ = *A_;
	for (int j = 0; j < N; ++j)
		if (!(free & (1u << j))) AW_.col(j).setZero();
	// (A W)^T = Q [R; 0], so that (A W)# = Q_r R^-T (accurate to cond(A W)
	// eps, where the normal equations would square it).
	qr_.compute(AW_.transpose());
	const int r = static_cast<int>(AW_.rows());
	const auto& QR = qr_.matrixQR();
	double r_norm2 = 0.0;
	for (int j = 0; j < r; ++j)
	{
		if (QR(j, j) == 0.0) return false;
		for (int i = 0; i <= j; ++i) r_norm2 += QR(i, j) * QR(i, j);
	}
	// R^-1 by back substitution (upper triangular too): Eigen's general
	// triangular solver costs more than the whole product at r <= 6.
	Rinv_.setZero(r, r);
	for (int j = 0; j < r; ++j)
	{
		Rinv_(j, j) = 1.0 / QR(j, j);
		for (int i = j - 1; i >= 0; --i)
		{
			double sum = 0.0;
			for (int k = i + 1; k <= j; ++k) sum += QR(i, k) * Rinv_(k, j);
			Rinv_(i, j) = -sum / QR(i, i);
		}
	}
	// |R|_F |R^-1|_F bounds cond(A W) from above: the controller's rule.
	return std::sqrt(r_norm2) * Rinv_.norm() * rank_threshold_ < 0.5;  // NaN too
}

template <int N>
void SnsSolverTpl<N>::saveFactors()
{
	saved_AW_ = AW_;
	saved_qr_ = qr_;
	saved_Rinv_ = Rinv_;
}

template <int N>
void SnsSolverTpl<N>::restoreFactors(std::uint8_t free)
{
	free_ = free;
	AW_ = saved_AW_;
	qr_ = saved_qr_;
	Rinv_ = saved_Rinv_;
}

template <int N>
JointVector<N> SnsSolverTpl<N>::solveFree(const RowVector& v) const
{
	// Q [R^-T v; 0].
	Vector z = Vector::Zero();
	z.head(v.size()).noalias() = Rinv_.transpose() * v;
	return qr_.householderQ() * z;
}

template <int N>
JointVector<N> SnsSolverTpl<N>::taskSolution(double s) const
{
	const RowVector rhs = s * (*y_) - (*A_) * qN_;
	return qN_ + solveFree(rhs);
}

template <int N>
JointVector<N> SnsSolverTpl<N>::nullMotion(const Vector& qdot_2) const
{
	// W qdot_2 - (A W)# (A W) W qdot_2.
	Vector w = qdot_2;
	for (int j = 0; j < N; ++j)
		if (!(free_ & (1u << j))) w[j] = 0.0;
	const RowVector Aw = AW_ * w;
	return w - solveFree(Aw);
}

namespace
{
struct Scaling
{
	double s = 0.0;	 ///< the largest feasible scale in [0, 1], 0 if none
	int joint = -1;	 ///< the most critical joint
};

/// Algorithm 2 of the paper, for qdot(s) = s a + b over the free joints:
/// each free joint allows s in [lower_i, upper_i]; the scale is the
/// largest s <= 1 in their intersection; the most critical joint is the
/// violated one (at s = 1) that allows the smallest upper_i.
template <int N>
Scaling scalingFactor(const JointVector<N>& a, const JointVector<N>& b, std::uint8_t free, const VelocityBoxTpl<N>& box)
{
	constexpr double inf = std::numeric_limits<double>::infinity();
	double smin = -inf, smax = inf, critical = inf;
	Scaling r;
	for (int i = 0; i < N; ++i)
	{
		if (!(free & (1u << i))) continue;
		double lower, upper;
		if (a[i] > 0)
		{
			lower = (box.lo[i] - b[i]) / a[i];
			upper = (box.hi[i] - b[i]) / a[i];
		}
		else if (a[i] < 0)
		{
			lower = (box.hi[i] - b[i]) / a[i];
			upper = (box.lo[i] - b[i]) / a[i];
		}
		else if (b[i] >= box.lo[i] && b[i] <= box.hi[i])
			continue;  // any scale
		else
		{
			lower = inf;
			upper = -inf;
		}
		smin = std::max(smin, lower);
		smax = std::min(smax, upper);
		const double qi = a[i] + b[i];
		const bool violated = qi > box.hi[i] || qi < box.lo[i];
		if (violated && upper < critical)
		{
			critical = upper;
			r.joint = i;
		}
		else if (violated && r.joint < 0)
			r.joint = i;
	}
	if (smin <= smax && smax > 0.0 && smin <= 1.0) r.s = std::min(smax, 1.0);
	return r;
}

template <int N>
JointVector<N> clampInto(const JointVector<N>& v, const VelocityBoxTpl<N>& box)
{
	return v.cwiseMax(box.lo).cwiseMin(box.hi);
}
}  // namespace

template <int N>
const SnsResultTpl<N>& SnsSolverTpl<N>::solve(
	const RowMatrix& A, const RowVector& y, const Vector& qdot_2, const Box& box)
{
	A_ = &A;
	y_ = &y;
	result_ = Result{};
	qN_.setZero();
	constexpr std::uint8_t all = (1u << N) - 1;
	std::uint8_t free = all;
	auto infeasible = [&](const Vector& best_effort) -> const Result& {
		result_.qdot = clampInto(best_effort, box);
		result_.task_scale = result_.secondary_scale = 0.0;
		result_.saturated = static_cast<std::uint8_t>(~free & all);
		result_.feasible = false;
		return result_;
	};
	if (!factor(free)) return infeasible(Vector::Zero());  // A rank deficient: no task
	// The joint `sc` names, at the bound `qdot` passes, leaves the free set;
	// false when none is named (no violated free joint: rounding only) or
	// the joints left cannot keep the task.
	auto saturate = [&](const Scaling& sc, const Vector& qdot) {
		if (sc.joint < 0) return false;
		qN_[sc.joint] = qdot[sc.joint] > box.hi[sc.joint] ? box.hi[sc.joint] : box.lo[sc.joint];
		free &= static_cast<std::uint8_t>(~(1u << sc.joint));
		return factor(free);
	};

	const bool secondary = qdot_2.squaredNorm() > 0.0;
	Vector q = taskSolution(1.0);
	const Vector unconstrained = secondary ? Vector(q + nullMotion(qdot_2)) : q;
	if (box.contains(unconstrained))
	{
		result_.qdot = unconstrained;
		return result_;
	}

	// Algorithm 1: the task, scale s.
	double s = 1.0, best_s = 0.0;
	std::uint8_t best_free = all;
	Vector best_qN = Vector::Zero(), best_q = Vector::Zero();
	while (!box.contains(q))
	{
		const Vector a = solveFree(y);
		const Vector b = q - a;
		const Scaling sc = scalingFactor(a, b, free, box);
		if (sc.s > best_s)
		{
			best_s = sc.s;
			best_free = free;
			best_qN = qN_;
			best_q = sc.s * a + b;
			saveFactors();
		}
		// Each pass that goes on saturates one of the free joints (the only
		// ones scalingFactor names), so there are at most N passes; the same
		// below.
		if (!saturate(sc, q))
		{
			// No joint left to keep the task exact: the best set, scaled.
			if (!(best_s > 0.0)) return infeasible(unconstrained);
			free = best_free;
			qN_ = best_qN;
			restoreFactors(free);
			s = best_s;
			q = best_q;
			break;
		}
		q = taskSolution(1.0);
	}

	// The secondary motion, at lower priority: scale s2, the task kept at s.
	double s2 = 1.0;
	if (secondary)
	{
		s2 = 0.0;
		std::uint8_t best2_free = free;
		Vector best2_q = q;
		for (;;)
		{
			const Vector a = nullMotion(qdot_2);
			const Vector b = taskSolution(s);
			const Vector candidate = a + b;
			if (box.contains(candidate))
			{
				s2 = 1.0;
				q = candidate;
				break;
			}
			const Scaling sc = scalingFactor(a, b, free, box);
			if (sc.s > s2)
			{
				s2 = sc.s;
				best2_free = free;
				best2_q = sc.s * a + b;
			}
			if (!saturate(sc, candidate))
			{
				free = best2_free;
				q = best2_q;
				break;
			}
		}
	}
	// Rounding only: every candidate above is within the box but for ulps.
	result_.qdot = clampInto(q, box);
	result_.task_scale = s;
	result_.secondary_scale = s2;
	result_.saturated = static_cast<std::uint8_t>(~free & all);
	return result_;
}

// The gantry's 6 joints and a 7-joint arm (TaskFunctionControllerTpl).
template VelocityBoxTpl<6> velocityBox(
	const JointLimitsTpl<6>&, const JointVector<6>&, const JointVector<6>&, const JointVector<6>&,
	const SnsParamsTpl<6>&, double);
template VelocityBoxTpl<7> velocityBox(
	const JointLimitsTpl<7>&, const JointVector<7>&, const JointVector<7>&, const JointVector<7>&,
	const SnsParamsTpl<7>&, double);
template class SnsSolverTpl<6>;
template class SnsSolverTpl<7>;

}  // namespace tfservo::control
