#pragma once
/// What the views draw of one run: its fixed setup and one frame of it,
/// plain data filled by the loop (modules/apps) and read by the overlay, the
/// 3D scene and the live window.

#include <tfservo/core/joints.h>
#include <tfservo/vision/CameraOptions.h>
#include <tfservo/vision/FeatureMeasurement.h>
#include <tfservo/vision/TargetOptions.h>

#include <Eigen/Geometry>
#include <limits>
#include <opencv2/core.hpp>
#include <string>

namespace tfservo::viz
{
/// What does not change during a run.
struct RunSetup
{
	std::string name;
	vision::CameraOptions camera;
	vision::TargetOptions target;
	JointLimits limits;
	double rho = 0.1;  ///< activation thresholds at rho of each range (eq. 15)
	std::string secondary;	///< the secondary task's word, for the legend
	double frame_period_s = 0.04;
	int max_frames = 0;	 ///< capacity reserved for the paths
};

/// One frame, as recorded.
struct FrameSnapshot
{
	int k = 0;
	double t = 0;
	Eigen::Isometry3d fMc = Eigen::Isometry3d::Identity();	///< base -> camera
	Eigen::Isometry3d fMt = Eigen::Isometry3d::Identity();	///< base -> target
	/// The measured feature (found or not); null for none.
	const vision::FeatureMeasurement* m = nullptr;
	/// The desired feature, same convention as m->s.
	Eigen::Vector2d s_star = Eigen::Vector2d::Zero();
	double err_px = std::numeric_limits<double>::quiet_NaN();
	const char* status = "";
	/// The clean rendered image (8-bit grey); null or empty in projection mode.
	const cv::Mat* image = nullptr;
};

}  // namespace tfservo::viz
