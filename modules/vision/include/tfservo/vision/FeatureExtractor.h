#pragma once
/// One frame of vision: the target pose in, the visual feature out, by the
/// configured source (features.source): rendering + detection, or exact
/// projection. Both give the same convention (FeatureMeasurement,
/// line_convention.h), and both fill the scene's truth (depth, plane).

#include <tfservo/vision/CameraOptions.h>
#include <tfservo/vision/FeatureMeasurement.h>
#include <tfservo/vision/FeatureOptions.h>
#include <tfservo/vision/LineDetector.h>
#include <tfservo/vision/Scene.h>
#include <tfservo/vision/TagDetector.h>
#include <tfservo/vision/TargetOptions.h>
#include <tfservo/vision/line_convention.h>

#include <Eigen/Geometry>
#include <memory>

namespace tfservo::vision
{
class FeatureExtractor
{
   public:
	FeatureExtractor(
		const CameraOptions& camera, const TargetOptions& target,
		const FeatureOptions& features, std::uint64_t seed);

	/// The feature seen with the target at cMt (target frame in the camera
	/// frame). The reference stays valid until the next call.
	const FeatureMeasurement& measure(const Eigen::Isometry3d& cMt);

	/// The last rendered image (empty with features.source = projection).
	const cv::Mat& image() const { return image_; }
	/// Forgets the tracks (detector windows, theta continuity).
	void reset();

	const Intrinsics& intrinsics() const { return scene_.intrinsics(); }

   private:
	TargetOptions target_;
	FeatureOptions features_;
	Scene scene_;
	std::unique_ptr<TagDetector> tag_;
	std::unique_ptr<LineDetector> line_;
	LineUnwrapper unwrap_;
	FeatureMeasurement m_;
	cv::Mat image_;
};

}  // namespace tfservo::vision
