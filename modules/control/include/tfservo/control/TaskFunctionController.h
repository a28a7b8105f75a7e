#pragma once
/// The task-function control law of eq. (2)-(6), expressed in joint space:
///   Pdot = H qdot                             eq. (2)
///   H = L J                                   eq. (3)
///   e1 = C (P - Pd),  C = W H+                eq. (4)
///   e = W+ e1 + (I - W+W) g_s                 eq. (5)
///   qdot = -lambda e - W+ d(e1)/dt_hat - (I - W+W) d(g_s)/dt   eq. (6)
/// W is an r x N matrix (N joints) with orthonormal rows spanning the row space of H
/// (r = rank, relative threshold), so that Ker W = Ker H, W+ = W^T, W+W is
/// the orthogonal projector onto the row space of H and W+ e1 = H+ (P - Pd).
/// When H certainly has full row rank m (a cheap bound on its condition
/// number, the usual case), W = Q_m^T from the Householder QR of
/// H^T = Q [R; 0] and H+ = Q_m R^-T; otherwise W = V_r^T, the right singular
/// vectors of H for its r non-zero singular values (SVD). When the task
/// constrains all N joints, I - W+W = 0 exactly and the secondary task has
/// no effect.
///
/// The joint count N is a template parameter (TaskFunctionControllerTpl<N>,
/// N = 6 or 7: the library instantiates both), so that every joint-space
/// vector and matrix stays fixed-size; TaskFunctionController is N =
/// kDefaultJoints = 6 (default_joints.h). The camera Jacobian J is 6 x N;
/// the task has at most 6 independent rows whatever N, so a 7-joint arm
/// always keeps at least one DOF for the secondary task.
///
/// Redundancy strategies after the paper, composed from the options once,
/// in the constructor (docs/control.md):
/// - projection: the P that replaces I - W+W in the secondary terms of eq.
///   (5)-(6), classic (I - W+W) or Marey & Chaumette's large operator
///   (projection.h):
///     e = H+ (P - Pd) + P g_s,
///     qdot = -lambda e - H+ d(P - Pd)/dt_hat - P d(g_s)/dt;
/// - a velocity term added to qdot (velocity_terms.h): none, or with
///   secondary = marey Marey & Chaumette's q2 (marey.h), from the primary
///   joint velocity of this step dq1 = -lambda H+ (P - Pd) - H+ d(P - Pd)/dt_hat;
///   or the user's own (user_strategy.h);
/// - a limit policy (limit_policies.h): limits = soft, the law as it is;
///   limits = sns, qdot within the frame's position, velocity and
///   acceleration bounds by SNS (sns.h): the task W qdot = W dq1 (the row
///   space of H) at the largest scale s <= 1, the secondary motion
///   -(lambda g_s + d(g_s)/dt) at lower priority; the law above, when it is
///   within the bounds, unchanged; limits = moveit_servo, the industrial
///   baseline, MoveIt Servo's rules (moveit_servo.h): qdot scaled down near
///   a singularity of J by its condition number, then the joints that would
///   end the period within a margin of a bound, moving toward it, halted;
///   or, in place of soft, the user's own (user_strategy.h).
///
/// step() is a sequence of stages, each a component or function of its own
/// (TaskFactorization.h, projection.h, secondary.h, TargetMotionKalman.h,
/// velocity_terms.h, limit_policies.h): the inputs checked, the error and
/// H = L J, H's rank, pseudo-inverse and bases with eq. (4), the projector P
/// and the cost, the target motion, the gain and eq. (5)-(6), the velocity
/// term, the limit policy and the rate bound.
///
/// A step allocates nothing: every matrix is fixed-size (at most 8 rows, N
/// columns) and lives in the controller's workspace (its components and
/// the StepReport).
///
/// The contract (docs/control.md, "What step() guarantees"): the
/// constructor throws std::invalid_argument for a parameter out of its
/// range; step() checks its inputs and its result, and on a bad input or a
/// non-finite or unbounded result returns qdot = 0 with a status saying why,
/// never a previous step's value. A result beyond the robot's rate limits
/// (MotionBounds::dq_max, when finite) is scaled down whole, as the robot
/// would; with no rate limit given, a rate beyond kMaxJointRate is a failure.

