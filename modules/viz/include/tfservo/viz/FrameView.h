#pragma once
/// What the views draw of one run: its fixed setup and one frame of it,
/// filled by the loop (modules/experiment) and read by the overlay, the 3D
/// scene and the live window.

#include <tfservo/core/FrameRecord.h>
#include <tfservo/core/joints.h>
#include <tfservo/robot/GantryOptions.h>
#include <tfservo/robot/UrdfChain.h>
#include <tfservo/vision/CameraOptions.h>
#include <tfservo/vision/FeatureMeasurement.h>
#include <tfservo/vision/TargetOptions.h>

#include <Eigen/Geometry>
#include <opencv2/core.hpp>

#include <memory>
#include <optional>
#include <string>

namespace tfservo::viz
{
/// What does not change during a run.
struct RunSetup
{
	std::string name;
	vision::CameraOptions camera;
	vision::TargetOptions target;
	/// The box the gantry's slides sweep (robot::RobotOptions::workspaceBox),
	/// drawn; none for an arm.
	std::optional<Eigen::AlignedBox3d> workspace;
	/// secondary = thresholds: that box at the activation thresholds (eq. 15),
	/// drawn; none where no threshold acts.
	std::optional<Eigen::AlignedBox3d> activation_box;
	std::string secondary;	///< the strategy's words (control::strategyName), for the legend
	double frame_period_s = 0.04;
	int max_frames = 0;	 ///< capacity reserved for the paths
	/// The URDF arm drawn in the 3D scene at the frames' q; none for the
	/// gantry, which the scene shows by its workspace box only.
	std::shared_ptr<const robot::UrdfChain> arm;
	/// The camera in the arm's camera_link frame (robot::UrdfArm).
	Eigen::Isometry3d camera_mount = Eigen::Isometry3d::Identity();
};

/// One frame as the views draw it: the loop's record of it, and what was
/// measured on which image.
struct FrameView
{
	const FrameRecord& frame;
	const vision::FeatureMeasurement& measurement;	///< found or not
	/// The clean rendered image (8-bit grey); empty in projection mode.
	const cv::Mat& image;
};

}  // namespace tfservo::viz
