#pragma once
/// Where a frame's features come from: the loop asks its source for the
/// frame's measurement, telling it what the plant exposes (the time, the
/// camera's pose in the robot base); it never sees the target itself. The
/// simulated sources (SimulatedSource: exact projection, or the simulated
/// camera and a detector, by [features] source) know the target's true
/// pose and motion, and lose a frame as [experiment] frame_drop_rate says;
/// a real camera is another source.

#include <tfservo/experiment/FeatureExtractor.h>
#include <tfservo/vision/FeatureMeasurement.h>
#include <tfservo/vision/TargetOptions.h>

#include <Eigen/Geometry>
#include <opencv2/core.hpp>

#include <cstdint>
#include <memory>
#include <optional>
#include <random>

namespace tfservo::experiment
{
struct ExperimentConfig;

/// What a source is told at a frame.
struct SensingContext
{
	double t = 0;  ///< the frame's time (s)
	/// The camera in the robot base as the plant has it (a simulated camera
	/// sees the scene from there; a real one needs it not).
	Eigen::Isometry3d fMc = Eigen::Isometry3d::Identity();
};

class FeatureSource
{
   public:
	virtual ~FeatureSource() = default;
	/// The frame's measurement, valid until the next call.
	virtual const vision::FeatureMeasurement& measure(const SensingContext& at) = 0;
	/// The frame's image, if the source has one (empty otherwise).
	virtual const cv::Mat& image() const = 0;
	/// The target's pose in the robot base at the last measure(), where the
	/// source knows it (a simulation); nullopt for a real camera.
	virtual std::optional<Eigen::Isometry3d> targetPose() const = 0;
};

/// The simulated sources of an experiment: the target of [target] placed
/// from the camera's first pose `fMc_init` (pose_frame = camera_init) and
/// moved by its motion schedule, measured by exact projection or by the
/// rendered image and a detector (FeatureExtractor); a frame lost with
/// probability frame_drop_rate (its own random stream, so that the image
/// noise stays the same).
class SimulatedSource final : public FeatureSource
{
   public:
	SimulatedSource(const ExperimentConfig& c, const Eigen::Isometry3d& fMc_init);

	const vision::FeatureMeasurement& measure(const SensingContext& at) override;
	const cv::Mat& image() const override { return extractor_.image(); }
	std::optional<Eigen::Isometry3d> targetPose() const override { return fMt_; }

   private:
	vision::TargetOptions target_;
	Eigen::Isometry3d fMc_init_;
	FeatureExtractor extractor_;
	double drop_rate_;
	std::mt19937_64 drops_;
	const vision::FeatureMeasurement dropped_{};
	Eigen::Isometry3d fMt_ = Eigen::Isometry3d::Identity();
};

}  // namespace tfservo::experiment
