#include "tfservo/control/TaskFunctionController.h"

#include <algorithm>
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
	std::string s = toString(p.jointLimitAvoidance());
	if (p.velocity_term == VelocityTerm::Marey && p.marey.variant != MareyVariant::Continuous)
		s += std::string(" (") + toString(p.marey.variant) + ")";
	// A record must not name a shipped cost alone when a user's cost ran too.
	if (p.secondary.user_cost) s += " + user:" + p.secondary.user_cost->name();
	if (p.user_term) s += " + user_term:" + p.user_term->name();
	if (p.projection == Projection::Large) s += " + large";
	if (p.limits == LimitMode::Sns) s += " + sns";
	if (p.limits == LimitMode::MoveitServo) s += " + moveit_servo";
	if (p.user_limits) s += " + user_limits:" + p.user_limits->name();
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
	const auto& avoidances = enumNames(JointLimitAvoidance{});
	if (std::none_of(
			avoidances.begin(), avoidances.end(), [&](const auto& a) { return a.value == p.jointLimitAvoidance(); }))
		throw std::invalid_argument(
			std::string("controller parameters secondary.joint = ") + toString(p.secondary.joint) +
			" and velocity_term = " + toString(p.velocity_term) + ", expected one of the secondary words " +
			enumChoices<JointLimitAvoidance>() + " (a cost or a velocity term, not both)");
	if (p.secondary.user_cost && p.velocity_term != VelocityTerm::None)
		throw std::invalid_argument(
			"controller parameter secondary.user_cost needs a secondary cost word (" + enumChoices<JointCost>() +
			"), not a velocity term (marey)");
	if (p.secondary.user_cost && p.secondary.user_cost->name().empty())
		throw std::invalid_argument("controller parameter secondary.user_cost has no name, which the records need");
	// One velocity term and one limit policy: a user's replaces the shipped.
	if (p.user_term && p.velocity_term != VelocityTerm::None)
		throw std::invalid_argument(
			"controller parameter user_term is the velocity term: it needs a secondary cost word (" +
			enumChoices<JointCost>() + "), not marey");
	if (p.user_term && p.user_term->name().empty())
		throw std::invalid_argument("controller parameter user_term has no name, which the records need");
	if (p.user_limits && p.limits != LimitMode::Soft)
		throw std::invalid_argument(
			std::string("controller parameter user_limits is the limit policy: it needs limits = soft, not ") +
			toString(p.limits));
	if (p.user_limits && p.user_limits->name().empty())
		throw std::invalid_argument("controller parameter user_limits has no name, which the records need");
	if (p.limits == LimitMode::Sns &&
		(p.projection != Projection::Classic || p.velocity_term != VelocityTerm::None || p.user_term))
		throw std::invalid_argument(
			"controller parameter limits = sns needs projection = classic and a secondary cost, no velocity term "
			"(marey or a user term)");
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

namespace
{
/// The velocity term of the options.
template <int N>
AnyVelocityTermTpl<N> velocityTermOf(const ControllerParamsTpl<N>& p, const JointLimitsTpl<N>& limits)
{
	if (p.user_term) return UserTermTpl<N>(p.user_term, limits);  // alone (validateController)
	switch (p.velocity_term)
	{
		case VelocityTerm::Marey: return MareyTermTpl<N>(limits, p.marey);
		case VelocityTerm::None: break;
	}
	return NoVelocityTermTpl<N>{};
}

/// The limit policy of the options.
template <int N>
AnyLimitPolicyTpl<N> limitPolicyOf(
	const ControllerParamsTpl<N>& p, const JointLimitsTpl<N>& limits, const MotionBoundsTpl<N>& bounds)
{
	if (p.user_limits) return UserLimitsTpl<N>(p.user_limits, limits, bounds);	// with soft (validateController)
	switch (p.limits)
	{
		case LimitMode::Sns: return SnsLimitsTpl<N>(limits, p.sns, bounds, p.rank_threshold);
		case LimitMode::MoveitServo:
			return MoveitServoLimitsTpl<N>(limits, p.moveit, p.moveit_joint_limit_margins, bounds.period_s);
		case LimitMode::Soft: break;
	}
	return SoftLimitsTpl<N>{};
}
}  // namespace

template <int N>
TaskFunctionControllerTpl<N>::TaskFunctionControllerTpl(
	const Params& params, const Limits& limits, const KalmanParams& kalman, const Bounds& bounds)
	: p_(params),
	  bounds_(bounds),
	  factorization_(params.rank_threshold),
	  projector_(params.projection, params.large),
	  secondary_(params.secondary, limits),
	  velocity_term_(velocityTermOf(params, limits)),
	  limit_policy_(limitPolicyOf(params, limits, bounds))
{
	validateController(params, limits, kalman, bounds);
	if (params.target_motion == TargetMotion::Kalman) kalman_.emplace(kalman);
	reset(limits.middle(), 0.0);
}

