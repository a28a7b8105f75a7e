#pragma once
/// What the [robot] section describes: which robot (the Afma6 gantry, or a
/// serial arm of the user's URDF file), its joint space (limits, start,
/// speed limits, per joint in SI), its camera mount, its limit policy and
/// servo model. The INI schema is robotSchema() of tfservo/robot/RobotSchema.h:
/// it loads the URDF chain as it reads the section, so that the joint keys
/// are read in the robot's units (m for a prismatic joint, deg for a
/// revolute one) and the URDF's <limit>s are their defaults.

#include <tfservo/core/joints.h>
#include <tfservo/robot/GantryOptions.h>
#include <tfservo/robot/UrdfChain.h>
#include <tfservo/robot/joint_stepping.h>

#include <memory>
#include <string>

namespace tfservo::robot
{
enum class RobotModel
{
	Afma6,	///< the paper's gantry (Gantry)
	Urdf  ///< a serial arm from a URDF file (UrdfArm)
};
constexpr EnumTable<RobotModel, 2> enumNames(RobotModel)
{
	return {{{RobotModel::Afma6, "afma6"}, {RobotModel::Urdf, "urdf"}}};
}

struct RobotOptions
{
	RobotModel model = RobotModel::Afma6;
	/// model = urdf: the file as the INI names it, where it was found, and
	/// the chain between base_link and camera_link loaded from it.
	std::string urdf_file;
	std::string urdf_path;
	std::string base_link = "base_link";
	std::string camera_link = "camera_link";
	std::shared_ptr<const UrdfChain> chain;

	/// The joint space, sized by the robot's joint count.
	JointUnits units = kGantryUnits;
	JointLimitsX limits;
	JointVectorX q_init, dq_max;
	/// Flange (afma6) or camera_link (urdf) -> camera, R = Rx Ry Rz.
	Eigen::Vector3d camera_mount_rxyz_rad, camera_mount_t_m;
	/// What the controller believes, apart from the truth the robot moves:
	/// the mount composed with this error (R = Rx Ry Rz, then t, in the
	/// camera frame), and each joint read with a constant bias plus
	/// Gaussian noise of sd joint_encoder_noise (SI).
	Eigen::Vector3d controller_mount_error_rxyz_rad = Eigen::Vector3d::Zero();
	Eigen::Vector3d controller_mount_error_t_m = Eigen::Vector3d::Zero();
	JointVectorX joint_encoder_noise, joint_encoder_bias;
	JointLimitPolicy on_joint_limit = JointLimitPolicy::Stop;
	ServoModel servo = ServoModel::Ideal;
	/// servo = dynamic: each joint's velocity-loop bandwidth (Hz) and drive
	/// limit (N or N m; urdf: its <limit> effort), the drives' period (s),
	/// gravity in the base frame (afma6: z down; urdf: z up).
	JointVectorX dynamic_bandwidth_hz, dynamic_effort_max;
	double dynamic_substep_s = 0.001;
	Eigen::Vector3d dynamic_gravity_mps2;
	/// model = afma6: the gantry's own keys (its geometry, its bodies'
	/// masses); its joint space, mount, policy and servo are the members
	/// above.
	GantryOptions afma6;

	/// The gantry's defaults (Table 1 of the paper).
	RobotOptions();

	int joints() const { return static_cast<int>(q_init.size()); }
	/// The camera in the flange or camera_link frame.
	Eigen::Isometry3d cameraMount() const;
	/// The camera the controller believes in, in the true camera's frame.
	Eigen::Isometry3d controllerMountError() const;
	bool controllerMountDiffers() const;
	bool encoderErrors() const;
	/// model = afma6: the Gantry's options.
	GantryOptions gantry() const;
	/// servo = dynamic: the drives.
	DriveSettings<Eigen::Dynamic> drives() const;
	/// Joint i's name: the URDF's, or "axis i+1" for the gantry.
	std::string jointName(int i) const;
	/// The joint space of `chain`: its units, its <limit>s (position,
	/// velocity, effort), the middle of each range as the start (0 for a
	/// continuous joint); the camera at camera_link; gravity along -z.
	void adoptChain(std::shared_ptr<const UrdfChain> chain);
};

}  // namespace tfservo::robot
