/// The two rendered frames of docs/vision.md. Renders always (a smoke test of
/// the default scenes); writes the PNGs only when TFSERVO_WRITE_DOC_IMAGES is
/// set, so that ctest leaves the source tree alone.

#include <gtest/gtest.h>
#include <tfservo/vision/FeatureExtractor.h>

#include <cstdlib>
#include <opencv2/imgcodecs.hpp>

using namespace tfservo::vision;

namespace
{
void render(TargetType type, const Eigen::Isometry3d& cMt, const char* file)
{
	CameraOptions camera;
	TargetOptions target;
	target.type = type;
	FeatureExtractor extractor(camera, target, FeatureOptions(), 0);
	const FeatureMeasurement& m = extractor.measure(cMt);
	EXPECT_TRUE(m.found);
	if (std::getenv("TFSERVO_WRITE_DOC_IMAGES"))
	{
		EXPECT_TRUE(cv::imwrite(std::string(TFSERVO_SOURCE_DIR) + "/docs/images/" + file, extractor.image()));
	}
}
}  // namespace

TEST(VisionDocImages, Point)
{
	// The default [target] pose relative to camera_init, seen from there,
	// turned a little to show the perspective.
	TargetOptions t;
	t.pose << 0.2, 0.1, 1.0, 20, 0, 25;
	t.pose.tail<3>() *= M_PI / 180;
	render(TargetType::Point, t.initialPose(), "vision_point.png");
}

TEST(VisionDocImages, Line)
{
	TargetOptions t;
	t.pose << 0.05, 0.05, 1.0, 70, 30, 0;
	t.pose.tail<3>() *= M_PI / 180;
	render(TargetType::Line, t.initialPose(), "vision_line.png");
}
