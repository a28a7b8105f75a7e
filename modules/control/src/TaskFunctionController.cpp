#include "tfservo/control/TaskFunctionController.h"

#include <cmath>
#include <cstdio>
#include <stdexcept>

namespace tfservo::control
{
template <int N>
double ControllerParamsTpl<N>::gainFor(const JointVector<N>& primary) const
{
	if (gain == GainMode::Constant) return lambda;
	const double a = lambda_at_zero - lambda_at_infinity;
	if (a == 0.0) return lambda_at_infinity;
	const double b = lambda_slope_at_zero / a;
	return a * std::exp(-b * primary.template lpNorm<Eigen::Infinity>()) + lambda_at_infinity;
}

std::string strategyName(const ControllerParamsCommon& p)
{
	std::string s = toString(p.secondary.joint);
	if (p.secondary.joint == JointCost::Marey && p.marey.variant != MareyVariant::Continuous)
		s += std::string(" (") + toString(p.marey.variant) + ")";
	if (p.projection == Projection::Large) s += " + large";
	if (p.limits == LimitMode::Sns) s += " + sns";
	if (p.limits == LimitMode::MoveitServo) s += " + moveit_servo";
	return s;
}

namespace
{
/// A parameter's range: lo < v (or <=) and v < hi (or <=), v finite.
struct Interval
{
	double lo, hi;
	bool lo_open, hi_open;

	static Interval positive() { return {0.0, INFINITY, true, true}; }
	static Interval nonNegative() { return {0.0, INFINITY, false, true}; }

