#include "tfservo/robot/RobotOptions.h"

#include <tfservo/core/units.h>
#include <tfservo/robot/UrdfArm.h>
#include <tfservo/robot/afma6_closed_form.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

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

std::string RobotOptions::description() const
{
	if (model == RobotModel::Afma6) return "Afma6 gantry";
	return urdf_path + ", " + base_link + " -> " + camera_link + ", " + std::to_string(joints()) + " joints";
}

bool RobotOptions::fromUrdf() const { return model == RobotModel::Urdf; }

std::optional<std::string> RobotOptions::recordedName() const
{
	if (model == RobotModel::Afma6) return std::nullopt;
	return urdf_file;
}

std::string RobotOptions::displayText(const JointVectorX& q) const
{
	const JointVectorX d = units.toDisplay(q);
	std::string text;
	if (model == RobotModel::Afma6 && d.size() == kGantryJoints)
	{
		for (int i = 0; i < d.size(); ++i)
		{
			char whole[400];  // %.0f of the largest double: 309 digits
			std::snprintf(whole, sizeof(whole), "%.0f", d[i]);
			text += std::string(i == 3 ? " mm, " : i ? " " : "") + whole;
		}
		return text + " deg";
	}
	for (int i = 0; i < d.size(); ++i)
		text += (i ? " " : "") + formatDouble(std::round(d[i])) + " " + units.displayName(i);
	return text;
}

bool RobotOptions::jacobianIsSquare() const { return joints() == ArmJacobian::RowsAtCompileTime; }

std::optional<ClosedFormDeterminant> RobotOptions::closedFormDeterminant(const JointVectorX& q) const
{
	if (model != RobotModel::Afma6) return std::nullopt;
	return ClosedFormDeterminant{"cos q5", afma6::jacobianDeterminant(Vector6d(q))};
}

std::optional<SingularJoint> RobotOptions::singularJoint() const
{
	if (model != RobotModel::Afma6) return std::nullopt;
	return SingularJoint{4, M_PI / 2};	// q5: det J = cos q5
}

std::optional<Eigen::AlignedBox3d> RobotOptions::workspaceBox(double rho) const
{
	if (model != RobotModel::Afma6) return std::nullopt;
	return Eigen::AlignedBox3d(limits.activationMin(rho).head<3>(), limits.activationMax(rho).head<3>());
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
		const bool prismatic = j.type == UrdfJointType::Prismatic;
		if (prismatic) units.prismatic_mask |= static_cast<std::uint8_t>(1u << i);
		// A revolute joint's radians as the file's degrees give them back: a
		// URDF's -1.7628 rad is no double's degrees times pi / 180, and
		// effective.ini, written in degrees, would reload it an ulp away.
		const auto inFileUnits = [&](double si) { return prismatic ? si : radiansFromDegrees(degreesFromRadians(si)); };
		limits.q_min[i] = inFileUnits(j.lower);
		limits.q_max[i] = inFileUnits(j.upper);
		q_init[i] = std::isfinite(j.lower) && std::isfinite(j.upper)
						? inFileUnits(0.5 * (limits.q_min[i] + limits.q_max[i]))
						: 0.0;
		// A URDF's velocity of 0 or less gives none: [robot] dq_max must
		// (robotSchema's check), NaN until it does.
		dq_max[i] = j.velocity > 0 ? inFileUnits(j.velocity) : std::numeric_limits<double>::quiet_NaN();
		// Its effort likewise: 0 is none, which servo = dynamic refuses.
		dynamic_effort_max[i] = std::max(j.effort, 0.0);
	}
	camera_mount_rxyz_rad.setZero();
	camera_mount_t_m.setZero();
	dynamic_gravity_mps2 = kArmGravity_mps2;
}

}  // namespace tfservo::robot
