#pragma once
/// The [features] section: where the visual features come from, their
/// desired value, and the tuning of the two detectors.

#include <tfservo/core/enum_names.h>
#include <tfservo/vision/TargetOptions.h>

#include <Eigen/Core>

#include <array>
#include <optional>
#include <string>
#include <vector>

namespace tfservo::vision
{
enum class FeatureSource
{
	Image,	///< render the camera image and run the detector on it
	Projection	///< exact projection of the 3D target (no image)
};
constexpr EnumTable<FeatureSource, 2> enumNames(FeatureSource)
{
	return {{{FeatureSource::Image, "image"}, {FeatureSource::Projection, "projection"}}};
}
using tfservo::toString;

struct FeatureOptions
{
	FeatureSource source = FeatureSource::Image;
	/// As written in the file: point x y (normalized); line rho (normalized)
	/// theta (deg); corners x1 y1 .. x4 y4 (normalized, the tag's corners in
	/// the order of FeatureMeasurement::corners). desiredFeature() and
	/// desiredCorners() give it in SI.
	std::vector<double> desired{0.0, 0.0};
	/// Corners only, instead of 8 `desired` values: the tag's pose in the
	/// desired camera frame (x y z m, yaw pitch roll rad, R = Rz Ry Rx).
	std::optional<Vector6d> desired_pose;

	// AprilTag detector (libapriltag's apriltag_detector_t fields).
	double apriltag_decimate = 2;  ///< quad_decimate: quad search on a 1/n image
	int apriltag_threads = 1;
	bool apriltag_refine_edges = true;	///< re-fit quad edges at full resolution
	double apriltag_sigma_px = 0;  ///< quad_sigma: Gaussian blur before the quad search
	/// Tracking window: the previous detection's bounding box grown by this
	/// margin on every side (px); 0 disables tracking (full image always).
	double roi_margin_px = 40;

	// Line detector.
	/// Half-width of the band around the previous line where edges are
	/// searched (px); the full image is searched when there is no previous line.
	double line_band_px = 20;
	double line_canny_low = 60;	 ///< Canny hysteresis thresholds on the
	double line_canny_high = 150;  ///< L2 Sobel 3x3 gradient (grey levels / px x 8)
	int line_hough_votes = 60;	///< minimum Hough accumulator count (edge px)
	/// Hough search window around the previous theta (deg), +-.
	double line_hough_window_deg = 10;
	/// A line whose visible part (or fitted edge support) is shorter than
	/// this is reported lost (px).
	double line_min_length_px = 40;

	/// Gaussian noise on each measured pixel coordinate the task reads (a
	/// point's centre, the four corners), after the detector or the
	/// projection: sd, px (0 = none).
	double noise_px = 0;

	/// `desired` in SI: point (x, y); line (rho, theta rad).
	Eigen::Vector2d desiredFeature(TargetType type) const;

	/// The desired corners (normalized) and their depths (m; NaN when the
	/// desired corners are listed rather than given by desired_pose), for a
	/// tag of side size_m.
	struct Corners
	{
		std::array<Eigen::Vector2d, 4> s;
		std::array<double, 4> depth_m;
	};
	Corners desiredCorners(double size_m) const;
};

}  // namespace tfservo::vision