#include <tfservo/control/StepReport.h>
#include <tfservo/control/TargetMotionKalman.h>
#include <tfservo/control/TaskFactorization.h>
#include <tfservo/control/features.h>
#include <tfservo/control/limit_policies.h>
#include <tfservo/control/marey.h>
#include <tfservo/control/moveit_servo.h>
#include <tfservo/control/projection.h>
#include <tfservo/control/secondary.h>
#include <tfservo/control/sns.h>
#include <tfservo/control/velocity_terms.h>
#include <tfservo/core/enum_names.h>
#include <tfservo/core/joints.h>

#include <memory>
#include <optional>
#include <string>
#include <variant>

namespace tfservo::control
{
/// Where the interaction matrix is evaluated (section 2, choice of C).
enum class InteractionMode
{
	Desired,  ///< at P_d, p_d: constant if the robot Jacobian were
	Current,  ///< at the measured P, p
	Mean  ///< the mean of the two matrices
};
constexpr EnumTable<InteractionMode, 3> enumNames(InteractionMode)
{
	return {
		{{InteractionMode::Desired, "desired"},
		 {InteractionMode::Current, "current"},
		 {InteractionMode::Mean, "mean"}}};
}

/// Which depth (point) or plane (line) the interaction matrix uses.
enum class DepthSource
{
	/// ControllerParams::depth_m, for the current and the desired pose; a
	/// line is assumed in the fronto-parallel plane Z = depth_m.
	Config,
	/// The scene's true values carried by each Feature (the simulator's).
	True
};
constexpr EnumTable<DepthSource, 2> enumNames(DepthSource)
{
	return {{{DepthSource::Config, "config"}, {DepthSource::True, "true"}}};
}

enum class GainMode
{
	Constant,  ///< lambda
	/// ViSP's vpAdaptiveGain: lambda(x) = a exp(-b x) + c with
	/// a = lambda_at_zero - lambda_at_infinity, b = lambda_slope_at_zero / a,
	/// c = lambda_at_infinity and x = |W+ e1|_inf.
	Adaptive
};
constexpr EnumTable<GainMode, 2> enumNames(GainMode)
{
	return {{{GainMode::Constant, "constant"}, {GainMode::Adaptive, "adaptive"}}};
}

enum class TargetMotion
{
	None,  ///< static scene: d(e1)/dt_hat = 0
	Kalman	///< TargetMotionKalman (section 4.2)
};
constexpr EnumTable<TargetMotion, 2> enumNames(TargetMotion)
{
	return {{{TargetMotion::None, "none"}, {TargetMotion::Kalman, "kalman"}}};
}
using tfservo::toString;

/// What `[controller] secondary` names, the joint-limit avoidance: a cost
/// of section 3.1, or Marey & Chaumette's velocity term with no cost. Its
/// words are one table over the two choices, so that the file's one key
/// keeps its words.
struct JointLimitAvoidance
{
	JointCost cost = JointCost::None;
	VelocityTerm term = VelocityTerm::None;

