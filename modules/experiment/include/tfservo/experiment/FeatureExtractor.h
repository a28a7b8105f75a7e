#pragma once
/// One frame of vision in the loop: the target pose in, the visual feature
/// out, by the configured source (features.source): the simulated camera
/// (render::Scene) and a detector, or exact projection. Both give the same
/// convention (vision::FeatureMeasurement, line_convention.h), and both fill
/// the scene's truth (depth, plane). The measurement is the controller's:
/// pixels with [features] noise_px added, normalized with the intrinsics it
/// believes ([camera] controller_intrinsics_error); the scene renders with
/// the true ones.

#include <tfservo/render/Scene.h>
#include <tfservo/vision/CameraOptions.h>
#include <tfservo/vision/FeatureMeasurement.h>
#include <tfservo/vision/FeatureOptions.h>
#include <tfservo/vision/LineDetector.h>
#include <tfservo/vision/TagDetector.h>
#include <tfservo/vision/TargetOptions.h>
#include <tfservo/vision/line_convention.h>

#include <Eigen/Geometry>

#include <memory>
#include <random>

namespace tfservo::experiment
{
class FeatureExtractor
{
   public:
	FeatureExtractor(
		const vision::CameraOptions& camera, const vision::TargetOptions& target,
		const vision::FeatureOptions& features, std::uint64_t seed);

	/// The feature seen with the target at cMt (target frame in the camera
	/// frame). The reference stays valid until the next call.
	const vision::FeatureMeasurement& measure(const Eigen::Isometry3d& cMt);

	/// The last rendered image (empty with features.source = projection).
	const cv::Mat& image() const { return image_; }
	/// Forgets the tracks (detector windows, theta continuity).
	void reset();

	const vision::Intrinsics& intrinsics() const { return scene_.intrinsics(); }

   private:
	/// The pixels' noise and the controller's normalization of a point or
	/// corners measurement.
	void controllerView(vision::FeatureMeasurement& m);

	vision::TargetOptions target_;
	vision::FeatureOptions features_;
	render::Scene scene_;
	std::unique_ptr<vision::TagDetector> tag_;
	std::unique_ptr<vision::LineDetector> line_;
	vision::LineUnwrapper unwrap_;
	vision::Intrinsics controller_K_;
	bool controller_K_differs_;
	std::mt19937_64 pixel_noise_;
	vision::FeatureMeasurement m_;
	cv::Mat image_;
};

}  // namespace tfservo::experiment
