#pragma once
/// The task-function control law of eq. (2)-(6), expressed in joint space:
///   Pdot = H qdot                             eq. (2)
///   H = L J                                   eq. (3)
///   e1 = C (P - Pd),  C = W H+                eq. (4)
///   e = W+ e1 + (I - W+W) g_s                 eq. (5)
///   qdot = -lambda e - W+ d(e1)/dt_hat - (I - W+W) d(g_s)/dt   eq. (6)
/// W is an r x 6 matrix with orthonormal rows spanning the row space of H
/// (r = rank, relative threshold), so that Ker W = Ker H, W+ = W^T, W+W is
/// the orthogonal projector onto the row space of H and W+ e1 = H+ (P - Pd).
/// When H certainly has full row rank m (a cheap bound on its condition
/// number, the usual case), W = Q_m^T from the Householder QR of
/// H^T = Q [R; 0] and H+ = Q_m R^-T; otherwise W = V_r^T, the right singular
/// vectors of H for its r non-zero singular values (SVD). When the task
/// constrains all 6 joints, I - W+W = 0 exactly and the secondary task has
/// no effect.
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
///   within the bounds, unchanged.
///
/// A step allocates nothing: every matrix is fixed-size (at most 8 rows)
/// and lives in the controller's workspace (the StepReport).

#include <tfservo/core/enum_names.h>
#include <tfservo/control/TargetMotionKalman.h>
#include <tfservo/control/features.h>
#include <tfservo/control/marey.h>
#include <tfservo/control/projection.h>
#include <tfservo/control/secondary.h>
#include <tfservo/control/sns.h>
#include <tfservo/core/joints.h>

#include <Eigen/SVD>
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
constexpr std::array<EnumName<InteractionMode>, 3> enumNames(InteractionMode) { return {{{InteractionMode::Desired, "desired"}, {InteractionMode::Current, "current"}, {InteractionMode::Mean, "mean"}}}; }

/// Which depth (point) or plane (line) the interaction matrix uses.
enum class DepthSource
{
	/// ControllerParams::depth_m, for the current and the desired pose; a
	/// line is assumed in the fronto-parallel plane Z = depth_m.
	Config,
	/// The scene's true values carried by each Feature (the simulator's).
	True
};
constexpr std::array<EnumName<DepthSource>, 2> enumNames(DepthSource) { return {{{DepthSource::Config, "config"}, {DepthSource::True, "true"}}}; }

enum class GainMode
{
	Constant,  ///< lambda
	/// ViSP's vpAdaptiveGain: lambda(x) = a exp(-b x) + c with
	/// a = lambda_at_zero - lambda_at_infinity, b = lambda_slope_at_zero / a,
	/// c = lambda_at_infinity and x = |W+ e1|_inf.
	Adaptive
};
constexpr std::array<EnumName<GainMode>, 2> enumNames(GainMode) { return {{{GainMode::Constant, "constant"}, {GainMode::Adaptive, "adaptive"}}}; }

enum class TargetMotion
{
	None,  ///< static scene: d(e1)/dt_hat = 0
	Kalman	///< TargetMotionKalman (section 4.2)
};
constexpr std::array<EnumName<TargetMotion>, 2> enumNames(TargetMotion) { return {{{TargetMotion::None, "none"}, {TargetMotion::Kalman, "kalman"}}}; }
using tfservo::toString;

struct ControllerParams
{
	GainMode gain = GainMode::Constant;
	double lambda = 0.5;  ///< 1/s
	double lambda_at_zero = 1.0;
	double lambda_at_infinity = 0.3;
	double lambda_slope_at_zero = 10.0;
	InteractionMode interaction = InteractionMode::Desired;
	double depth_m = 2.0;  ///< paper: 2 m assumed, about 1 m true
	DepthSource depth_source = DepthSource::Config;
	SecondaryParams secondary;
	TargetMotion target_motion = TargetMotion::None;
	/// A singular value of H counts when it exceeds this fraction of the
	/// largest one (vpServo uses 1e-6).
	double rank_threshold = 1e-6;
	Projection projection = Projection::Classic;
	LargeProjectionParams large;
	MareyParams marey;	///< secondary.joint = marey
	LimitMode limits = LimitMode::Soft;
	SnsParams sns;	///< limits = sns

	/// The gain for a primary-task correction W+ e1.
	double gainFor(const Vector6d& primary) const;
};

