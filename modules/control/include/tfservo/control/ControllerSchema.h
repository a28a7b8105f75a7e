#pragma once
/// The [controller] and [kalman] INI sections over the plain controller
/// parameters and KalmanParams that the (MRPT-free) controller takes; target
/// tfservo::control_config, kept apart so that the math never depends on MRPT.

#include <tfservo/config/Schema.h>
#include <tfservo/control/TargetMotionKalman.h>
#include <tfservo/control/TaskFunctionController.h>

namespace tfservo::control
{
/// The [controller] section: the controller's parameters for the robot's
/// joints. Its joint-space keys (sns_ddq_max, moveit_joint_limit_margins)
/// hold one number per joint in that joint's unit, so the robot's joints
/// are known before the section is read: construct the options from them.
struct ControllerOptions : ControllerParamsX
{
	JointUnits units = defaultJointUnits(kDefaultJoints);

	/// The defaults of the paper's robot (defaultJointUnits).
	ControllerOptions() = default;
	/// The defaults for a robot with these joints.
	explicit ControllerOptions(const JointUnits& joints) : ControllerParamsX(joints), units(joints) {}

	/// The controller's parameters, N = units.joints.
	template <int N>
	ControllerParamsTpl<N> forJoints() const
	{
		return ControllerParamsTpl<N>(static_cast<const ControllerParamsX&>(*this));
	}
};

const config::Schema<ControllerOptions>& controllerSchema();
const config::Schema<KalmanParams>& kalmanSchema();

/// For config::Loadable<ControllerOptions> and config::Loadable<KalmanParams>.
inline const config::Schema<ControllerOptions>& sectionSchema(const ControllerOptions*) { return controllerSchema(); }
inline const config::Schema<KalmanParams>& sectionSchema(const KalmanParams*) { return kalmanSchema(); }

}  // namespace tfservo::control
