#pragma once
/// What the controller believes of the robot, apart from the truth the
/// robot moves and the camera renders: its joints read through encoders
/// with a bias and Gaussian noise ([robot] joint_encoder_bias,
/// joint_encoder_noise), and its camera mount with an error
/// (controller_mount_error_*). The loop reads the true kinematics for the
/// scene and these for the controller.

#include <tfservo/robot/Robot.h>
#include <tfservo/robot/RobotOptions.h>

#include <cstdint>
#include <random>

namespace tfservo::robot
{
/// The twist transform of a frame change: a twist (v, omega) of a body
/// expressed in frame a, expressed in frame b, for b_M_a the pose of a in b.
Matrix6d twistTransform(const Eigen::Isometry3d& b_M_a);

class ControllerBelief
{
   public:
	/// `seed` is the run's ([experiment] seed): the noise has a stream of
	/// its own, so that turning it on leaves the other draws unchanged.
	ControllerBelief(const RobotOptions& options, std::uint64_t seed);

	/// Whether the controller's model is the truth: then readJoints(q) is q
	/// and kinematics() the true ones, untouched.
	bool exact() const { return !encoder_errors_ && !mount_error_; }

	/// q as the controller reads it: q + bias + a new noise draw per call
	/// (per joint, N(0, sd^2)). Valid until the next call. Allocation-free.
	const JointVectorX& readJoints(const JointVectorX& q);

	/// The kinematics the controller believes at its reading q_read of the
	/// true `truth` (at the robot's q): the model's at q_read, and the camera
	/// Jacobian in the camera frame it believes, twistTransform(E^-1) J for
	/// the mount error E. fMc stays the truth's (the scene's). Valid until
	/// the next call. Allocation-free.
	const RobotKinematics& kinematics(
		Robot& robot, const JointVectorX& q_read, const RobotKinematics& truth, SingularityMeasure measure,
		bool gradient);

   private:
	JointVectorX bias_, sd_, q_read_;
	bool encoder_errors_, mount_error_;
	Matrix6d believed_from_true_;
	std::mt19937_64 noise_;
	std::normal_distribution<double> unit_{0.0, 1.0};
	RobotKinematics believed_;
	ArmJacobian J_true_;
};

}  // namespace tfservo::robot
