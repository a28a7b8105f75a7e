#pragma once
/// The simulated camera: its view of a planar target (AprilTag or stripe)
/// in front of a background, drawn by the exact perspective of the target's
/// plane (the homography H = K [r1 r2 t]) with each pixel the average of
/// the target over its square (box-filter antialiasing: TagRaster.h for a
/// tag, StripeRaster.h for the stripe), then lit (gain and offset),
/// blurred and corrupted by Gaussian pixel noise as configured ([camera]).

#include <tfservo/render/PixelNoise.h>
#include <tfservo/render/TagRaster.h>
#include <tfservo/render/TargetFace.h>
#include <tfservo/vision/CameraOptions.h>
#include <tfservo/vision/TargetOptions.h>

#include <Eigen/Geometry>
#include <opencv2/core.hpp>

#include <cstdint>
#include <vector>

namespace tfservo::render
{
class Scene
{
   public:
	/// The seed ([experiment] seed) makes the noise and the background
	/// texture reproducible: equal seeds render equal frame sequences.
	Scene(const vision::CameraOptions& camera, const vision::TargetOptions& target, std::uint64_t seed);

	/// Renders the view of the target at cMt (target frame in the camera
	/// frame) into `image`, 8-bit grey, allocated only when its size differs.
	/// Costs in proportion to the image area the target covers (the tag); a
	/// line's plane covers the whole image.
	void render(const Eigen::Isometry3d& cMt, cv::Mat& image);

	const vision::Intrinsics& intrinsics() const { return camera_.intrinsics; }
	const vision::TargetOptions& target() const { return target_; }
	/// The face the renderer draws (TargetFace.h).
	TargetSheet targetSheet(double px_per_m = 1000) const { return face_.sheet(px_per_m); }
	/// The frame before the target is drawn.
	const cv::Mat& background() const { return background_; }

   private:
	vision::CameraOptions camera_;
	vision::TargetOptions target_;
	TargetFace face_;
	cv::Mat background_;  ///< CV_8UC1
	PixelNoise noise_;
	std::vector<CellPoint> corner_rows_;  ///< the tag raster's rows of pixel corners, reused
};

/// The background of the camera's frame: uniform grey, or smooth blobs
/// about 16 px across, +-40 grey levels around the mean ([target]
/// background, background_grey), reproducible from `seed`.
cv::Mat backgroundImage(const vision::Intrinsics& K, const vision::TargetOptions& target, std::uint64_t seed);

}  // namespace tfservo::render
