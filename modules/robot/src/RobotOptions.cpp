#include "tfservo/robot/RobotOptions.h"

#include <tfservo/robot/UrdfArm.h>

#include <cmath>

namespace tfservo::robot
{
RobotOptions::RobotOptions()
{
	limits = JointLimitsX(afma6.limits);
	q_init = afma6.q_init;
	dq_max = afma6.dq_max;
	camera_mount_rxyz_rad = afma6.camera_mount_rxyz_rad;
	camera_mount_t_m = afma6.camera_mount_t_m;
	on_joint_limit = afma6.on_joint_limit;
	servo = afma6.servo;
	dynamic_bandwidth_hz = afma6.dynamic_bandwidth_hz;
	dynamic_effort_max = afma6.dynamic_effort_max;
	dynamic_substep_s = afma6.dynamic_substep_s;
	dynamic_gravity_mps2 = afma6.dynamic_gravity_mps2;
	joint_encoder_noise = joint_encoder_bias = JointVectorX::Zero(q_init.size());
}

Eigen::Isometry3d RobotOptions::cameraMount() const
{
	return GantryGeometry::mountFromRxyz(camera_mount_rxyz_rad, camera_mount_t_m);
}

Eigen::Isometry3d RobotOptions::controllerMountError() const
{
	return GantryGeometry::mountFromRxyz(controller_mount_error_rxyz_rad, controller_mount_error_t_m);
}

bool RobotOptions::controllerMountDiffers() const
{
	return !controller_mount_error_rxyz_rad.isZero(0) || !controller_mount_error_t_m.isZero(0);
}

bool RobotOptions::encoderErrors() const { return !joint_encoder_noise.isZero(0) || !joint_encoder_bias.isZero(0); }

GantryOptions RobotOptions::gantry() const
{
	GantryOptions g = afma6;
	g.limits = JointLimits(limits);
	g.q_init = q_init;
	g.dq_max = dq_max;
	g.camera_mount_rxyz_rad = camera_mount_rxyz_rad;
	g.camera_mount_t_m = camera_mount_t_m;
	g.on_joint_limit = on_joint_limit;
	g.servo = servo;
	g.dynamic_bandwidth_hz = dynamic_bandwidth_hz;
	g.dynamic_effort_max = dynamic_effort_max;
	g.dynamic_substep_s = dynamic_substep_s;
	g.dynamic_gravity_mps2 = dynamic_gravity_mps2;
	return g;
}

DriveSettings<Eigen::Dynamic> RobotOptions::drives() const
{
	return {dynamic_bandwidth_hz, dynamic_effort_max, dynamic_substep_s};
}

std::string RobotOptions::jointName(int i) const
{
	if (chain) return chain->joints[static_cast<std::size_t>(i)].name;
	return "axis " + std::to_string(i + 1);
}

void RobotOptions::adoptChain(std::shared_ptr<const UrdfChain> c)
{
	chain = std::move(c);
	const int n = chain->jointCount();
	units = JointUnits{n, 0};
	limits.q_min.resize(n);
	limits.q_max.resize(n);
	q_init.resize(n);
	dq_max.resize(n);
	dynamic_effort_max.resize(n);
	joint_encoder_noise = joint_encoder_bias = JointVectorX::Zero(n);
	// The gantry's loops, whose default the shipped arms keep.
	dynamic_bandwidth_hz = JointVectorX::Constant(n, afma6.dynamic_bandwidth_hz[0]);
	for (int i = 0; i < n; ++i)
	{
		const UrdfJoint& j = chain->joints[static_cast<std::size_t>(i)];
		if (j.type == UrdfJointType::Prismatic) units.prismatic_mask |= static_cast<std::uint8_t>(1u << i);
		limits.q_min[i] = j.lower;
		limits.q_max[i] = j.upper;
		q_init[i] = std::isfinite(j.lower) && std::isfinite(j.upper) ? 0.5 * (j.lower + j.upper) : 0.0;
		// URDF's velocity 0 means "not given": no speed limit then.
		dq_max[i] = j.velocity > 0 ? j.velocity : std::numeric_limits<double>::infinity();
		// Its effort 0 likewise: servo = dynamic then wants dynamic_effort_max.
		dynamic_effort_max[i] = j.effort > 0 ? j.effort : std::numeric_limits<double>::infinity();
	}
	camera_mount_rxyz_rad.setZero();
	camera_mount_t_m.setZero();
	dynamic_gravity_mps2 = kArmGravity_mps2;
}

}  // namespace tfservo::robot
