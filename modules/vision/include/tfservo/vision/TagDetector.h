#pragma once
/// The point detector: libapriltag on the rendered (or any 8-bit grey)
/// image. The point feature is the tag centre, the image of the tag's
/// centre by the homography libapriltag fits to the refined quad (det->c).
/// Tracking: after a detection the next frame searches only a window around
/// it; if the tag is not there the full image is searched in the same frame,
/// and then once more without decimation.

#include <tfservo/vision/CameraOptions.h>
#include <tfservo/vision/FeatureMeasurement.h>
#include <tfservo/vision/FeatureOptions.h>

#include <opencv2/core.hpp>
#include <optional>

struct apriltag_detector;
struct apriltag_family;

namespace tfservo::vision
{
class TagDetector
{
   public:
	TagDetector(const FeatureOptions& options, const std::string& family, int tag_id, const Intrinsics& K);
	~TagDetector();
	TagDetector(const TagDetector&) = delete;
	TagDetector& operator=(const TagDetector&) = delete;

	/// Sets found, s, s_px, corners_px and corners of `m` (lost: found
	/// false, NaN);
	/// the truth fields are left alone.
	void detect(const cv::Mat& image, FeatureMeasurement& m);

	/// Forgets the track: the next frame searches the full image.
	void reset() { window_.reset(); }
	/// Whether the last detect() found the tag inside the tracking window.
	bool lastFoundInWindow() const { return last_in_window_; }

   private:
	bool detectIn(const cv::Mat& image, const cv::Rect& roi, FeatureMeasurement& m);

	apriltag_detector* td_ = nullptr;
	apriltag_family* family_ = nullptr;
	int tag_id_;
	Intrinsics K_;
	double margin_px_;
	double decimate_;
	std::optional<cv::Rect> window_;
	bool last_in_window_ = false;
};

}  // namespace tfservo::vision
