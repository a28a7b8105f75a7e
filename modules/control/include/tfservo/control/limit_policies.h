#pragma once
/// The joint-limit policies of `[controller] limits` (LimitMode, sns.h),
/// each a component the controller chooses once from its options, a policy
/// of the user's own in place of limits = soft (user_strategy.h, C++
/// only), and the rate bound that ends every step.
///
/// A policy is a type with
///   void reset();  // a new run
///   void limit(const RobotStateTpl<N>&, const TaskFactorizationTpl<N>&, StepReportTpl<N>& r);
///   void afterRateBound(const RobotStateTpl<N>&, StepReportTpl<N>& r) const;
/// limit() acts on r.qdot, the law with its velocity terms, before the rate
/// bound; afterRateBound() on the bounded command (MoveIt Servo halts
/// joints there).

#include <tfservo/control/StepReport.h>
#include <tfservo/control/TaskFactorization.h>
#include <tfservo/control/moveit_servo.h>
#include <tfservo/control/sns.h>
#include <tfservo/control/user_strategy.h>
#include <tfservo/core/joints.h>

#include <limits>
#include <memory>
#include <utility>
#include <variant>

namespace tfservo::control
{
/// limits = soft: the joint limits through the secondary task only (the
/// paper); the command as it is.
template <int N>
struct SoftLimitsTpl
{
	void reset() {}
	void limit(const RobotStateTpl<N>&, const TaskFactorizationTpl<N>&, StepReportTpl<N>&) {}
	void afterRateBound(const RobotStateTpl<N>&, StepReportTpl<N>&) const {}
};

/// limits = sns: r.qdot within this frame's position, velocity and
/// acceleration box (r.bounds, velocityBox()): the law as it is when it is
/// within it; otherwise SNS (sns.h) keeps the task in the row space of H,
/// A = W (orthonormal rows, full row rank even where H is not),
/// A qdot = s W dq1 with dq1 the primary joint velocity, at the largest
/// scale s <= 1 (r.task_scale), and adds the secondary motion
/// -(lambda g_s + d(g_s)/dt), unprojected (SNS projects it), at lower
/// priority (r.secondary_scale); r.saturated the joints at a bound.
template <int N>
class SnsLimitsTpl
{
   public:
	SnsLimitsTpl(
		const JointLimitsTpl<N>& limits, const SnsParamsTpl<N>& p, const MotionBoundsTpl<N>& bounds,
		double rank_threshold)
		: limits_(limits), p_(p), bounds_(bounds), solver_(rank_threshold)
	{}

	void reset() {}
	void limit(const RobotStateTpl<N>& robot, const TaskFactorizationTpl<N>& f, StepReportTpl<N>& r);
	void afterRateBound(const RobotStateTpl<N>&, StepReportTpl<N>&) const {}

   private:
	JointLimitsTpl<N> limits_;
	SnsParamsTpl<N> p_;
	MotionBoundsTpl<N> bounds_;
	SnsSolverTpl<N> solver_;
	typename SnsSolverTpl<N>::RowMatrix A_;
	typename SnsSolverTpl<N>::RowVector y_;
};

/// limits = moveit_servo: MoveIt Servo's rules in its order
/// (moveit_servo.h): limit() scales r.qdot by J's condition number
/// (r.condition_number, r.singularity_scale; "leaving" when it fell since
/// the last step, the first step of a run approaching), the rate bound
/// follows, and afterRateBound() halts the joints that would end the period
/// within their margin of a bound, moving toward it (r.halted): all of them
/// (halt_all_joints) or those only.
template <int N>
class MoveitServoLimitsTpl
{
   public:
	MoveitServoLimitsTpl(
		const JointLimitsTpl<N>& limits, const MoveitServoParams& p, const JointVector<N>& margins, double period_s)
		: limits_(limits), p_(p), margins_(margins), period_s_(period_s)
	{}

	void reset() { condition_prev_ = std::numeric_limits<double>::quiet_NaN(); }
	void limit(const RobotStateTpl<N>& robot, const TaskFactorizationTpl<N>& f, StepReportTpl<N>& r);
	void afterRateBound(const RobotStateTpl<N>& robot, StepReportTpl<N>& r) const;

   private:
	JointLimitsTpl<N> limits_;
	MoveitServoParams p_;
	JointVector<N> margins_;
	double period_s_;
	/// The last step's condition number (NaN: none).
	double condition_prev_ = std::numeric_limits<double>::quiet_NaN();
};

/// A policy of the user's own (user_strategy.h) in place of soft: it
/// rewrites r.qdot from q, the limits, dq_max and the period; the rate bound
/// follows.
template <int N>
class UserLimitsTpl
{
   public:
	UserLimitsTpl(
		std::shared_ptr<const UserLimitPolicy> policy, const JointLimitsTpl<N>& limits,
		const MotionBoundsTpl<N>& bounds)
		: policy_(std::move(policy)), limits_(limits), bounds_(bounds)
	{}

	void reset() {}
	void limit(const RobotStateTpl<N>& robot, const TaskFactorizationTpl<N>&, StepReportTpl<N>& r)
	{
		// A non-finite command (a user's term) is the rate bound's failure:
		// a policy that clips must not turn it into a command.
		if (!r.qdot.allFinite()) return;
		policy_->limit(robot.q, limits_.q_min, limits_.q_max, bounds_.dq_max, bounds_.period_s, r.qdot);
	}
	void afterRateBound(const RobotStateTpl<N>&, StepReportTpl<N>&) const {}

   private:
	std::shared_ptr<const UserLimitPolicy> policy_;
	JointLimitsTpl<N> limits_;
	MotionBoundsTpl<N> bounds_;
};

/// One of the policies, in LimitMode's order, then the user's.
template <int N>
using AnyLimitPolicyTpl = std::variant<SoftLimitsTpl<N>, SnsLimitsTpl<N>, MoveitServoLimitsTpl<N>, UserLimitsTpl<N>>;

/// The rate bound, the last stage of every step: a qdot beyond the rate
/// limits dq_max scaled down whole by rate_scale = min_i dq_max_i / |qdot_i|
/// (the law's direction kept, as the robot scales a command), rate_scale = 1
/// when it is within them. Returns the failure, or nullptr: a rate that is
/// not finite, or beyond kMaxJointRate on a joint without a limit (dq_max
/// infinite).
template <int N>
const char* boundRates(const JointVector<N>& dq_max, JointVector<N>& qdot, double& rate_scale);

}  // namespace tfservo::control