/// The redundancy strategy in words: the secondary word, then "+ large"
/// and "+ sns" when set (e.g. "thresholds", "marey + large", "none + sns").
std::string strategyName(const ControllerParams& p);

/// The robot's speed limits and the control period, for limits = sns.
struct MotionBounds
{
	Vector6d dq_max = Vector6d::Constant(std::numeric_limits<double>::infinity());
	double period_s = 0.04;	 ///< T: the command holds for one period
};

/// What the robot model supplies at each step.
struct RobotState
{
	Vector6d q = Vector6d::Zero();
	/// The joint velocity the robot executed over the last period (the last
	/// command as applied; 0 at rest): limits = sns bounds the change.
	Vector6d qdot = Vector6d::Zero();
	Matrix6d J = Matrix6d::Identity();	///< camera Jacobian, twist (v, omega)
	double det_J = 1.0;	 ///< det J(q)
	Vector6d ddet_dq = Vector6d::Zero();  ///< d(det J)/dq
};

/// Everything one step computed.
struct StepReport
{
	int rows = 0;
	int rank = 0;
	TaskVector error;  ///< P - Pd (theta wrapped)
	TaskMatrix L;  ///< interaction matrix used, eq. (1), (23)
	TaskMatrix H;  ///< L J, eq. (3)
	TaskVector e1;	///< C (P - Pd) = W H+ (P - Pd), rank rows, eq. (4)
	Vector6d primary = Vector6d::Zero();  ///< W+ e1 = H+ (P - Pd)
	Matrix6d WpW = Matrix6d::Zero();  ///< projector onto the row space of H
	Matrix6d I_WpW = Matrix6d::Identity();	///< I - W+W, onto Ker H
	/// The projector of the secondary terms: I - W+W, or the large operator
	/// (sigma its switch, 0 when P = I - W+W).
	Matrix6d P = Matrix6d::Identity();
	double sigma = 0.0;
	CostValue cost;	 ///< h_s, g_s, d(g_s)/dt
	Vector6d e = Vector6d::Zero();	///< eq. (5)
	TaskVector target_motion;  ///< d(P - Pd)/dt not caused by the robot
	double lambda = 0.0;
	Vector6d q2 = Vector6d::Zero();	 ///< secondary = marey: Marey's term
	/// limits = sns: the frame's box and the SNS outcome (task_scale = 1
	/// otherwise).
	VelocityBox bounds;
	double task_scale = 1.0;
	double secondary_scale = 1.0;
	std::uint8_t saturated = 0;
	Vector6d qdot = Vector6d::Zero();  ///< eq. (6), with the strategies above
};

class TaskFunctionController
{
   public:
	TaskFunctionController(
		const ControllerParams& params, const JointLimits& limits,
		const KalmanParams& kalman = {}, const MotionBounds& bounds = {});

	/// Start of a run: the velocity specification's (q0, t0) and a fresh
	/// target-motion filter.
	void reset(const Vector6d& q0, double t0);

	/// One control iteration at time t (s).
	const StepReport& step(const Task& task, const RobotState& robot, double t);

	const StepReport& report() const { return r_; }
	const ControllerParams& params() const { return p_; }

	/// The interaction matrix of `task` as this controller evaluates it.
	void interaction(const Task& task, TaskMatrix& L) const;

   private:
	/// limits = sns: r_.qdot within this frame's bounds (r_.bounds).
	void limitBySns(const RobotState& robot);

	ControllerParams p_;
	JointLimits limits_;
	MotionBounds bounds_;
	SecondaryTask secondary_;
	SecondaryProjector projector_;
	SnsSolver sns_;
	TargetMotionKalman kalman_;
	StepReport r_;

	// Workspace. basis_ is orthogonal, its first rank columns span the row
	// space of H (W = their transpose), the others Ker H.
	Eigen::JacobiSVD<TaskMatrix> svd_;
	Matrix6d basis_ = Matrix6d::Identity();
	Eigen::Matrix<double, 6, Eigen::Dynamic, 0, 6, kMaxRows> Hpinv_;
	TaskVector measurement_;
	SnsSolver::RowMatrix sns_A_;
	SnsSolver::RowVector sns_y_;

	// The previous step, for the target-motion measurement.
	bool has_previous_ = false;
	double t_prev_ = 0.0;
	TaskVector error_prev_;
	TaskMatrix H_prev_;
	Vector6d qdot_prev_ = Vector6d::Zero();
};

}  // namespace tfservo::control
