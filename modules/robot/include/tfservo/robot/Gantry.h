#pragma once
/// The simulated Afma6-type gantry: a Simbody multibody model (3 Slider +
/// 3 Pin mobilizers) driven like an industrial velocity-controlled robot,
/// once per frame period. Simbody types stay behind the pimpl so that users
/// of this header need only Eigen.

#include <tfservo/robot/GantryOptions.h>
#include <tfservo/robot/chain_gradients.h>
#include <tfservo/robot/joint_stepping.h>

#include <memory>

namespace tfservo::robot
{
/// The gantry's kinematics at one joint position, all from the Simbody
/// model's realized mobilizer frames (one call, one Jacobian).
struct KinematicSnapshot
{
	Eigen::Isometry3d fMc = Eigen::Isometry3d::Identity();	///< base -> camera
	/// Camera twist (v, omega) in the camera frame, v first, per joint rate.
	Matrix6d J = Matrix6d::Identity();
	double det_J = 1.0;
	Vector6d ddet_dq = Vector6d::Zero();  ///< d(det J)/dq, valid at det J = 0
};

class Gantry
{
   public:
	explicit Gantry(const GantryOptions& options);
	~Gantry();
	Gantry(Gantry&&) noexcept;
	Gantry& operator=(Gantry&&) noexcept;

	const GantryOptions& options() const;
	const GantryGeometry& geometry() const;

	/// Back to q_init, at rest, not halted, time 0.
	void reset();
	/// Places the robot at rest at q (not halted, time unchanged); throws
	/// std::invalid_argument outside the joint limits.
	void setJointPositions(const Vector6d& q);

	const Vector6d& jointPositions() const;
	/// Joint rates at the end of the last step (m/s, rad/s).
	Vector6d jointVelocities() const;
	double time() const;
	bool halted() const;

	/// fMc, J, det J and d(det J)/dq at the current joint position, from the
	/// Simbody model's mobilizer frames; what the loop reads once per frame.
	/// Without `determinant_gradient` ddet_dq is left zero: its 15 6x6
	/// determinants are a fifth of a projection-mode frame, and only the
	/// singularity cost (singularity_K > 0) reads them. Allocation-free.
	KinematicSnapshot kinematics(bool determinant_gradient = true) const;
	/// The kinematics at q, which the gantry is not at (it does not move; q
	/// need not be within the limits), by the closed form of the same
	/// geometry (afma6_closed_form.h): a controller's own model, at a fifth
	/// of the cost of realizing the Simbody model there. Allocation-free.
	KinematicSnapshot kinematicsAt(const Vector6d& q, bool determinant_gradient) const;
	/// kinematics().fMc alone.
	Eigen::Isometry3d cameraPose() const;
	/// kinematics().J alone (no determinant gradient). Allocation-free.
	Matrix6d cameraJacobian() const;

	/// Applies qdot_cmd for dt seconds: velocity saturation, the servo model,
	/// and the hard stops (no joint ever leaves [q_min, q_max]).
	StepReport step(const Vector6d& qdot_cmd, double dt);

   private:
	struct Impl;
	std::unique_ptr<Impl> impl_;
};

}  // namespace tfservo::robot
