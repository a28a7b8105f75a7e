#pragma once
/// The [camera], [target] and [features] INI sections (target
/// tfservo::vision_config, kept apart so that the vision core never depends
/// on MRPT's config classes).

#include <tfservo/config/Schema.h>
#include <tfservo/vision/CameraOptions.h>
#include <tfservo/vision/FeatureOptions.h>
#include <tfservo/vision/TargetOptions.h>

namespace tfservo::vision
{
const config::Schema<CameraOptions>& cameraSchema();
const config::Schema<TargetOptions>& targetSchema();
const config::Schema<FeatureOptions>& featuresSchema();

/// The rule over the three sections: the desired feature lies on the image
/// (a point's pixel; at least line_min_length_px of a line), or the robot
/// would servo towards what the camera never sees. The expectation it
/// breaks, or nullopt.
std::optional<std::string> desiredFeatureOutsideImage(
	const FeatureOptions& features, TargetType type, const Intrinsics& K);

/// For config::Loadable<...>.
inline const config::Schema<CameraOptions>& sectionSchema(const CameraOptions*) { return cameraSchema(); }
inline const config::Schema<TargetOptions>& sectionSchema(const TargetOptions*) { return targetSchema(); }
inline const config::Schema<FeatureOptions>& sectionSchema(const FeatureOptions*) { return featuresSchema(); }

}  // namespace tfservo::vision
