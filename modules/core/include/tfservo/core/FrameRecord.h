#pragma once
/// One frame of a closed-loop run: the one record of it. The loop fills it
/// once per frame (experiment::ExperimentSession), the stop rule gives it
/// its status, and the trace (trace.csv), the rawlog and the views (overlay,
/// 3D scene, live window) write or draw it as it is, so that a new quantity
/// is one more member here and one more use where it is shown.

#include <tfservo/core/FeatureVector.h>
#include <tfservo/core/RunStatus.h>
#include <tfservo/core/joints.h>

#include <Eigen/Geometry>

#include <limits>

namespace tfservo
{
struct FrameRecord
{
	int k = 0;	///< the frame's index, from 0
	double t = 0;  ///< s, k times the frame period
	/// Joint positions at the frame, one per joint of the robot (sized by
	/// whoever fills the record: the loop, from its robot).
	JointVectorX q;
	/// The joint rates commanded for the next frame period; 0 when the
	/// target is lost or the robot halted.
	JointVectorX qdot;
	Eigen::Isometry3d fMc = Eigen::Isometry3d::Identity();	///< base -> camera
	Eigen::Isometry3d fMt = Eigen::Isometry3d::Identity();	///< base -> target
	double det_j = 0;  ///< det J at q (NaN for a robot of other than 6 joints)
	/// The singularity measure the controller read ([controller]
	/// singularity_measure: det J or the manipulability).
	double singularity = 0;
	/// Measured features (the point or line, or the four corners stacked),
	/// the desired ones, and the error s - s* (theta wrapped; NaN when lost).
	FeatureVector s, s_star, error;
	/// The stop test's image error: point |P - Pd| (px), line |rho - rho*| fx
	/// (px) and |theta - theta*| (rad), corners the largest |P - Pd|; NaN
	/// when lost.
	double err_px = std::numeric_limits<double>::quiet_NaN();
	double err_theta_rad = std::numeric_limits<double>::quiet_NaN();
	double h_s = std::numeric_limits<double>::quiet_NaN();	///< secondary cost; NaN without a step
	/// The controller's task scale (limits = sns); NaN otherwise.
	double task_scale = std::numeric_limits<double>::quiet_NaN();
	bool found = false;	 ///< the target was measured
	int lost_frames = 0;  ///< consecutive frames without the target, this one included
	/// The robot halted at a hard stop during the previous frame's step.
	bool halted = false;
	RunStatus status = RunStatus::Running;
};

}  // namespace tfservo
