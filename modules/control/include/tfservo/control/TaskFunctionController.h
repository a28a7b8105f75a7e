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
/// Redundancy strategies after the paper, composed from the options once
/// (docs/control.md):
/// - projection: the P that replaces I - W+W in the secondary terms of eq.
///   (5)-(6), classic (I - W+W) or Marey & Chaumette's large operator
///   (projection.h):
///     e = H+ (P - Pd) + P g_s,
///     qdot = -lambda e - H+ d(P - Pd)/dt_hat - P d(g_s)/dt;
/// - secondary = marey: Marey & Chaumette's q2 (marey.h) added to qdot, with
///   dq1 = -lambda H+ (P - Pd) - H+ d(P - Pd)/dt_hat the primary joint
///   velocity of this step;
/// - limits = sns: qdot within the frame's position, velocity and
///   acceleration bounds by SNS (sns.h): the task W qdot = W qdot1 (the
///   row space of H) at the largest scale s <= 1, the secondary motion
///   -(lambda g_s + d(g_s)/dt) at lower priority; the law above, when it is
///   within the bounds, unchanged;
/// - limits = moveit_servo: the industrial baseline, MoveIt Servo's rules
///   (moveit_servo.h): qdot scaled down near a singularity of J by its
///   condition number, then the joints that would end the period within a
///   margin of a bound, moving toward it, halted.
///
/// A step allocates nothing: every matrix is fixed-size (at most 8 rows, N
/// columns) and lives in the controller's workspace (the StepReport).
///
/// The contract (docs/control.md, "What step() guarantees"): the
/// constructor throws std::invalid_argument for a parameter out of its
/// range; step() checks its inputs and its result, and on a bad input or a
/// non-finite or unbounded result returns qdot = 0 with a status saying why,
/// never a previous step's value. A result beyond the robot's rate limits
/// (MotionBounds::dq_max, when finite) is scaled down whole, as the robot
/// would; with no rate limit given, a rate beyond kMaxJointRate is a failure.

#include <tfservo/control/TargetMotionKalman.h>
#include <tfservo/control/features.h>
#include <tfservo/control/marey.h>
#include <tfservo/control/moveit_servo.h>
#include <tfservo/control/projection.h>
#include <tfservo/control/secondary.h>
#include <tfservo/control/sns.h>
#include <tfservo/core/enum_names.h>
#include <tfservo/core/joints.h>

#include <Eigen/SVD>

#include <limits>
#include <string>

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

/// How a step ended: only with ok is qdot the control law's.
enum class StepStatus
{
	Ok,
	InvalidInput,  ///< an input of step() is not finite or makes no sense
	NumericalFailure  ///< the inputs were valid, a result is not finite or unbounded
};
constexpr EnumTable<StepStatus, 3> enumNames(StepStatus)
{
	return {
		{{StepStatus::Ok, "ok"},
		 {StepStatus::InvalidInput, "invalid_input"},
		 {StepStatus::NumericalFailure, "numerical_failure"}}};
}

/// A joint rate (m/s or rad/s) that no robot commands: with no rate limit
/// known, a result beyond it is a numerical failure, not a command.
constexpr double kMaxJointRate = 1e6;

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
	TargetMotion target_motion = TargetMotion::None;
	/// A singular value of H counts when it exceeds this fraction of the
	/// largest one (vpServo uses 1e-6).
	double rank_threshold = 1e-6;
	Projection projection = Projection::Classic;
	LargeProjectionParams large;
	MareyParams marey;	///< secondary.joint = marey
	LimitMode limits = LimitMode::Soft;
	MoveitServoParams moveit;  ///< limits = moveit_servo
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

/// The redundancy strategy in words: the secondary word, then "+ large",
/// "+ sns" and "+ moveit_servo" when set, marey's variant when not the
/// default (e.g. "thresholds", "marey + large", "marey (visp_3.5) + large",
/// "none + sns", "none + moveit_servo").
std::string strategyName(const ControllerParamsCommon& p);

/// The robot's speed limits and the control period, for limits = sns.
template <int N>
struct MotionBoundsTpl
{
	JointVector<N> dq_max = JointVector<N>::Constant(std::numeric_limits<double>::infinity());
	double period_s = 0.04;	 ///< T: the command holds for one period
};
using MotionBounds = MotionBoundsTpl<kDefaultJoints>;

/// What the robot model supplies at each step.
template <int N>
struct RobotStateTpl
{
	using Vector = JointVector<N>;
	Vector q = Vector::Zero();
	/// The joint velocity the robot executed over the last period (the last
	/// command as applied; 0 at rest): limits = sns bounds the change.
	Vector qdot = Vector::Zero();
	/// Camera Jacobian, 6 x N: the camera twist (v, omega) in the camera
	/// frame per joint velocity.
	Eigen::Matrix<double, 6, N> J = Eigen::Matrix<double, 6, N>::Identity();
	/// det J(q) and d(det J)/dq, for the singularity cost (secondary.h, for
	/// N != 6 a measure of the user's choice).
	double det_J = 1.0;
	Vector ddet_dq = Vector::Zero();
};
using RobotState = RobotStateTpl<kDefaultJoints>;

