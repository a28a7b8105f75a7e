#pragma once
/// A serial arm of 6 or 7 joints described by a URDF file (UrdfChain), as a
/// Simbody multibody model: revolute and continuous joints as Pin
/// mobilizers, prismatic ones as Sliders, fixed joints merged into the
/// bodies. Simbody types stay behind the pimpl so that users of this header
/// need only Eigen.

#include <tfservo/robot/UrdfChain.h>
#include <tfservo/robot/chain_gradients.h>
#include <tfservo/robot/joint_stepping.h>

#include <limits>
#include <memory>
#include <vector>

namespace tfservo::robot
{
/// Gravity in an arm's base frame by default: URDF bases have z up.
inline const Eigen::Vector3d kArmGravity_mps2{0, 0, -9.81};

/// The arm's kinematics at one joint position, all from the Simbody
/// model's realized mobilizer frames.
struct ArmKinematics
{
	Eigen::Isometry3d fMc = Eigen::Isometry3d::Identity();	///< base -> camera
	/// Camera twist (v, omega) in the camera frame, v first, per joint rate
	/// (6 x N), as KinematicSnapshot::J.
	ArmJacobian J;
	/// Manipulability sqrt(det(J J^T)) and its gradient (chainManipulability:
	/// finite, an ascent direction, at a singular q).
	double manipulability = 0;
	ArmVector dmanipulability_dq;
	/// det J and d(det J)/dq, N = 6 only (NaN and empty for N = 7).
	double det_J = std::numeric_limits<double>::quiet_NaN();
	ArmVector ddet_dq;
};

class UrdfArm
{
   public:
	/// The camera frame is camera_link composed with `camera_mount`;
	/// `gravity_mps2` (in the base frame) is what the drives of stepDynamic
	/// work against. Throws std::invalid_argument for a chain of other than
	/// 6 or 7 joints.
	explicit UrdfArm(
		UrdfChain chain, const Eigen::Isometry3d& camera_mount = Eigen::Isometry3d::Identity(),
		const Eigen::Vector3d& gravity_mps2 = kArmGravity_mps2);
	~UrdfArm();
	UrdfArm(UrdfArm&&) noexcept;
	UrdfArm& operator=(UrdfArm&&) noexcept;

	int jointCount() const;
	const UrdfChain& chain() const;
	const Eigen::Isometry3d& cameraMount() const;

	/// fMc, J, the manipulability and its gradient (and, N = 6, det J and
	/// its gradient) at q, any q (the limits are the stepping's business):
	/// the model's state is set to q and realized. Without `gradients` the
	/// gradients are left empty. Allocation-free; throws
	/// std::invalid_argument for a q of the wrong size or not finite.
	ArmKinematics kinematics(const ArmVector& q, bool gradients = true);

	/// The base -> body frame of every body at q, the bodies of
	/// UrdfVisual::body: [0] the ground (identity), [j] the child of moving
	/// joint j (its URDF link frame), from the same realized state as
	/// kinematics(). For drawing: it allocates. Throws as kinematics().
	std::vector<Eigen::Isometry3d> bodyPoses(const ArmVector& q);

	/// servo = dynamic: the arm at rest at q, the drives idle, time 0.
	/// Throws as kinematics().
	void placeAtRest(const ArmVector& q);
	/// servo = dynamic: qdot_cmd (already saturated) for dt seconds from
	/// the state of the last step or placeAtRest, under Simbody's forward
	/// dynamics with the URDF's inertials, the drives' velocity loops and
	/// the hard stops (HardStops::apply after each substep).
	void stepDynamic(
		const DriveSettings<Eigen::Dynamic>& drive, const JointLimitsX& limits, JointLimitPolicy policy,
		HardStops& stops, const ArmVector& qdot_cmd, double dt, StepReportX& report);
	/// The joint state of the last placeAtRest or stepDynamic.
	const ArmVector& drivenPositions() const;
	const ArmVector& drivenVelocities() const;

   private:
	struct Impl;
	std::unique_ptr<Impl> impl_;
};

}  // namespace tfservo::robot
