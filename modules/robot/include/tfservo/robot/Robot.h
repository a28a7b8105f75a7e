#pragma once
/// The robot as the closed loop sees it, whatever it is (the Afma6 gantry,
/// a URDF arm): N joints within limits, its kinematics at the current
/// joint position (base -> camera pose, camera Jacobian, the singularity
/// measure and its gradient), and a velocity-controlled step with
/// saturation and hard stops. Joint vectors are sized at run time
/// (JointVectorX, no heap), so one loop serves every robot.

#include <tfservo/core/SingularityMeasure.h>
#include <tfservo/core/joints.h>
#include <tfservo/robot/RobotOptions.h>
#include <tfservo/robot/chain_gradients.h>
#include <tfservo/robot/joint_stepping.h>

#include <limits>
#include <memory>

namespace tfservo::robot
{
/// The kinematics at one joint position, sized by the robot.
struct RobotKinematics
{
	Eigen::Isometry3d fMc = Eigen::Isometry3d::Identity();	///< base -> camera
	/// Camera twist (v, omega) in the camera frame, v first, per joint rate (6 x N).
	ArmJacobian J;
	/// det J (N = 6; NaN otherwise).
	double det_J = std::numeric_limits<double>::quiet_NaN();
	/// The measure asked for and its gradient (empty when not asked).
	double singularity = std::numeric_limits<double>::quiet_NaN();
	JointVectorX dsingularity_dq;
};

class Robot
{
   public:
	virtual ~Robot() = default;

	int joints() const { return static_cast<int>(jointPositions().size()); }
	/// Back to q_init, at rest, not halted, time 0.
	virtual void reset() = 0;
	/// Places the robot at rest at q (not halted, time unchanged); throws
	/// std::invalid_argument for a q of the wrong size or outside the limits.
	virtual void setJointPositions(const JointVectorX& q) = 0;
	virtual const JointVectorX& jointPositions() const = 0;
	/// on_joint_limit = stop has halted the robot at a hard stop.
	virtual bool halted() const = 0;
	/// At the current joint position; the gradient only with `gradient`
	/// (the singularity cost reads it). Allocation-free.
	virtual RobotKinematics kinematics(SingularityMeasure measure, bool gradient) = 0;
	/// kinematics() of the model at q, where the robot is not (it does not
	/// move): what a controller that reads its joints wrong believes. q has
	/// the robot's size and need not be within the limits. Allocation-free.
	virtual RobotKinematics kinematicsAt(const JointVectorX& q, SingularityMeasure measure, bool gradient) = 0;
	/// Applies qdot_cmd for dt seconds: velocity saturation, the servo
	/// model, the hard stops (no joint ever leaves [q_min, q_max]).
	virtual StepReportX step(const JointVectorX& qdot_cmd, double dt) = 0;
};

/// The robot `options` describe: model = afma6 the Gantry, model = urdf the
/// arm of options.chain. Throws std::invalid_argument for servo = dynamic
/// with an arm whose bodies lack inertials or whose drives lack limits.
std::unique_ptr<Robot> makeRobot(const RobotOptions& options);

/// det J and d(det J)/dq as the measure asked for: det itself, or the
/// manipulability of a square J, |det J| with gradient sign(det J) d(det J)/dq
/// (+ at det J = 0, the side det's own cost pushes to).
void singularityFromDeterminant(
	SingularityMeasure measure, double det_J, const JointVectorX& ddet_dq, RobotKinematics& k);

}  // namespace tfservo::robot