/// Everything one step computed.
template <int N>
struct StepReportTpl
{
	using Vector = JointVector<N>;
	using Matrix = JointMatrix<N>;

	int rows = 0;
	int rank = 0;
	TaskVector error;  ///< P - Pd (theta wrapped)
	TaskMatrix L;  ///< interaction matrix used, eq. (1), (23)
	TaskJacobian<N> H;	///< L J, eq. (3)
	TaskVector e1;	///< C (P - Pd) = W H+ (P - Pd), rank rows, eq. (4)
	Vector primary = Vector::Zero();  ///< W+ e1 = H+ (P - Pd)
	Matrix WpW = Matrix::Zero();  ///< projector onto the row space of H
	Matrix I_WpW = Matrix::Identity();	///< I - W+W, onto Ker H
	/// The projector of the secondary terms: I - W+W, or the large operator
	/// (sigma its switch, 0 when P = I - W+W).
	Matrix P = Matrix::Identity();
	double sigma = 0.0;
	CostValueTpl<N> cost;  ///< h_s, g_s, d(g_s)/dt
	Vector e = Vector::Zero();	///< eq. (5)
	TaskVector target_motion;  ///< d(P - Pd)/dt not caused by the robot
	double lambda = 0.0;
	Vector q2 = Vector::Zero();	 ///< secondary = marey: Marey's term
	/// limits = sns: the frame's box and the SNS outcome (task_scale = 1
	/// otherwise).
	VelocityBoxTpl<N> bounds;
	double task_scale = 1.0;
	double secondary_scale = 1.0;
	std::uint8_t saturated = 0;	 ///< bit i: joint i at an SNS bound
	/// limits = moveit_servo: J's condition number (NaN otherwise), the
	/// scale it gave qdot, and the joints halted (bit i).
	double condition_number = std::numeric_limits<double>::quiet_NaN();
	double singularity_scale = 1.0;
	std::uint8_t halted = 0;
	Vector qdot = Vector::Zero();  ///< eq. (6), with the strategies above
	/// The factor that brought qdot within the rate limits (1: it was).
	double rate_scale = 1.0;
	/// Not ok: qdot is zero, `failure` names the offending quantity (a
	/// static string) and the fields above are those of the failed step.
	StepStatus status = StepStatus::Ok;
	const char* failure = "";
};
using StepReport = StepReportTpl<kDefaultJoints>;

/// Throws std::invalid_argument naming the first parameter out of its range
/// (the ranges of the [controller] and [kalman] sections, limits finite with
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
	/// limits = sns: r_.qdot within this frame's bounds (r_.bounds).
	void limitBySns(const Robot& robot);
	/// limits = moveit_servo: r_.qdot scaled by J's condition number.
	void scaleForSingularity(const Robot& robot);
	/// limits = moveit_servo: the joints heading into their margins halted.
	void haltAtJointLimits(const Robot& robot);
	/// r_.qdot within the rate limits; the failure, or nullptr.
	const char* boundRates();
	/// The failed step's report: zero rates, and no previous step for the
	/// target-motion measurement.
	const Report& fail(StepStatus status, const char* what);

	Params p_;
	Limits limits_;
	Bounds bounds_;
	SecondaryTaskTpl<N> secondary_;
	SecondaryProjector projector_;
	SnsSolverTpl<N> sns_;
	TargetMotionKalman kalman_;
	Report r_;

	// Workspace. basis_ is orthogonal, its first rank columns span the row
	// space of H (W = their transpose), the others Ker H.
	Eigen::JacobiSVD<TaskJacobian<N>> svd_;
	Matrix basis_ = Matrix::Identity();
	Eigen::Matrix<double, N, Eigen::Dynamic, 0, N, kMaxRows> Hpinv_;
	TaskVector measurement_;
	typename SnsSolverTpl<N>::RowMatrix sns_A_;
	typename SnsSolverTpl<N>::RowVector sns_y_;

	// The previous step, for the target-motion measurement.
	bool has_previous_ = false;
	double t_prev_ = 0.0;
	TaskVector error_prev_;
	TaskJacobian<N> H_prev_;
	Vector qdot_prev_ = Vector::Zero();
	/// limits = moveit_servo: the last step's condition number (NaN: none).
	double condition_prev_ = std::numeric_limits<double>::quiet_NaN();
};
/// The controller of kDefaultJoints joints (the paper's gantry has 6).
using TaskFunctionController = TaskFunctionControllerTpl<kDefaultJoints>;

}  // namespace tfservo::control