	bool contains(double v) const
	{
		return std::isfinite(v) && (lo_open ? v > lo : v >= lo) && (hi_open ? v < hi : v <= hi);
	}
};

std::string shortNumber(double v)
{
	char text[32];
	std::snprintf(text, sizeof text, "%.9g", v);
	return text;
}

void require(const std::string& name, double value, const Interval& range)
{
	if (range.contains(value)) return;
	const std::string hi = std::isinf(range.hi) ? "inf" : shortNumber(range.hi);
	throw std::invalid_argument(
		"controller parameter " + name + " = " + shortNumber(value) + ", expected a finite value in " +
		(range.lo_open ? "(" : "[") + shortNumber(range.lo) + ", " + hi + (range.hi_open ? ")" : "]"));
}

template <int N>
void requireEach(const std::string& name, const JointVector<N>& values, const Interval& range)
{
	for (int i = 0; i < N; ++i) require(name + "[" + std::to_string(i) + "]", values[i], range);
}
}  // namespace

template <int N>
void validateController(
	const ControllerParamsTpl<N>& p, const JointLimitsTpl<N>& limits, const KalmanParams& kalman,
	const MotionBoundsTpl<N>& bounds)
{
	require("lambda", p.lambda, Interval::positive());
	require("lambda_at_infinity", p.lambda_at_infinity, Interval::positive());
	require("lambda_at_zero", p.lambda_at_zero, {p.lambda_at_infinity, INFINITY, false, true});
	require("lambda_slope_at_zero", p.lambda_slope_at_zero, Interval::positive());
	require("depth_m", p.depth_m, Interval::positive());
	require("rank_threshold", p.rank_threshold, {0.0, 1.0, true, true});
	require("beta", p.secondary.beta, Interval::nonNegative());
	require("alpha", p.secondary.alpha, Interval::positive());
	require("rho", p.secondary.rho, {0.0, 0.5, true, true});
	require("singularity_K", p.secondary.singularity_K, Interval::nonNegative());
	require("singularity_epsilon", p.secondary.singularity_epsilon, Interval::positive());
	require("large_e0", p.large.e0, Interval::nonNegative());
	require("large_e1", p.large.e1, {p.large.e0, INFINITY, true, true});
	require("marey_rho", p.marey.rho, {0.0, 0.5, true, true});
	require("marey_rho1", p.marey.rho1, {0.0, 1.0, true, false});
	require("marey_lambda_tune", p.marey.lambda_tune, {0.0, 1.0, false, false});
	requireEach<N>("sns_ddq_max", p.sns.ddq_max, Interval::positive());
	require("sns_margin", p.sns.margin, {0.0, 0.5, false, true});
	require("moveit_lower_singularity_threshold", p.moveit.lower_singularity_threshold, Interval::positive());
	require(
		"moveit_hard_stop_singularity_threshold", p.moveit.hard_stop_singularity_threshold,
		{p.moveit.lower_singularity_threshold, INFINITY, true, true});
	require(
		"moveit_leaving_singularity_threshold_multiplier", p.moveit.leaving_singularity_threshold_multiplier,
		Interval::positive());
	requireEach<N>("moveit_joint_limit_margins", p.moveit_joint_limit_margins, Interval::nonNegative());
	if (p.limits == LimitMode::Sns && (p.projection != Projection::Classic || p.secondary.joint == JointCost::Marey))
		throw std::invalid_argument(
			"controller parameter limits = sns needs projection = classic and a secondary cost other than marey");
	require("markov_time_s", kalman.markov_time_s, Interval::positive());
	require("process_noise", kalman.process_noise, Interval::nonNegative());
	require("measurement_noise", kalman.measurement_noise, Interval::positive());
	require("initial_acceleration_std", kalman.initial_acceleration_std, Interval::nonNegative());
	requireEach<N>("q_min", limits.q_min, {-INFINITY, INFINITY, true, true});
	requireEach<N>("q_max", limits.q_max, {-INFINITY, INFINITY, true, true});
	for (int i = 0; i < N; ++i)
		require(
			"q_max[" + std::to_string(i) + "] - q_min[" + std::to_string(i) + "]", limits.q_max[i] - limits.q_min[i],
			Interval::positive());
	// An infinite rate limit is no limit, except for SNS, which brakes with it.
	for (int i = 0; i < N; ++i)
		if (p.limits == LimitMode::Sns || !std::isinf(bounds.dq_max[i]) || bounds.dq_max[i] < 0)
			require("dq_max[" + std::to_string(i) + "]", bounds.dq_max[i], Interval::positive());
	require("period_s", bounds.period_s, Interval::positive());
}

template <int N>
TaskFunctionControllerTpl<N>::TaskFunctionControllerTpl(
	const Params& params, const Limits& limits, const KalmanParams& kalman, const Bounds& bounds)
	: p_(params),
	  limits_(limits),
	  bounds_(bounds),
	  secondary_(params.secondary, limits),
	  projector_(params.projection, params.large),
	  sns_(params.rank_threshold),
	  kalman_(kalman)
{
	validateController(params, limits, kalman, bounds);
	reset(limits.middle(), 0.0);
}

template <int N>
void TaskFunctionControllerTpl<N>::reset(const Vector& q0, double t0)
{
	secondary_.reset(q0, t0);
	kalman_.reset();
	has_previous_ = false;
	qdot_prev_.setZero();
	condition_prev_ = std::numeric_limits<double>::quiet_NaN();
	r_ = Report{};
}

template <int N>
void TaskFunctionControllerTpl<N>::interaction(const Task& task, TaskMatrix& L) const
{
	L.resize(task.rows(), 6);
	const bool use_true = p_.depth_source == DepthSource::True;
	// A line at the configured depth: the fronto-parallel plane Z = depth_m.
	const Eigen::Vector4d config_plane(0, 0, 1, -p_.depth_m);
	for (int i = 0; i < task.size(); ++i)
	{
		const Feature& f = task[i];
		auto at = [&](const Eigen::Vector2d& s, bool desired) {
			if (f.kind == FeatureKind::Point)
				return pointInteraction(s[0], s[1], use_true ? (desired ? f.Z_star : f.Z) : p_.depth_m);
			return lineInteraction(s[0], s[1], use_true ? (desired ? f.plane_star : f.plane) : config_plane);
		};
		switch (p_.interaction)
		{
			case InteractionMode::Desired: L.middleRows<2>(2 * i) = at(f.s_star, true); break;
			case InteractionMode::Current: L.middleRows<2>(2 * i) = at(f.s, false); break;
			case InteractionMode::Mean: L.middleRows<2>(2 * i) = 0.5 * (at(f.s, false) + at(f.s_star, true)); break;
		}
	}
}

namespace
{
/// The usual case without an SVD. Householder QR of the N x M matrix
/// H^T = Q [R; 0] (M <= N) (R upper triangular, M x M), so that H = R^T Q_M^T. When
/// |R|_F |R^-1|_F, an upper bound on the condition number s_max / s_min of
/// H (= that of R), stays below 1 / (2 rank_threshold), every singular
/// value exceeds rank_threshold s_max with a margin: the rank is M, Q's
/// columns are an orthogonal basis whose first M span the row space of H,
/// and H+ = Q_M R^-T. Returns false (nothing decided) otherwise, including
/// for non-finite input.
template <int M, int N>
bool fullRowRank(
	const TaskJacobian<N>& H, double rank_threshold, JointMatrix<N>& Q,
	Eigen::Matrix<double, N, Eigen::Dynamic, 0, N, kMaxRows>& Hpinv)
{
	static_assert(M <= N);
	Eigen::Matrix<double, N, M> A = H.transpose();
	Eigen::Matrix<double, N, M> v;	// Householder vectors, v(j, j) = 1
	Eigen::Matrix<double, M, 1> tau;
	for (int j = 0; j < M; ++j)
	{
		// LAPACK's dlarfg: (I - tau v v^T) A(j:N, j) = (beta, 0, ...).
		const double x0 = A(j, j);
		double tail2 = 0;
		for (int i = j + 1; i < N; ++i) tail2 += A(i, j) * A(i, j);
		v.col(j).setZero();
		v(j, j) = 1;
		if (tail2 == 0)
		{
			tau[j] = 0;
			continue;
		}
		const double beta = -std::copysign(std::sqrt(x0 * x0 + tail2), x0);
		tau[j] = (beta - x0) / beta;
		const double scale = 1.0 / (x0 - beta);
		for (int i = j + 1; i < N; ++i) v(i, j) = A(i, j) * scale;
		A(j, j) = beta;
		for (int k = j + 1; k < M; ++k)
		{
			double d = 0;
			for (int i = j; i < N; ++i) d += v(i, j) * A(i, k);
			d *= tau[j];
			for (int i = j; i < N; ++i) A(i, k) -= d * v(i, j);
		}
	}
	const Eigen::Matrix<double, M, M> R = A.template topRows<M>().template triangularView<Eigen::Upper>();
	for (int j = 0; j < M; ++j)
		if (R(j, j) == 0.0) return false;
	const Eigen::Matrix<double, M, M> Rinv =
		R.template triangularView<Eigen::Upper>().solve(Eigen::Matrix<double, M, M>::Identity());
	const double cond_bound = R.norm() * Rinv.norm();
	if (!(cond_bound * rank_threshold < 0.5)) return false;	 // NaN too

	// Q = (I - tau_0 v_0 v_0^T) ... (I - tau_{M-1} v_{M-1} v_{M-1}^T).
	Q.setIdentity();
	for (int j = M - 1; j >= 0; --j)
		for (int k = j; k < N; ++k)
		{
			double d = 0;
			for (int i = j; i < N; ++i) d += v(i, j) * Q(i, k);
			d *= tau[j];
			for (int i = j; i < N; ++i) Q(i, k) -= d * v(i, j);
		}
	Hpinv.resize(N, M);
	Hpinv.noalias() = Q.template leftCols<M>() * Rinv.transpose();
	return true;
}
}  // namespace

template <int N>
const char* TaskFunctionControllerTpl<N>::invalidInput(const Task& task, const Robot& robot, double t) const
{
	// The usual case in one vectorized sum, then no branch per value: 0 x is
	// 0 for a finite x and NaN otherwise. Anything else is named below.
	const bool use_true = p_.depth_source == DepthSource::True;
	double poison = 0.0 * t + 0.0 * robot.det_J + (0.0 * robot.q.array()).sum() + (0.0 * robot.qdot.array()).sum() +
					(0.0 * robot.J.array()).sum() + (0.0 * robot.ddet_dq.array()).sum();
	bool depths_valid = true;
	for (int i = 0; i < task.size(); ++i)
	{
		const Feature& f = task[i];
		poison += 0.0 * (f.s[0] + f.s[1] + f.s_star[0] + f.s_star[1]);
		if (use_true && f.kind == FeatureKind::Point)
			depths_valid &= f.Z > 0.0 && f.Z < INFINITY && f.Z_star > 0.0 && f.Z_star < INFINITY;
		else if (use_true)
			depths_valid &=
				f.plane.allFinite() && f.plane_star.allFinite() && f.plane[3] != 0.0 && f.plane_star[3] != 0.0;
	}
	if (poison == 0.0 && depths_valid) return nullptr;

	if (!std::isfinite(t)) return "t (time)";
	if (!robot.q.allFinite()) return "q (joint positions)";
	if (!robot.qdot.allFinite()) return "qdot (executed joint velocity)";
	if (!robot.J.allFinite()) return "J (camera Jacobian)";
	if (!std::isfinite(robot.det_J) || !robot.ddet_dq.allFinite()) return "det J or its gradient";
	for (int i = 0; i < task.size(); ++i)
	{
		const Feature& f = task[i];
		if (!f.s.allFinite()) return "s (features)";
		if (!f.s_star.allFinite()) return "s* (desired features)";
		if (!use_true) continue;
		if (f.kind == FeatureKind::Point && !(f.Z > 0.0 && f.Z < INFINITY && f.Z_star > 0.0 && f.Z_star < INFINITY))
			return "Z, Z* (point depths: finite, > 0, in front of the camera)";
		if (f.kind == FeatureKind::Line &&
			!(f.plane.allFinite() && f.plane_star.allFinite() && f.plane[3] != 0.0 && f.plane_star[3] != 0.0))
			return "plane, plane* (a line's plane: finite, not through the optical centre)";
	}
	return nullptr;
}

template <int N>
const StepReportTpl<N>& TaskFunctionControllerTpl<N>::fail(StepStatus status, const char* what)
{
	r_.status = status;
	r_.failure = what;
	r_.qdot.setZero();
	r_.rate_scale = 1.0;
	has_previous_ = false;
	qdot_prev_.setZero();
	return r_;
}

template <int N>
const char* TaskFunctionControllerTpl<N>::boundRates()
{
	r_.rate_scale = 1.0;
	// The usual case: every rate finite and within its limit. Compared, not
	// divided: 1 / a subnormal bound is inf, 0 * inf a NaN, and a NaN lane
	// of a vectorized maxCoeff can hide the inf of a rate beyond its bound.
	if ((0.0 * r_.qdot.array()).sum() == 0.0 && (r_.qdot.array().abs() <= bounds_.dq_max.array()).all() &&
		r_.qdot.template lpNorm<Eigen::Infinity>() <= kMaxJointRate)
		return nullptr;
	if (!r_.qdot.allFinite()) return "qdot (not finite)";
	for (int i = 0; i < N; ++i)
	{
		const double rate = std::abs(r_.qdot[i]);
		if (std::isinf(bounds_.dq_max[i]) && rate > kMaxJointRate) return "qdot (beyond kMaxJointRate)";
		if (rate > bounds_.dq_max[i]) r_.rate_scale = std::min(r_.rate_scale, bounds_.dq_max[i] / rate);
	}
	if (r_.rate_scale < 1.0)
	{
		r_.qdot *= r_.rate_scale;
		// The limiting joint lands on its bound but for rounding, which
		// tiny (subnormal) bounds make large.
		r_.qdot = r_.qdot.cwiseMax(-bounds_.dq_max).cwiseMin(bounds_.dq_max);
	}
	return nullptr;
}

template <int N>
const StepReportTpl<N>& TaskFunctionControllerTpl<N>::step(const Task& task, const Robot& robot, double t)
{
	r_.status = StepStatus::Ok;
	r_.failure = "";
	if (const char* what = invalidInput(task, robot, t)) return fail(StepStatus::InvalidInput, what);
	const int m = task.rows();
	r_.rows = m;
	r_.error.resize(m);
	for (int i = 0; i < task.size(); ++i) r_.error.template segment<2>(2 * i) = task[i].error();

	// Eq. (3).
	interaction(task, r_.L);
	r_.H.noalias() = r_.L * robot.J;
	// Finite inputs can still overflow L; the factorizations below would
	// leave their outputs as they were on a non-finite H.
	if (!((0.0 * r_.H.array()).sum() == 0.0))
		return fail(StepStatus::NumericalFailure, "H (interaction matrix times J)");

	// Rank, H+ and an orthogonal basis_ whose first rank columns span the
	// row space of H (W = their transpose) and the others Ker H.
	bool full_rank = false;
	switch (m)
	{
		case 2: full_rank = fullRowRank<2, N>(r_.H, p_.rank_threshold, basis_, Hpinv_); break;
		case 4: full_rank = fullRowRank<4, N>(r_.H, p_.rank_threshold, basis_, Hpinv_); break;
		case 6: full_rank = fullRowRank<6, N>(r_.H, p_.rank_threshold, basis_, Hpinv_); break;
		default: break;
	}
	int rank = m;
	if (!full_rank)
	{
		// Possibly rank deficient: the SVD decides, with vpServo's rule. The
		// full V also spans Ker H.
		svd_.compute(r_.H, Eigen::ComputeFullU | Eigen::ComputeFullV);
		const auto& sv = svd_.singularValues();
		// min(m, N) of them: 8 rows (4 corners) on 6 or 7 joints have fewer
		// singular values than rows.
		const int values = static_cast<int>(sv.size());
		rank = 0;
		if (values > 0 && sv[0] > 0.0)
			while (rank < values && sv[rank] > p_.rank_threshold * sv[0]) ++rank;
		// H+ = V_r S_r^-1 U_r^T.
		const auto& U = svd_.matrixU();
		basis_ = svd_.matrixV();
		Hpinv_.setZero(N, m);
		for (int k = 0; k < rank; ++k) Hpinv_.noalias() += (basis_.col(k) / sv[k]) * U.col(k).transpose();
	}
	r_.rank = rank;

	// W+ = basis_.leftCols(rank), W+W = W+ W+^T; eq. (4): e1 = W H+ (P - Pd).
	const auto& V = basis_;
	r_.primary.noalias() = Hpinv_ * r_.error;
	r_.e1.resize(rank);
	r_.e1.noalias() = V.leftCols(rank).transpose() * r_.primary;
	if (rank == N)
	{
		// Eq. (5) note: W = I, no secondary task at all.
		r_.WpW.setIdentity();
		r_.I_WpW.setZero();
	}
	else
	{
		r_.WpW.noalias() = V.leftCols(rank) * V.leftCols(rank).transpose();
		r_.I_WpW.noalias() = V.rightCols(N - rank) * V.rightCols(N - rank).transpose();
	}

	r_.sigma = projector_.compute(r_.H, r_.error, r_.I_WpW, r_.P);
	r_.cost = secondary_.evaluate(robot.q, t, robot.det_J, robot.ddet_dq);

	// Eq. (5), with P for I - W+W.
	r_.e = r_.primary;
	r_.e.noalias() += r_.P * r_.cost.g;

	// Section 4.2: the feature motion the robot did not cause, i.e. beyond
	// the H qdot of eq. (2).
	r_.target_motion.setZero(m);
	if (p_.target_motion == TargetMotion::Kalman)
	{
		if (has_previous_ && error_prev_.size() == m && t > t_prev_)
		{
			const double dt = t - t_prev_;
			measurement_ = r_.error - error_prev_;
			// A theta crossing +-pi between frames is a small motion.
			for (int i = 0; i < task.size(); ++i)
				if (task[i].kind == FeatureKind::Line) measurement_[2 * i + 1] = wrapAngle(measurement_[2 * i + 1]);
			measurement_ /= dt;
			measurement_.noalias() -= H_prev_ * qdot_prev_;
			r_.target_motion = kalman_.update(measurement_, dt);
		}
		else if (kalman_.estimate().size() == m)
			// No new measurement (time did not advance): keep the estimate.
			r_.target_motion = kalman_.estimate();
	}

	// Eq. (6); W+ d(e1)/dt_hat = W+ W H+ d(P - Pd)/dt_hat = H+ d(P - Pd)/dt_hat.
	r_.lambda = p_.gainFor(r_.primary);
	r_.qdot = -r_.lambda * r_.e;
	r_.qdot.noalias() -= Hpinv_ * r_.target_motion;
	r_.qdot.noalias() -= r_.P * r_.cost.dg_dt;

	if (p_.secondary.joint == JointCost::Marey)
	{
		// dq1: the primary task's joint velocity of this step.
		Vector dq1 = -r_.lambda * r_.primary;
		dq1.noalias() -= Hpinv_ * r_.target_motion;
		r_.q2 = mareyJointLimitAvoidance<N>(limits_, p_.marey, r_.P, robot.q, dq1);
		r_.qdot += r_.q2;
	}
	if (p_.limits == LimitMode::Sns) limitBySns(robot);
	if (p_.limits == LimitMode::MoveitServo) scaleForSingularity(robot);
	if (const char* what = boundRates()) return fail(StepStatus::NumericalFailure, what);
	// As MoveIt: the halting sees the command after its rate scaling.
	if (p_.limits == LimitMode::MoveitServo) haltAtJointLimits(robot);

	has_previous_ = true;
	t_prev_ = t;
	error_prev_ = r_.error;
	H_prev_ = r_.H;
	qdot_prev_ = r_.qdot;
	return r_;
}

template <int N>
void TaskFunctionControllerTpl<N>::scaleForSingularity(const Robot& robot)
{
	r_.condition_number = conditionNumber<N>(robot.J);
	// MoveIt probes the least responsive direction; the condition number
	// falling since the last step is what "leaving" means here.
	const bool leaving = std::isfinite(condition_prev_) && r_.condition_number < condition_prev_;
	r_.singularity_scale = singularityVelocityScale(p_.moveit, r_.condition_number, leaving);
	r_.qdot *= r_.singularity_scale;
	condition_prev_ = r_.condition_number;
}

template <int N>
void TaskFunctionControllerTpl<N>::haltAtJointLimits(const Robot& robot)
{
	r_.halted = jointsToHalt<N>(limits_, p_.moveit_joint_limit_margins, robot.q, r_.qdot, bounds_.period_s);
	if (r_.halted == 0) return;
	if (p_.moveit.halt_all_joints)
	{
		r_.qdot.setZero();
		return;
	}
	for (int i = 0; i < N; ++i)
		if ((r_.halted >> i) & 1u) r_.qdot[i] = 0.0;
}

template <int N>
void TaskFunctionControllerTpl<N>::limitBySns(const Robot& robot)
{
	r_.task_scale = r_.secondary_scale = 1.0;
	r_.saturated = 0;
	r_.bounds = velocityBox<N>(limits_, robot.q, robot.qdot, bounds_.dq_max, p_.sns, bounds_.period_s);
	if (r_.bounds.contains(r_.qdot)) return;  // the law as it is
	// The task in the row space of H: W qdot = W qdot1, W = V_r^T with
	// orthonormal rows (full row rank even when H is not), qdot1 the primary
	// joint velocity; the secondary motion unprojected, SNS projects it.
	const int rank = r_.rank;
	sns_A_ = basis_.leftCols(rank).transpose();
	Vector qdot1 = -r_.lambda * r_.primary;
	qdot1.noalias() -= Hpinv_ * r_.target_motion;
	sns_y_.noalias() = sns_A_ * qdot1;
	Vector qdot2 = -r_.lambda * r_.cost.g - r_.cost.dg_dt;
	const SnsResultTpl<N>& s = sns_.solve(sns_A_, sns_y_, qdot2, r_.bounds);
	r_.qdot = s.qdot;
	r_.task_scale = s.task_scale;
	r_.secondary_scale = s.secondary_scale;
	r_.saturated = s.saturated;
}

// The gantry's 6 joints and a 7-joint arm.
template struct ControllerParamsTpl<6>;
template struct ControllerParamsTpl<7>;
template void validateController(
	const ControllerParamsTpl<6>&, const JointLimitsTpl<6>&, const KalmanParams&, const MotionBoundsTpl<6>&);
template void validateController(
	const ControllerParamsTpl<7>&, const JointLimitsTpl<7>&, const KalmanParams&, const MotionBoundsTpl<7>&);
template class TaskFunctionControllerTpl<6>;
template class TaskFunctionControllerTpl<7>;

}  // namespace tfservo::control