	constexpr bool operator==(const JointLimitAvoidance& o) const { return cost == o.cost && term == o.term; }
};
constexpr EnumTable<JointLimitAvoidance, 5> enumNames(JointLimitAvoidance)
{
	return {
		{{{JointCost::None, VelocityTerm::None}, "none"},
		 {{JointCost::Position, VelocityTerm::None}, "position"},
		 {{JointCost::Velocity, VelocityTerm::None}, "velocity"},
		 {{JointCost::Thresholds, VelocityTerm::None}, "thresholds"},
		 {{JointCost::None, VelocityTerm::Marey}, "marey"}}};
}

/// The controller's parameters that do not depend on the joint count.
struct ControllerParamsCommon
{
	GainMode gain = GainMode::Constant;
	double lambda = 0.5;  ///< 1/s
	double lambda_at_zero = 1.0;
	double lambda_at_infinity = 0.3;
	double lambda_slope_at_zero = 10.0;
	InteractionMode interaction = InteractionMode::Desired;
	double depth_m = 2.0;  ///< paper: 2 m assumed, about 1 m true
	DepthSource depth_source = DepthSource::Config;
	/// depth_source = true: the loop hands the controller the scene's depths
	/// times this (a depth estimate off by a factor; 1 = exact).
	double depth_scale = 1.0;
	SecondaryParams secondary;
	/// Added to the law after eq. (6) (velocity_terms.h); with a cost of
	/// none only (the words of JointLimitAvoidance).
	VelocityTerm velocity_term = VelocityTerm::None;
	TargetMotion target_motion = TargetMotion::None;
	/// A singular value of H counts when it exceeds this fraction of the
	/// largest one (vpServo uses 1e-6).
	double rank_threshold = 1e-6;
	Projection projection = Projection::Classic;
	LargeProjectionParams large;
	MareyParams marey;	///< velocity_term = marey
	LimitMode limits = LimitMode::Soft;
	MoveitServoParams moveit;  ///< limits = moveit_servo
	/// A velocity term of the user's own (user_strategy.h), in place of
	/// velocity_term; none by default. C++ only.
	std::shared_ptr<const UserVelocityTerm> user_term;
	/// A limit policy of the user's own (user_strategy.h), in place of
	/// limits = soft; none by default. C++ only.
	std::shared_ptr<const UserLimitPolicy> user_limits;

	JointLimitAvoidance jointLimitAvoidance() const { return {secondary.joint, velocity_term}; }
	void setJointLimitAvoidance(const JointLimitAvoidance& a)
	{
		secondary.joint = a.cost;
		velocity_term = a.term;
	}
};

/// The controller's parameters for N joints. N = Eigen::Dynamic sizes the
/// joint-space ones at run time (ControllerParamsX: what an experiment file
/// holds, for the robot it names).
template <int N>
struct ControllerParamsTpl : ControllerParamsCommon
{
	SnsParamsTpl<N> sns;  ///< limits = sns
	/// limits = moveit_servo: per joint (m or rad).
	JointVector<N> moveit_joint_limit_margins =
		JointVector<N>::Constant(N == Eigen::Dynamic ? kDefaultJoints : N, kMoveitJointLimitMargin);

	/// The defaults of defaultJointUnits(N) (of 6 joints for Eigen::Dynamic).
	ControllerParamsTpl() = default;
	/// The defaults of a robot with these joints: the SNS acceleration bound
	/// by each joint's kind, MoveIt's margins.
	explicit ControllerParamsTpl(const JointUnits& units)
		: sns{defaultAccelerationBound<N>(units)},
		  moveit_joint_limit_margins(JointVector<N>::Constant(units.joints, kMoveitJointLimitMargin))
	{}
	/// The same parameters at another compile-time size (the joint counts
	/// must agree).
	template <int M>
	explicit ControllerParamsTpl(const ControllerParamsTpl<M>& other)
		: ControllerParamsCommon(other),
		  sns{other.sns.ddq_max, other.sns.margin},
		  moveit_joint_limit_margins(other.moveit_joint_limit_margins)
	{}

