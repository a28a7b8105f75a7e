#pragma once
/// What a controller step takes (RobotStateTpl, MotionBoundsTpl) and gives
/// (StepReportTpl), apart from the controller so that the components it is
/// composed of (velocity_terms.h, limit_policies.h) read and write the same
/// report.

#include <tfservo/control/features.h>
#include <tfservo/control/secondary.h>
#include <tfservo/control/sns.h>
#include <tfservo/core/enum_names.h>
#include <tfservo/core/joints.h>

#include <cstdint>
#include <limits>

namespace tfservo::control
{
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
using tfservo::toString;

/// A joint rate (m/s or rad/s) that no robot commands: with no rate limit
/// known, a result beyond it is a numerical failure, not a command.
constexpr double kMaxJointRate = 1e6;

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

}  // namespace tfservo::control
