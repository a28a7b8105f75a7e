#include "tfservo/robot/ControllerBelief.h"

#include <tfservo/core/random.h>

namespace tfservo::robot
{
Matrix6d twistTransform(const Eigen::Isometry3d& b_M_a)
{
	const Eigen::Matrix3d R = b_M_a.linear();
	const Eigen::Vector3d t = b_M_a.translation();
	Eigen::Matrix3d t_cross;
	t_cross << 0, -t.z(), t.y(), t.z(), 0, -t.x(), -t.y(), t.x(), 0;
	Matrix6d V = Matrix6d::Zero();
	V.topLeftCorner<3, 3>() = R;
	V.topRightCorner<3, 3>() = t_cross * R;
	V.bottomRightCorner<3, 3>() = R;
	return V;
}

ControllerBelief::ControllerBelief(const RobotOptions& options, std::uint64_t seed)
	: bias_(options.joint_encoder_bias),
	  sd_(options.joint_encoder_noise),
	  q_read_(JointVectorX::Zero(options.joints())),
	  encoder_errors_(options.encoderErrors()),
	  mount_error_(options.controllerMountDiffers()),
	  believed_from_true_(twistTransform(options.controllerMountError().inverse())),
	  noise_(seededStream(seed, 0xe1u))
{}

const JointVectorX& ControllerBelief::readJoints(const JointVectorX& q)
{
	if (!encoder_errors_) return q;
	for (int i = 0; i < q.size(); ++i) q_read_[i] = q[i] + bias_[i] + (sd_[i] > 0 ? sd_[i] * unit_(noise_) : 0.0);
	return q_read_;
}

const RobotKinematics& ControllerBelief::kinematics(
	Robot& robot, const JointVectorX& q_read, const RobotKinematics& truth, SingularityMeasure measure, bool gradient)
{
	if (exact()) return truth;
	believed_ = encoder_errors_ ? robot.kinematicsAt(q_read, measure, gradient) : truth;
	believed_.fMc = truth.fMc;
	if (mount_error_)
	{
		J_true_ = believed_.J;
		believed_.J.noalias() = believed_from_true_ * J_true_;
	}
	return believed_;
}

}  // namespace tfservo::robot
