/// The examples of CONTRIBUTING.md's recipes, each followed as the recipe
/// says and run through the real loop, so that a recipe gone stale fails.
///
/// "Add a robot": a 6-joint URDF arm needs no code. The toy arm
/// (tests/data/urdf/toy_arm.urdf), named by `[robot] model = urdf` in
/// tests/data/recipes/toy_arm_point.ini, runs the point task with features
/// from rendered images, under the ideal and the dynamic servo, and against
/// references that are not the code under test:
/// - it converges: status converged, the image error below the stop rule's
///   threshold;
/// - every frame's joints are within the URDF's <limit>s as urdfdom reads
///   them;
/// - the final camera pose (KDL's forward kinematics of the same file at the
///   final joints) projects the target (placed by KDL's start pose) onto the
///   desired image point, by the pinhole's closed form.

#include <tfservo/experiment/Experiment.h>
#include <tfservo/record/TraceReader.h>
#include <tfservo/test/kdl_model.h>

#include <urdf_parser/urdf_parser.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <vector>

#include "experiment_outcome.h"

using namespace tfservo;

namespace
{
const std::string kToyArm = TFSERVO_SOURCE_DIR "/tests/data/urdf/toy_arm.urdf";
const std::string kToyArmIni = TFSERVO_SOURCE_DIR "/tests/data/recipes/toy_arm_point.ini";

/// The moving joints' limits from base_link to camera_link, as urdfdom reads
/// the file (rad; the toy arm has revolute joints only).
struct UrdfLimits
{
	std::vector<double> lower, upper;
};

UrdfLimits urdfLimits(const std::string& file)
{
	const urdf::ModelInterfaceSharedPtr model = urdf::parseURDFFile(file);
	if (!model) throw std::runtime_error("urdfdom cannot read " + file);
	UrdfLimits lim;
	for (auto link = model->getLink("camera_link"); link->name != "base_link"; link = link->getParent())
		if (link->parent_joint->type != urdf::Joint::FIXED)
		{
			lim.lower.insert(lim.lower.begin(), link->parent_joint->limits->lower);
			lim.upper.insert(lim.upper.begin(), link->parent_joint->limits->upper);
		}
	return lim;
}

/// The target's projection (px) from the camera at joints q, by the pinhole:
/// the target point fixed in the base where the start's camera saw it.
Eigen::Vector2d projectionAt(const experiment::ExperimentConfig& c, test::KdlModel& kdl, const JointVectorX& q)
{
	Eigen::Matrix4d fMc_init, fMc;
	Eigen::MatrixXd J;
	kdl.at(c.robot.q_init, fMc_init, J);
	kdl.at(q, fMc, J);
	// pose_frame = camera_init: the INI's x y z in the start's camera frame.
	const Eigen::Vector3d point_in_base = Eigen::Isometry3d(fMc_init) * c.target.pose.head<3>();
	const Eigen::Vector3d P = Eigen::Isometry3d(fMc).inverse() * point_in_base;
	return {
		c.camera.intrinsics.cx + c.camera.intrinsics.fx * P.x() / P.z(),
		c.camera.intrinsics.cy + c.camera.intrinsics.fy * P.y() / P.z()};
}

void expectServoedInsideItsLimits(const std::string& servo)
{
	SCOPED_TRACE("servo = " + servo);
	const test::Outcome r = test::runExperiment(kToyArmIni, "toy_arm_" + servo, {"robot.servo=" + servo});
	const experiment::ExperimentConfig& c = r.config;
	// urdf_file = ../urdf/toy_arm.urdf resolves beside the INI file.
	EXPECT_TRUE(std::filesystem::equivalent(c.robot.urdf_path, kToyArm)) << c.robot.urdf_path;

	EXPECT_EQ(r.summary.status, RunStatus::Converged) << r.summary.error;
	EXPECT_LT(r.summary.final_err_px, c.experiment.stop_error_px);

	const UrdfLimits lim = urdfLimits(kToyArm);
	ASSERT_EQ(lim.lower.size(), 6u);
	ASSERT_EQ(c.robot.joints(), 6);
	const record::TraceReader trace((r.dir / "trace.csv").string());
	ASSERT_EQ(static_cast<int>(trace.rows()), r.summary.frames);
	for (std::size_t i = 0; i < 6; ++i)
		for (const double q : trace.column("q" + std::to_string(i + 1)))
		{
			EXPECT_GT(q, lim.lower[i]) << "joint " << i + 1;
			EXPECT_LT(q, lim.upper[i]) << "joint " << i + 1;
		}

	// desired = [0 0]: the image centre. The loop measured the point with the
	// AprilTag detector, whose centre is within 0.5 px of the exact projection
	// (test_experiment_feature_accuracy): the exact one is within the stop
	// threshold plus that, and started far off.
	test::KdlModel kdl(kToyArm, "base_link", "camera_link", c.robot.cameraMount());
	const Eigen::Vector2d centre(c.camera.intrinsics.cx, c.camera.intrinsics.cy);
	const double start_px = (projectionAt(c, kdl, c.robot.q_init) - centre).norm();
	const double final_px = (projectionAt(c, kdl, r.summary.q_final) - centre).norm();
	EXPECT_GT(start_px, 100.0);
	EXPECT_LT(final_px, c.experiment.stop_error_px + 0.5);
	std::printf(
		"toy arm, servo = %s: %s after %d frames, exact projection %.3g px from the centre (%.3g px at the start)\n",
		servo.c_str(), toString(r.summary.status), r.summary.frames, final_px, start_px);
}
}  // namespace

TEST(RecipeAddARobot, TheToyArmServoesItsTargetToTheImageCentreInsideItsUrdfLimits)
{
	expectServoedInsideItsLimits("ideal");
}

TEST(RecipeAddARobot, TheToyArmsInertialsDriveTheDynamicServoToTheSameEnd) { expectServoedInsideItsLimits("dynamic"); }