template <int N>
void TaskFunctionControllerTpl<N>::reset(const Vector& q0, double t0)
{
	secondary_.reset(q0, t0);
	if (kalman_) kalman_->reset();
	std::visit([](auto& policy) { policy.reset(); }, limit_policy_);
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
	if (kalman_) kalman_->forgetStep();
	return r_;
}

template <int N>
void TaskFunctionControllerTpl<N>::trackTargetMotion(const Task& task, double t)
{
	if (kalman_)
		kalman_->track(task, r_.error, t, r_.target_motion);
	else
		r_.target_motion.setZero(task.rows());
}

template <int N>
void taskFunctionLaw(const TaskFactorizationTpl<N>& f, StepReportTpl<N>& r)
{
	r.e = r.primary;
	r.e.noalias() += r.P * r.cost.g;
	r.qdot = -r.lambda * r.e;
	r.qdot.noalias() -= f.pinv() * r.target_motion;
	r.qdot.noalias() -= r.P * r.cost.dg_dt;
}

template <int N>
const StepReportTpl<N>& TaskFunctionControllerTpl<N>::step(const Task& task, const Robot& robot, double t)
{
	r_.status = StepStatus::Ok;
	r_.failure = "";
	// 1. The inputs: nothing is computed from a bad one.
	if (const char* what = invalidInput(task, robot, t)) return fail(StepStatus::InvalidInput, what);

	// 2. The error P - Pd and eq. (3), H = L J. Finite inputs can still
	// overflow L; the factorization would leave its outputs as they were on
	// a non-finite H.
	r_.rows = task.rows();
	taskError(task, r_.error);
	interaction(task, r_.L);
	r_.H.noalias() = r_.L * robot.J;
	if (!((0.0 * r_.H.array()).sum() == 0.0))
		return fail(StepStatus::NumericalFailure, "H (interaction matrix times J)");

	// 3. The rank of H, H+ and the bases of its row space and Ker H; eq. (4),
	// e1 and W+ e1 = H+ (P - Pd); the projectors W+W and I - W+W.
	factorization_.compute(r_.H);
	r_.rank = factorization_.rank();
	factorization_.primaryTask(r_.error, r_.primary, r_.e1);
	factorization_.projectors(r_.WpW, r_.I_WpW);

	// 4. The secondary terms: their projector P (I - W+W or the large
	// operator) and the cost h_s, g_s, d(g_s)/dt of eq. (22).
	r_.sigma = projector_.compute(r_.H, r_.error, r_.I_WpW, r_.P);
	r_.cost = secondary_.evaluate(robot.q, t, robot.det_J, robot.ddet_dq);
	// The shipped costs are finite on valid inputs; a user's may not be.
	if (secondary_.hasUserCost() && !(std::isfinite(r_.cost.h) && r_.cost.g.allFinite() && r_.cost.dg_dt.allFinite()))
		return fail(StepStatus::NumericalFailure, "h_s, g_s or d(g_s)/dt (a user cost, not finite)");

	// 5. Section 4.2: the feature motion the robot did not cause, beyond the
	// H qdot of eq. (2).
	trackTargetMotion(task, t);

	// 6. The gain and the law, eq. (5)-(6).
	r_.lambda = p_.gainFor(r_.primary);
	taskFunctionLaw(factorization_, r_);

	// 7. The velocity term (Marey & Chaumette's joint-limit avoidance, or the
	// user's).
	std::visit([&](const auto& term) { term.add(robot.q, t, factorization_, r_); }, velocity_term_);

	// 8. The limit policy (SNS's box, MoveIt's singularity scaling, the
	// user's), the rate
	// bound, then what the policy does to the bounded command (MoveIt
	// halts joints after its rate scaling).
	std::visit([&](auto& policy) { policy.limit(robot, factorization_, r_); }, limit_policy_);
	if (const char* what = boundRates<N>(bounds_.dq_max, r_.qdot, r_.rate_scale))
		return fail(StepStatus::NumericalFailure, what);
	std::visit([&](const auto& policy) { policy.afterRateBound(robot, r_); }, limit_policy_);

	// 9. The next step's target-motion measurement starts from this one.
	if (kalman_) kalman_->remember<N>(r_.error, r_.H, r_.qdot, t);
	return r_;
}

// The gantry's 6 joints and a 7-joint arm.
template struct ControllerParamsTpl<6>;
template struct ControllerParamsTpl<7>;
template void validateController(
	const ControllerParamsTpl<6>&, const JointLimitsTpl<6>&, const KalmanParams&, const MotionBoundsTpl<6>&);
template void validateController(
	const ControllerParamsTpl<7>&, const JointLimitsTpl<7>&, const KalmanParams&, const MotionBoundsTpl<7>&);
template void taskFunctionLaw(const TaskFactorizationTpl<6>&, StepReportTpl<6>&);
template void taskFunctionLaw(const TaskFactorizationTpl<7>&, StepReportTpl<7>&);
template class TaskFunctionControllerTpl<6>;
template class TaskFunctionControllerTpl<7>;

}  // namespace tfservo::control
