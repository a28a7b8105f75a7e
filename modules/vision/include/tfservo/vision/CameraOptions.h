#pragma once
/// The [camera] section: pinhole intrinsics (no distortion) and the image
/// formation defects of the simulated sensor (blur, pixel noise).
///
/// Frames and units: camera frame x right, y down, z along the optical axis.
/// Normalized coordinates x = X/Z, y = Y/Z; pixels u = cx + fx x,
/// v = cy + fy y, with the centre of pixel (i, j) at u = i, v = j.

#include <Eigen/Core>
#include <mrpt/img/TCamera.h>

#include <string>
#include <vector>

namespace tfservo::vision
{
/// The pinhole model as plain numbers, for the per-frame code.
struct Intrinsics
{
	int width = 640, height = 480;
	double fx = 800, fy = 800, cx = 320, cy = 240;

	Eigen::Vector2d pixel(const Eigen::Vector2d& xy) const { return {cx + fx * xy.x(), cy + fy * xy.y()}; }
	Eigen::Vector2d normalized(const Eigen::Vector2d& uv) const { return {(uv.x() - cx) / fx, (uv.y() - cy) / fy}; }
	/// Whether pixel coordinates fall on the sensor (pixel edges included).
	bool inside(const Eigen::Vector2d& uv) const
	{
		return uv.x() >= -0.5 && uv.y() >= -0.5 && uv.x() <= width - 0.5 && uv.y() <= height - 0.5;
	}
};

struct CameraOptions
{
	Intrinsics intrinsics;
	double noise_std = 0;  ///< Gaussian pixel noise, grey levels
	double blur_sigma_px = 0;  ///< Gaussian optical blur, px (0 = sharp)
	/// The scene's illumination: each pixel's grey level g becomes
	/// gain g + offset (saturated) before blur and noise.
	double gain = 1, offset = 0;
	/// What the controller believes of the intrinsics, apart from the truth
	/// the camera renders with: relative errors of fx and fy (fractions),
	/// absolute errors of cx and cy (px).
	Eigen::Vector4d controller_intrinsics_error = Eigen::Vector4d::Zero();

	/// The intrinsics the controller normalizes the measured pixels with.
	Intrinsics controllerIntrinsics() const;
	mrpt::img::TCamera toTCamera() const;
};

}  // namespace tfservo::vision
