#include "tfservo/vision/VisionSchema.h"

#include <tfservo/vision/TagDetector.h>
#include <tfservo/vision/line_convention.h>

#include <cmath>
#include <cstdio>
#include <limits>

namespace tfservo::vision
{
namespace
{
using config::field;
using config::Range;
namespace units = config::units;

/// motion_schedule: rows "t vx vy vz" written as one flat vector.
std::vector<double> flatSchedule(const std::vector<MotionSegment>& schedule)
{
	std::vector<double> flat;
	for (const MotionSegment& m : schedule) flat.insert(flat.end(), {m.t_s, m.v_mps.x(), m.v_mps.y(), m.v_mps.z()});
	return flat;
}

/// A principal point on the sensor (pixel edges included, Intrinsics::inside).
std::optional<std::string> onSensor(double c, int side, const char* side_name)
{
	if (c >= -0.5 && c <= side - 0.5) return std::nullopt;
	return "a principal point on the image, in [-0.5, " + formatDouble(side - 0.5) + "] (" + side_name + " " +
		   std::to_string(side) + " px)";
}

/// The pinhole model without distortion: beyond a wide-angle lens's field
/// of view the image is no camera's, and a pixel error of the stop test
/// stands for an ever larger normalized error.
constexpr double kMaxFieldOfViewDeg = 160;

std::optional<std::string> narrowerThanMaxFieldOfView(double f, int side, const char* side_name)
{
	const double min_f = side / (2 * std::tan(radiansFromDegrees(kMaxFieldOfViewDeg / 2)));
	if (f >= min_f) return std::nullopt;
	char buf[32];
	std::snprintf(buf, sizeof(buf), "%.4g", min_f);
	return std::string("a focal length >= ") + buf + " px (a field of view of at most " +
		   formatDouble(kMaxFieldOfViewDeg) + " deg across the " + side_name + " of " + std::to_string(side) + " px)";
}
/// The length of the pixel line a u + b v = c (a^2 + b^2 = 1) inside the
/// image, pixel edges included (Liang-Barsky clipping of the line).
double visibleLength(const PixelLine& l, const Intrinsics& K)
{
	const Eigen::Vector2d p0 = l.z() * l.head<2>(), d(-l.y(), l.x());
	double t0 = -std::numeric_limits<double>::infinity(), t1 = std::numeric_limits<double>::infinity();
	const double lo[2] = {-0.5, -0.5}, hi[2] = {K.width - 0.5, K.height - 0.5};
	for (int i = 0; i < 2; ++i)
	{
		if (d[i] == 0)
		{
			if (p0[i] < lo[i] || p0[i] > hi[i]) return 0;
			continue;
		}
		const double a = (lo[i] - p0[i]) / d[i], b = (hi[i] - p0[i]) / d[i];
		t0 = std::max(t0, std::min(a, b));
		t1 = std::min(t1, std::max(a, b));
	}
	return std::max(0.0, t1 - t0);
}
}  // namespace

std::optional<std::string> desiredFeatureOutsideImage(
	const FeatureOptions& features, TargetType type, const Intrinsics& K)
{
	// The corners' goals come from desired or desired_pose, checked with
	// the target type (checkFeaturesForTarget), not as one feature.
	if (type == TargetType::Corners) return std::nullopt;
	const std::string image = std::to_string(K.width) + " x " + std::to_string(K.height) + " px image";
	const Eigen::Vector2d desired = features.desiredFeature(type);
	if (type == TargetType::Point)
	{
		const Eigen::Vector2d uv = K.pixel(desired);
		if (K.inside(uv)) return std::nullopt;
		return "a point on the " + image + " (it is at pixel [" + formatDouble(uv.x()) + " " + formatDouble(uv.y()) +
			   "])";
	}
	const double length = visibleLength(pixelLineFromNormalized(desired, K), K);
	if (length >= features.line_min_length_px) return std::nullopt;
	char buf[32];
	std::snprintf(buf, sizeof(buf), "%.4g", length);
	return "a line crossing the " + image +
		   " over at least line_min_length_px = " + formatDouble(features.line_min_length_px) + " px (it crosses " +
		   buf + " px)";
}

const config::Schema<CameraOptions>& cameraSchema()
{
	return config::schemaOnce<CameraOptions>("camera", [](config::Schema<CameraOptions>& s) {
		using C = CameraOptions;
		const std::string resolution_expected =
			"2 integers [width height] (px), width in [" + std::to_string(kAprilTagMinWidth) + ", " +
			std::to_string(kAprilTagMaxSide) + "], height in [" + std::to_string(kAprilTagMinHeight) + ", " +
			std::to_string(kAprilTagMaxSide) + "] (the images libapriltag can search)";
		s.custom(
			"resolution", "px", resolution_expected, "image width and height",
			[](C& o, const std::string& text) {
				const auto v = config::parseVector(text, 2);
				if (!v) throw config::Schema<C>::InvalidValue{};
				const double min[2] = {kAprilTagMinWidth, kAprilTagMinHeight};
				for (int i = 0; i < 2; ++i)
				{
					const double x = (*v)[i];
					if (!(x >= min[i] && x <= kAprilTagMaxSide && x == std::floor(x)))
						throw config::Schema<C>::InvalidValue{};
				}
				o.intrinsics.width = static_cast<int>((*v)[0]);
				o.intrinsics.height = static_cast<int>((*v)[1]);
			},
			[](const C& o) {
				const double res[2] = {
					static_cast<double>(o.intrinsics.width), static_cast<double>(o.intrinsics.height)};
				return config::formatVector(res, 2);
			});
		s.number("cx", field(&C::intrinsics, &Intrinsics::cx), "principal point, column", {}, units::px);
		s.check("cx", [](const C& o) { return onSensor(o.intrinsics.cx, o.intrinsics.width, "width"); });
		s.number("cy", field(&C::intrinsics, &Intrinsics::cy), "principal point, row", {}, units::px);
		s.check("cy", [](const C& o) { return onSensor(o.intrinsics.cy, o.intrinsics.height, "height"); });
		s.number(
			"fx", field(&C::intrinsics, &Intrinsics::fx), "focal length along the rows", Range::positive(), units::px);
		s.check(
			"fx", [](const C& o) { return narrowerThanMaxFieldOfView(o.intrinsics.fx, o.intrinsics.width, "width"); });
		s.number(
			"fy", field(&C::intrinsics, &Intrinsics::fy), "focal length along the columns", Range::positive(),
			units::px);
		s.check("fy", [](const C& o) {
			return narrowerThanMaxFieldOfView(o.intrinsics.fy, o.intrinsics.height, "height");
		});
		s.number("noise_std", field(&C::noise_std), "Gaussian pixel noise", Range::closed(0, 100), units::grey);
		s.number(
			"blur_sigma_px", field(&C::blur_sigma_px), "Gaussian optical blur, 0 = sharp", Range::closed(0, 20),
			units::px);
		s.number(
			"gain", field(&C::gain), "illumination: each grey level g is rendered gain g + offset",
			Range::closed(0, 10));
		s.number(
			"offset", field(&C::offset), "illumination: added to each grey level after the gain",
			Range::closed(-255, 255), units::grey);
		s.vector<4>(
			"controller_intrinsics_error", field(&C::controller_intrinsics_error),
			"what the controller believes: fx (1 + e1), fy (1 + e2), cx + e3, cy + e4; the camera renders with the "
			"true ones",
			{units::percent, units::percent, units::px, units::px},
			{Range::closed(-1e6, 1e6), "4 numbers: errors of fx and fy (%), of cx and cy (px)"});
		s.check("controller_intrinsics_error", [](const C& o) -> std::optional<std::string> {
			if (o.controller_intrinsics_error[0] > -1 && o.controller_intrinsics_error[1] > -1) return std::nullopt;
			return std::string("errors of fx and fy above -100 % (the controller's K must stay invertible)");
		});
	});
}

const config::Schema<TargetOptions>& targetSchema()
{
	return config::schemaOnce<TargetOptions>("target", [](config::Schema<TargetOptions>& s) {
		using T = TargetOptions;
		using Invalid = config::Schema<T>::InvalidValue;
		s.choice(
			"type", field(&T::type),
			"an AprilTag (its centre, a point), a dark stripe (a line), or the AprilTag's 4 corners (4 points, 6 DOF)");
		s.vector<6>(
			"pose", field(&T::pose), "the target frame in pose_frame: x y z, yaw pitch roll (R = Rz Ry Rx)",
			units::pose);
		s.choice("pose_frame", field(&T::pose_frame), "the frame of pose: the camera at q_init, or the robot base");
		s.text(
			"tag_family", field(&T::tag_family), "AprilTag family",
			[](const std::string& family) { return tagFamilySize(family) > 0; }, "one of tag36h11");
		s.integer("tag_id", field(&T::tag_id), "id within the family", Range::nonNegative());
		s.check("tag_id", [](const T& o) -> std::optional<std::string> {
			const int n = tagFamilySize(o.tag_family);
			if (o.tag_id < n) return std::nullopt;
			return "an integer in [0, " + std::to_string(n - 1) + "]";
		});
		s.number("size_m", field(&T::size_m), "tag side: outer edge of the black border", Range::positive(), units::m);
		s.number("line_width_m", field(&T::line_width_m), "stripe width", Range::positive(), units::m);
		const std::string rows_expected =
			"rows of 4 numbers \"t vx vy vz\" (s, m/s) with increasing t >= 0, e.g. [0 0.05 0 0  4 0 0 0]";
		s.custom(
			"motion_schedule", "s m/s m/s m/s", rows_expected,
			"from t on (until the next row) the target translates at (vx, vy, vz), base frame; [] = static",
			[](T& o, const std::string& text) {
				const auto parsed = config::parseVector(text, 0);
				if (!parsed || parsed->size() % 4 != 0) throw Invalid{};
				const std::vector<double>& flat = *parsed;
				std::vector<MotionSegment> schedule;
				for (std::size_t i = 0; i < flat.size(); i += 4)
				{
					MotionSegment m;
					m.t_s = flat[i];
					m.v_mps = {flat[i + 1], flat[i + 2], flat[i + 3]};
					if (m.t_s < 0 || (!schedule.empty() && !(m.t_s > schedule.back().t_s))) throw Invalid{};
					schedule.push_back(m);
				}
				o.motion_schedule = schedule;
			},
			[](const T& o) {
				const std::vector<double> flat = flatSchedule(o.motion_schedule);
				return config::formatVector(flat.data(), flat.size());
			});
		s.choice("background", field(&T::background), "around the target: background_grey, or a smooth random texture");
		s.number(
			"background_grey", field(&T::background_grey), "uniform background, or the texture's mean",
			Range::closed(0, 255), units::grey);
		s.number(
			"light_grey", field(&T::light_grey), "tag white cells and quiet zone, line plane", Range::closed(0, 255),
			units::grey);
		s.number("dark_grey", field(&T::dark_grey), "tag black cells, line stripe", Range::closed(0, 255), units::grey);
		s.check("dark_grey", [](const T& o) -> std::optional<std::string> {
			if (o.light_grey - o.dark_grey >= 20) return std::nullopt;
			return "at least 20 grey levels below light_grey (" + formatDouble(o.light_grey) + ")";
		});
	});
}

const config::Schema<FeatureOptions>& featuresSchema()
{
	return config::schemaOnce<FeatureOptions>("features", [](config::Schema<FeatureOptions>& s) {
		using F = FeatureOptions;
		s.choice("source", field(&F::source), "render the image and run the detector, or project the target exactly");
		s.custom(
			"desired", "", "2 numbers (point, line) or 8 (corners)",
			"desired feature: point x y (normalized); line rho (normalized) theta (deg); corners x1 y1 .. x4 y4",
			[](F& o, const std::string& text) {
				const auto v = config::parseVector(text, 0);
				if (!v || (v->size() != 2 && v->size() != 8)) throw config::Schema<F>::InvalidValue{};
				o.desired = *v;
			},
			[](const F& o) { return config::formatVector(o.desired.data(), o.desired.size()); });
		s.custom(
			"desired_pose", "m m m deg deg deg", "[] or 6 numbers [x y z yaw pitch roll] with z > 0",
			"corners: the tag's pose in the desired camera frame, instead of 8 desired values; [] = none",
			[](F& o, const std::string& text) {
				const auto v = config::parseVector(text, 0);
				if (!v || (!v->empty() && v->size() != 6)) throw config::Schema<F>::InvalidValue{};
				if (v->empty())
				{
					o.desired_pose.reset();
					return;
				}
				Vector6d pose;
				for (int i = 0; i < 6; ++i) pose[i] = config::units::pose[i].toSI((*v)[i]);
				if (!(pose[2] > 0)) throw config::Schema<F>::InvalidValue{};
				o.desired_pose = pose;
			},
			[](const F& o) {
				if (!o.desired_pose) return std::string("[]");
				Vector6d file;
				for (int i = 0; i < 6; ++i) file[i] = config::units::pose[i].fromSI((*o.desired_pose)[i]);
				return config::formatVector(file);
			});
		s.number(
			"apriltag_decimate", field(&F::apriltag_decimate), "AprilTag quad search on a 1/n image",
			Range::closed(1, 8));
		s.integer("apriltag_threads", field(&F::apriltag_threads), "AprilTag detector threads", Range::closed(1, 64));
		s.flag("apriltag_refine_edges", field(&F::apriltag_refine_edges), "re-fit the quad edges at full resolution");
		s.number(
			"apriltag_sigma_px", field(&F::apriltag_sigma_px), "Gaussian blur before the quad search",
			Range::closed(0, 10), units::px);
		s.number(
			"roi_margin_px", field(&F::roi_margin_px),
			"tracking window: the last detection's box grown by this; 0 = full image",
			Range::closed(0, kAprilTagMaxSide), units::px);
		s.number(
			"line_band_px", field(&F::line_band_px), "half-width of the edge search band around the last line",
			Range::closed(2, 1000), units::px);
		s.number("line_canny_low", field(&F::line_canny_low), "Canny low threshold (Sobel 3x3 L2)", Range::positive());
		s.number(
			"line_canny_high", field(&F::line_canny_high), "Canny high threshold (Sobel 3x3 L2)", Range::positive());
		s.check("line_canny_high", [](const F& o) -> std::optional<std::string> {
			if (o.line_canny_high >= o.line_canny_low) return std::nullopt;
			return "a threshold >= line_canny_low (" + formatDouble(o.line_canny_low) + ")";
		});
		s.integer(
			"line_hough_votes", field(&F::line_hough_votes), "minimum Hough accumulator count (edge px)",
			Range::closed(2, 1e6));
		s.number(
			"line_hough_window_deg", field(&F::line_hough_window_deg), "Hough theta window around the last line, +-",
			Range{0.0, 90.0, true, false}, config::Unit{"deg"});
		s.number(
			"line_min_length_px", field(&F::line_min_length_px), "a visible line shorter than this is lost",
			Range::positive(), units::px);
		s.number(
			"noise_px", field(&F::noise_px),
			"Gaussian noise (sd) on each measured pixel coordinate of a point or corners, either source",
			Range::closed(0, 100), units::px);
	});
}

}  // namespace tfservo::vision