	/// The gain for a primary-task correction W+ e1.
	double gainFor(const JointVector<N>& primary) const;
};
using ControllerParams = ControllerParamsTpl<kDefaultJoints>;
using ControllerParamsX = ControllerParamsTpl<Eigen::Dynamic>;

/// Eq. (5)-(6) with P for I - W+W, the stage of step() after the gain:
///   r.e = H+ (P - Pd) + P g_s,
///   r.qdot = -lambda r.e - H+ d(P - Pd)/dt_hat - P d(g_s)/dt
/// from r.primary (= H+ (P - Pd)), r.P, r.cost, r.target_motion, r.lambda
/// and f's H+ (W+ d(e1)/dt_hat = W+ W H+ d(P - Pd)/dt_hat = H+ d(P - Pd)/dt_hat).
template <int N>
void taskFunctionLaw(const TaskFactorizationTpl<N>& f, StepReportTpl<N>& r);

/// The redundancy strategy in words: the secondary word, marey's variant
/// when not the default, "+ user:<name>" with a user cost, "+
/// user_term:<name>" with a user term, then "+ large", "+ sns",
/// "+ moveit_servo" and "+ user_limits:<name>" when set (e.g. "thresholds",
/// "marey + large", "marey (visp_3.5) + large", "none + user:barrier + sns",
/// "none + moveit_servo", "none + user_term:pull + user_limits:clip").
std::string strategyName(const ControllerParamsCommon& p);

/// Throws std::invalid_argument naming the first parameter out of its range
/// (the ranges of the [controller] and [kalman] sections, a joint-limit
/// avoidance of JointLimitAvoidance's words, a named user cost with no
/// velocity term, a named user term with no other term nor limits = sns, a
/// named user policy with limits = soft, limits finite with
/// q_min < q_max, dq_max > 0 and finite for limits = sns, period > 0).
template <int N>
void validateController(
	const ControllerParamsTpl<N>& params, const JointLimitsTpl<N>& limits, const KalmanParams& kalman,
	const MotionBoundsTpl<N>& bounds);

template <int N>
class TaskFunctionControllerTpl
{
	static_assert(N == 6 || N == 7, "the controller is built for 6 or 7 joints (TaskFunctionController.cpp)");

   public:
	using Vector = JointVector<N>;
	using Matrix = JointMatrix<N>;
	using Params = ControllerParamsTpl<N>;
	using Limits = JointLimitsTpl<N>;
	using Bounds = MotionBoundsTpl<N>;
	using Robot = RobotStateTpl<N>;
	using Report = StepReportTpl<N>;

	TaskFunctionControllerTpl(
		const Params& params, const Limits& limits, const KalmanParams& kalman = {}, const Bounds& bounds = {});

	/// Start of a run: the velocity specification's (q0, t0) and a fresh
	/// target-motion filter.
	void reset(const Vector& q0, double t0);

	/// One control iteration at time t (s). Never throws.
	const Report& step(const Task& task, const Robot& robot, double t);

	/// What is wrong with the inputs of step(), or nullptr: the check that
	/// step() runs first (public for its benchmark).
	const char* invalidInput(const Task& task, const Robot& robot, double t) const;

	const Report& report() const { return r_; }
	const Params& params() const { return p_; }

	/// The interaction matrix of `task` as this controller evaluates it.
	void interaction(const Task& task, TaskMatrix& L) const;

   private:
	/// Section 4.2, the stage before the gain: r_.target_motion, zero
	/// without the filter.
	void trackTargetMotion(const Task& task, double t);
	/// The failed step's report: zero rates, and no previous step for the
	/// target-motion measurement.
	const Report& fail(StepStatus status, const char* what);

	Params p_;
	Bounds bounds_;
	// The components of step(), chosen from the options once.
	TaskFactorizationTpl<N> factorization_;
	SecondaryProjector projector_;
	SecondaryTaskTpl<N> secondary_;
	std::optional<TargetMotionKalman> kalman_;	///< target_motion = kalman
	AnyVelocityTermTpl<N> velocity_term_;
	AnyLimitPolicyTpl<N> limit_policy_;
	Report r_;
};
/// The controller of kDefaultJoints joints (the paper's gantry has 6).
using TaskFunctionController = TaskFunctionControllerTpl<kDefaultJoints>;

}  // namespace tfservo::control
