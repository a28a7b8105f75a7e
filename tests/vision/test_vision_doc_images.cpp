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
void render(TargetType type, Background background, const Eigen::Isometry3d& cMt, const char* file)
{
	CameraOptions camera;
	TargetOptions target;
	target.type = type;
	target.background = background;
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
	// At 0.7 m, turned and tilted to show the perspective; textured background.
	TargetOptions t;
	t.pose << 0.1, 0.05, 0.7, 20, 25, 30;
	t.pose.tail<3>() *= M_PI / 180;
	render(TargetType::Point, Background::Texture, t.initialPose(), "vision_point.png");
}

TEST(VisionDocImages, Line)
{
	// At 0.6 m, pitched 50 deg: the stripe narrows as it recedes.
	TargetOptions t;
	t.pose << 0.05, 0.05, 0.6, 70, 50, 0;
	t.pose.tail<3>() *= M_PI / 180;
	render(TargetType::Line, Background::Uniform, t.initialPose(), "vision_line.png");
}
