#pragma once
/// The rendered camera view: a planar target (AprilTag or stripe) in front
/// of a background, drawn by the exact perspective of its plane (the
/// homography H = K [r1 r2 t]), antialiased with a box filter over each
/// pixel, then blurred and corrupted by Gaussian pixel noise as configured.

#include <tfservo/vision/CameraOptions.h>
#include <tfservo/vision/TargetOptions.h>

#include <Eigen/Geometry>
#include <cstdint>
#include <opencv2/core.hpp>
#include <vector>

namespace tfservo::vision
{
/// The target's printed face as it is on the target plane: 8-bit grey,
/// columns along the target's +x, rows along +y, centred on its origin.
struct TargetSheet
{
	cv::Mat grey;
	double width_m = 0, height_m = 0;
};

class Scene
{
   public:
	/// The seed ([experiment] seed) makes the noise and the background
	/// texture reproducible: equal seeds render equal frame sequences.
	Scene(const CameraOptions& camera, const TargetOptions& target, std::uint64_t seed);

	/// Renders the view of the target at cMt (target frame in the camera
	/// frame) into `image`, 8-bit grey, allocated only when its size differs.
	/// Costs in proportion to the image area the target covers (the tag); a
	/// line's plane covers the whole image.
	void render(const Eigen::Isometry3d& cMt, cv::Mat& image);

	const Intrinsics& intrinsics() const { return camera_.intrinsics; }
	const TargetOptions& target() const { return target_; }
	/// The face the renderer draws: the tag bitmap with its quiet zone, or a
	/// square of the light plane (30 stripe widths, 0.3 m at least) across
	/// the stripe; `px_per_m` sets the resolution of the stripe's sheet.
	TargetSheet targetSheet(double px_per_m = 1000) const;

   private:
	void renderTag(const Eigen::Isometry3d& cMt, cv::Mat& image);
	void renderLine(const Eigen::Isometry3d& cMt, cv::Mat& image);
	Eigen::Matrix3d planeToImage(const Eigen::Isometry3d& cMt) const;

	CameraOptions camera_;
	TargetOptions target_;
	cv::Mat background_;  ///< CV_8UC1, the frame before the target is drawn
	cv::Mat cells_;	 ///< tag bitmap including its white quiet zone, CV_32F grey levels
	std::vector<uint8_t> cell_u8_;	///< the same rounded to 8 bits
	double cell_m_ = 0;	 ///< side of one bitmap cell on the target (m)
	cv::RNG rng_;
	cv::Mat noise_;	 ///< CV_16S, reused per frame
	std::vector<float> corner_x_, corner_y_;  ///< per-frame row buffers of the tag pass
};

/// Fraction of a unit pixel on the positive side of a straight edge, the
/// edge being at signed distance d (px) from the pixel centre along its unit
/// normal (nx, ny): the exact box-filter coverage.
double edgeCoverage(double d, double nx, double ny);

}  // namespace tfservo::vision
