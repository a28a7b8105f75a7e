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

#include <Eigen/Geometry>

#include <memory>
#include <optional>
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

/// A joint value at which a robot is singular whatever its other joints.
struct SingularJoint
{
	int joint = 0;	///< from 0
	double q = 0;  ///< SI
};

/// det J by a formula of its own, beside the model's.
struct ClosedFormDeterminant
{
	std::string formula;  ///< in words, as the commands print it: "cos q5"
	double value = 0;
};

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

	// What the modules above ask of the robot's kind, answered here so that
	// none of them tests `model`: a robot of another kind answers each.

	/// The robot in one line: "Afma6 gantry", or an arm's file, links and
	/// joint count ("ur5e.urdf, base_link -> tool0, 6 joints").
	std::string description() const;
	/// Whether urdf_file, base_link and camera_link describe the robot.
	bool fromUrdf() const;
	/// The name summaries and reports give the robot: the URDF file as the
	/// INI names it; none for the gantry, the paper's robot, whose records
	/// keep the bytes they had before there were arms.
	std::optional<std::string> recordedName() const;
	/// q (SI) in mm and deg as the commands print it: the gantry's as the
	/// paper writes it, "599 -117 -395 mm, 4 9 -43 deg"; another robot's
	/// joint by joint, "12 deg -40 deg ...".
	std::string displayText(const JointVectorX& q) const;
	/// The camera Jacobian (6 x N) is square: det J, and singularity_measure
	/// = det, exist (N = 6).
	bool jacobianIsSquare() const;
	/// det J at q by the robot's closed form (the gantry: cos q5, whatever
	/// its geometry and mount); none for an arm.
	std::optional<ClosedFormDeterminant> closedFormDeterminant(const JointVectorX& q) const;
	/// The joint value at which the robot is singular whatever its other
	/// joints, the centre of a band of starts near the singularity: the
	/// gantry's wrist at q5 = 90 deg (det J = cos q5; -90 deg is outside
	/// Table 1's limits); none for an arm (its singular set has no closed
	/// form).
	std::optional<SingularJoint> singularJoint() const;
	/// The box of the base frame that the robot's Cartesian slides sweep
	/// within their limits, each range shrunk by rho of itself at both ends
	/// (eq. 15's activation thresholds; 0: the limits): what the 3D scene
	/// draws of the gantry, whose q1..q3 move its carriage along the base's
	/// x, y, z. None for an arm, which the scene draws by its links (`chain`).
	std::optional<Eigen::AlignedBox3d> workspaceBox(double rho = 0) const;
	/// The joint space of `chain`: its units, its <limit>s (position,
	/// velocity, effort), the middle of each range as the start (0 for a
	/// continuous joint); the camera at camera_link; gravity along -z.
	void adoptChain(std::shared_ptr<const UrdfChain> chain);
};

}  // namespace tfservo::robot
