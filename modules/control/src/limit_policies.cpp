#include "tfservo/control/limit_policies.h"

#include <algorithm>
#include <cmath>

namespace tfservo::control
{
template <int N>
void SnsLimitsTpl<N>::limit(const RobotStateTpl<N>& robot, const TaskFactorizationTpl<N>& f, StepReportTpl<N>& r)
{
	r.task_scale = r.secondary_scale = 1.0;
	r.saturated = 0;
	r.bounds = velocityBox<N>(limits_, robot.q, robot.qdot, bounds_.dq_max, p_, bounds_.period_s);
	if (r.bounds.contains(r.qdot)) return;	// the law as it is
	A_ = f.basis().leftCols(f.rank()).transpose();
	y_.noalias() = A_ * f.primaryJointVelocity(r.lambda, r.primary, r.target_motion);
	const JointVector<N> qdot2 = -r.lambda * r.cost.g - r.cost.dg_dt;
	const SnsResultTpl<N>& s = solver_.solve(A_, y_, qdot2, r.bounds);
	r.qdot = s.qdot;
	r.task_scale = s.task_scale;
	r.secondary_scale = s.secondary_scale;
	r.saturated = s.saturated;
}

template <int N>
void MoveitServoLimitsTpl<N>::limit(const RobotStateTpl<N>& robot, const TaskFactorizationTpl<N>&, StepReportTpl<N>& r)
{
	r.condition_number = conditionNumber<N>(robot.J);
	// MoveIt probes the least responsive direction; the condition number
	// falling since the last step is what "leaving" means here.
	const bool leaving = std::isfinite(condition_prev_) && r.condition_number < condition_prev_;
	r.singularity_scale = singularityVelocityScale(p_, r.condition_number, leaving);
	r.qdot *= r.singularity_scale;
	condition_prev_ = r.condition_number;
}

template <int N>
void MoveitServoLimitsTpl<N>::afterRateBound(const RobotStateTpl<N>& robot, StepReportTpl<N>& r) const
{
	r.halted = jointsToHalt<N>(limits_, margins_, robot.q, r.qdot, period_s_);
	if (r.halted == 0) return;
	if (p_.halt_all_joints)
	{
		r.qdot.setZero();
		return;
	}
	for (int i = 0; i < N; ++i)
		if ((r.halted >> i) & 1u) r.qdot[i] = 0.0;
}

template <int N>
const char* boundRates(const JointVector<N>& dq_max, JointVector<N>& qdot, double& rate_scale)
{
	rate_scale = 1.0;
	// The usual case: every rate finite and within its limit. Compared, not
	// divided: 1 / a subnormal bound is inf, 0 * inf a NaN, and a NaN lane
	// of a vectorized maxCoeff can hide the inf of a rate beyond its bound.
	if ((0.0 * qdot.array()).sum() == 0.0 && (qdot.array().abs() <= dq_max.array()).all() &&
		qdot.template lpNorm<Eigen::Infinity>() <= kMaxJointRate)
		return nullptr;
	if (!qdot.allFinite()) return "qdot (not finite)";
	for (int i = 0; i < N; ++i)
	{
		const double rate = std::abs(qdot[i]);
		if (std::isinf(dq_max[i]) && rate > kMaxJointRate) return "qdot (beyond kMaxJointRate)";
		if (rate > dq_max[i]) rate_scale = std::min(rate_scale, dq_max[i] / rate);
	}
	if (rate_scale < 1.0)
	{
		qdot *= rate_scale;
		// The limiting joint lands on its bound but for rounding, which
		// tiny (subnormal) bounds make large.
		qdot = qdot.cwiseMax(-dq_max).cwiseMin(dq_max);
	}
	return nullptr;
}

// The gantry's 6 joints and a 7-joint arm (TaskFunctionControllerTpl).
template class SnsLimitsTpl<6>;
template class SnsLimitsTpl<7>;
template class MoveitServoLimitsTpl<6>;
template class MoveitServoLimitsTpl<7>;
template const char* boundRates(const JointVector<6>&, JointVector<6>&, double&);
template const char* boundRates(const JointVector<7>&, JointVector<7>&, double&);

}  // namespace tfservo::control
