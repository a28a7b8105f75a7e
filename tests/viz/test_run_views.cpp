/// Whole runs (experiment::Experiment) and what they record for the eyes:
/// - the overlay changes the recorded images only: trace.csv is byte
///   identical with overlay true and false, the rawlog's images are colour
///   with it and grey without, equal away from the marks;
/// - <name>.3Dscene, read back with mrpt::opengl, holds the documented
///   objects: the boxes at the [robot] limits and eq. (15) thresholds, the
///   start and end camera frames at the closed-form fMc (afma6::fMc) of the
///   trace's first and last joint positions, the camera path through those
///   positions coloured from blue to red, the target at its configured
///   pose, and a moving target's path displaced as its motion schedule says.

#include <tfservo/experiment/Experiment.h>
#include <tfservo/record/RawlogWriter.h>
#include <tfservo/record/TraceReader.h>
#include <tfservo/robot/afma6_closed_form.h>
#include <tfservo/viz/RunScene.h>

#include <gtest/gtest.h>
#include <mrpt/obs/CObservationImage.h>
#include <mrpt/opengl/CBox.h>
#include <mrpt/opengl/CCamera.h>
#include <mrpt/opengl/CFrustum.h>
#include <mrpt/opengl/COpenGLScene.h>
#include <mrpt/opengl/CSetOfLines.h>
#include <mrpt/opengl/CSetOfObjects.h>
#include <mrpt/opengl/CTexturedPlane.h>
#include <mrpt/poses/CPose3D.h>
#include <mrpt/system/COutputLogger.h>

#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>

#include "mrpt_pose.h"

using namespace tfservo;
namespace fs = std::filesystem;

namespace
{
fs::path scratch(const std::string& name)
{
	const fs::path p = fs::temp_directory_path() / ("tfservo_test_viz_" + std::to_string(getpid())) / name;
	fs::remove_all(p);
	fs::create_directories(p);
	return p;
}

std::string readBytes(const fs::path& p)
{
	std::ifstream f(p, std::ios::binary);
	std::stringstream s;
	s << f.rdbuf();
	return s.str();
}

/// The guessed-target experiments: their image regions and target poses are
/// those the checks below were worked out for (the target seen near the
/// image centre, the bottom rows free of marks).
experiment::ExperimentConfig paperConfig(const std::string& name, std::vector<std::string> overrides)
{
	return experiment::ExperimentConfig::load(
		std::string(TFSERVO_SOURCE_DIR) + "/ini/paper-guessed/" + name + ".ini", overrides);
}

experiment::RunSummary run(const experiment::ExperimentConfig& c, const fs::path& out)
{
	mrpt::system::COutputLogger log("test_run_views");
	log.setMinLoggingLevel(mrpt::system::LVL_ERROR);
	return experiment::Experiment(c).run(out.string(), nullptr, log);
}

std::vector<mrpt::img::CImage> images(const fs::path& rawlog)
{
	std::vector<mrpt::img::CImage> out;
	for (const auto& o : record::readRawlog(rawlog.string()))
		if (auto img = std::dynamic_pointer_cast<mrpt::obs::CObservationImage>(o)) out.push_back(img->image);
	return out;
}

Vector6d traceQ(const record::TraceReader& trace, std::size_t row)
{
	Vector6d q;
	for (int i = 0; i < 6; ++i) q[i] = trace.column("q" + std::to_string(i + 1))[row];
	return q;
}

template <class T>
std::shared_ptr<T> object(mrpt::opengl::COpenGLScene& scene, const char* name)
{
	auto o = std::dynamic_pointer_cast<T>(scene.getByName(name));
	EXPECT_TRUE(o) << name << " missing or of another class";
	return o;
}

void expectPoint(const mrpt::math::TPoint3D& p, const Eigen::Vector3d& expected, double tol, const std::string& what)
{
	EXPECT_NEAR(p.x, expected.x(), tol) << what;
	EXPECT_NEAR(p.y, expected.y(), tol) << what;
	EXPECT_NEAR(p.z, expected.z(), tol) << what;
}

/// The scene stores poses in single precision.
constexpr double kPoseTol = 1e-5;
}  // namespace

TEST(RecordedOverlay, TraceByteIdenticalImagesColourOnlyWithOverlay)
{
	std::string traces[2];
	std::vector<mrpt::img::CImage> recorded[2];
	for (const bool overlay : {false, true})
	{
		const auto c = paperConfig(
			"table1_thresholds", {"features.source=image", "experiment.max_frames=40", "output.images=inline",
								  std::string("output.overlay=") + (overlay ? "true" : "false")});
		const fs::path out = scratch(std::string("overlay_") + (overlay ? "on" : "off"));
		EXPECT_EQ(run(c, out).frames, 40);
		traces[overlay] = readBytes(out / "trace.csv");
		recorded[overlay] = images(out / "table1_thresholds.rawlog");
	}
	ASSERT_FALSE(traces[0].empty());
	EXPECT_TRUE(traces[0] == traces[1]) << "trace.csv differs with the overlay";
	ASSERT_EQ(recorded[0].size(), 40u);
	ASSERT_EQ(recorded[1].size(), 40u);
	for (std::size_t k = 0; k < 40; k += 13)
	{
		const cv::Mat clean = recorded[0][k].asCvMat<cv::Mat>(mrpt::img::SHALLOW_COPY);
		const cv::Mat drawn = recorded[1][k].asCvMat<cv::Mat>(mrpt::img::SHALLOW_COPY);
		ASSERT_EQ(clean.type(), CV_8UC1) << k;
		ASSERT_EQ(drawn.type(), CV_8UC3) << k;
		// The bottom rows hold no mark at the Table 1 start: the same grey.
		for (int v = 440; v < 480; v += 7)
			for (int u = 0; u < 640; u += 31)
			{
				const uint8_t g = clean.at<uint8_t>(v, u);
				EXPECT_EQ(drawn.at<cv::Vec3b>(v, u), cv::Vec3b(g, g, g)) << k << " " << u << "," << v;
			}
		// The legend band is drawn over the top rows.
		EXPECT_EQ(drawn.at<cv::Vec3b>(2, 630), cv::Vec3b(40, 40, 40)) << k;
	}
}

TEST(RecordedOverlay, ExternalImagesAreColourPngs)
{
	const auto c =
		paperConfig("line_thresholds", {"features.source=image", "experiment.max_frames=5", "output.images=external"});
	const fs::path out = scratch("overlay_external");
	run(c, out);
	mrpt::img::CImage png;
	ASSERT_TRUE(png.loadFromFile((out / "line_thresholds_Images" / "img_CAMERA_000004.png").string()));
	EXPECT_TRUE(png.isColor());
}

TEST(RunScene3D, ObjectsAtTheTracePoses)
{
	const auto c = paperConfig("table1_thresholds", {"features.source=projection", "experiment.max_frames=60"});
	const fs::path out = scratch("scene_static");
	const experiment::RunSummary s = run(c, out);
	const record::TraceReader trace((out / "trace.csv").string());
	ASSERT_EQ(trace.rows(), static_cast<std::size_t>(s.frames));
	const int frames = s.frames;

	mrpt::opengl::COpenGLScene scene;
	ASSERT_TRUE(scene.loadFromFile((out / "table1_thresholds.3Dscene").string()));

	// base: the robot base frame (z down) shown z up, a half turn about x.
	auto base = object<mrpt::opengl::CSetOfObjects>(scene, "base");
	ASSERT_TRUE(base);
	const Eigen::Matrix4d display = test::matrix(mrpt::poses::CPose3D(base->getPose()));
	const Eigen::Matrix3d half_turn_x = Eigen::Vector3d(1, -1, -1).asDiagonal();
	EXPECT_TRUE((display.topLeftCorner<3, 3>().isApprox(half_turn_x, 1e-6)));
	EXPECT_TRUE((display.topRightCorner<3, 1>().isZero()));
	EXPECT_TRUE(object<mrpt::opengl::CSetOfObjects>(scene, "world_frame"));
	// The view SceneViewer3D starts from (a CCamera keeps no name).
	EXPECT_TRUE(scene.getByClass<mrpt::opengl::CCamera>());

	// The boxes: [q_min, q_max] and eq. (15)'s [q_min + rho r, q_max - rho r].
	const Vector6d lo = c.robot.limits.q_min, hi = c.robot.limits.q_max;
	const double rho = c.controller.secondary.rho;
	mrpt::math::TPoint3D a, b;
	auto workspace = object<mrpt::opengl::CBox>(scene, "workspace");
	ASSERT_TRUE(workspace);
	workspace->getBoxCorners(a, b);
	expectPoint(a, lo.head<3>(), 1e-6, "workspace min");
	expectPoint(b, hi.head<3>(), 1e-6, "workspace max");
	EXPECT_TRUE(workspace->isWireframe());
	auto activation = object<mrpt::opengl::CBox>(scene, "activation_box");
	ASSERT_TRUE(activation);
	activation->getBoxCorners(a, b);
	for (int i = 0; i < 3; ++i)
	{
		EXPECT_NEAR((&a.x)[i], lo[i] + rho * (hi[i] - lo[i]), 1e-6) << i;
		EXPECT_NEAR((&b.x)[i], hi[i] - rho * (hi[i] - lo[i]), 1e-6) << i;
	}

	// The camera frames at the closed-form fMc of the trace's q.
	const robot::GantryGeometry g = c.robot.gantry().geometry();
	const Eigen::Isometry3d fMc_first = robot::afma6::fMc(g, traceQ(trace, 0));
	const Eigen::Isometry3d fMc_last = robot::afma6::fMc(g, traceQ(trace, frames - 1));
	EXPECT_GT((fMc_first.translation() - fMc_last.translation()).norm(), 0.01);	 // the camera moved
	for (const auto& [name, pose] : {std::pair{"camera_start", fMc_first}, std::pair{"camera_end", fMc_last}})
	{
		auto cam = object<mrpt::opengl::CSetOfObjects>(scene, name);
		ASSERT_TRUE(cam);
		EXPECT_TRUE(test::matrix(mrpt::poses::CPose3D(cam->getPose())).isApprox(pose.matrix(), kPoseTol)) << name;
		int frustums = 0;
		for (const auto& o : *cam) frustums += std::dynamic_pointer_cast<mrpt::opengl::CFrustum>(o) != nullptr;
		EXPECT_EQ(frustums, 1) << name;
	}

	// The path: every frame's camera centre, in order, blue to red.
	auto path = object<mrpt::opengl::CSetOfObjects>(scene, "camera_path");
	ASSERT_TRUE(path);
	std::vector<mrpt::opengl::CSetOfLines::Ptr> pieces;
	for (const auto& o : *path)
	{
		auto lines = std::dynamic_pointer_cast<mrpt::opengl::CSetOfLines>(o);
		ASSERT_TRUE(lines);
		pieces.push_back(lines);
	}
	ASSERT_EQ(pieces.size(), static_cast<std::size_t>(viz::RunScene::kPathColours));
	int k = 0;
	for (const auto& piece : pieces)
		for (std::size_t i = 0; i < piece->size(); ++i, ++k)
		{
			double x0, y0, z0, x1, y1, z1;
			piece->getLineByIndex(i, x0, y0, z0, x1, y1, z1);
			expectPoint(
				{x0, y0, z0}, robot::afma6::fMc(g, traceQ(trace, k)).translation(), kPoseTol,
				"path " + std::to_string(k));
			expectPoint(
				{x1, y1, z1}, robot::afma6::fMc(g, traceQ(trace, k + 1)).translation(), kPoseTol,
				"path " + std::to_string(k));
		}
	EXPECT_EQ(k, frames - 1);
	const auto first = pieces.front()->getColor_u8(), last = pieces.back()->getColor_u8();
	EXPECT_GT(first.B, first.R);
	EXPECT_GT(last.R, last.B);

	// The target: the tag with its quiet zone (tag36h11: 10 cells, the
	// border 8 of them) at fMc(q_init) * the [target] pose (camera_init).
	auto target = object<mrpt::opengl::CTexturedPlane>(scene, "target");
	ASSERT_TRUE(target);
	float x_min, x_max, y_min, y_max;
	target->getPlaneCorners(x_min, x_max, y_min, y_max);
	const double half = 0.5 * c.target.size_m * 10 / 8;
	EXPECT_NEAR(x_min, -half, 1e-6);
	EXPECT_NEAR(x_max, half, 1e-6);
	EXPECT_NEAR(y_min, -half, 1e-6);
	EXPECT_NEAR(y_max, half, 1e-6);
	EXPECT_EQ(target->getTextureImage().getWidth(), 10u);
	ASSERT_EQ(c.target.pose_frame, vision::PoseFrame::CameraInit);
	const Vector6d tp = c.target.pose;
	const Eigen::Matrix4d fMt = robot::afma6::fMc(g, c.robot.q_init).matrix() *
								test::matrix(mrpt::poses::CPose3D(tp[0], tp[1], tp[2], tp[3], tp[4], tp[5]));
	EXPECT_TRUE(test::matrix(mrpt::poses::CPose3D(target->getPose())).isApprox(fMt, kPoseTol));
	// A static target leaves no path.
	EXPECT_FALSE(scene.getByName("target_path"));
}

TEST(RunScene3D, MovingTargetPathFollowsTheSchedule)
{
	// tracking_thresholds: still until 6 s, then 0.03 m/s along the base x
	// until 10 s; 250 frames end at t = 9.96 s, 3.96 s of motion.
	const auto c = paperConfig("tracking_thresholds", {"features.source=projection", "experiment.max_frames=250"});
	ASSERT_EQ(c.target.motion_schedule.front().t_s, 6);
	ASSERT_EQ(c.target.motion_schedule.front().v_mps, Eigen::Vector3d(0.03, 0, 0));
	const fs::path out = scratch("scene_moving");
	const experiment::RunSummary s = run(c, out);
	ASSERT_EQ(s.frames, 250);
	mrpt::opengl::COpenGLScene scene;
	ASSERT_TRUE(scene.loadFromFile((out / "tracking_thresholds.3Dscene").string()));
	auto path = object<mrpt::opengl::CSetOfLines>(scene, "target_path");
	ASSERT_TRUE(path);
	ASSERT_EQ(path->size(), 249u);
	double x0, y0, z0, x1, y1, z1, u0, v0, w0;
	path->getLineByIndex(0, x0, y0, z0, u0, v0, w0);
	path->getLineByIndex(248, u0, v0, w0, x1, y1, z1);
	EXPECT_NEAR(x1 - x0, 0.03 * 3.96, 1e-5);
	EXPECT_NEAR(y1 - y0, 0, 1e-6);
	EXPECT_NEAR(z1 - z0, 0, 1e-6);
	auto target = object<mrpt::opengl::CTexturedPlane>(scene, "target");
	ASSERT_TRUE(target);
	const auto p = target->getPose();
	expectPoint({p.x, p.y, p.z}, Eigen::Vector3d(x1, y1, z1), kPoseTol, "target at its last pose");
}

TEST(RunScene3D, OffWritesNoFile)
{
	const auto c = paperConfig(
		"table1_thresholds", {"features.source=projection", "experiment.max_frames=3", "output.scene3d=false"});
	const fs::path out = scratch("scene_off");
	run(c, out);
	EXPECT_TRUE(fs::exists(out / "summary.json"));
	EXPECT_FALSE(fs::exists(out / "table1_thresholds.3Dscene"));
}

TEST(RunScene3D, APathPastItsBoundKeepsEveryFrameOfAStrideAndTheNewest)
{
	// Frame k at (k, 0, 0): whatever the count, the path holds at most
	// kMaxPathPoints + 1 points, frame 0 first, every stride-th frame in
	// order, the newest frame last; up to the bound, every frame.
	constexpr int kMax = viz::RunScene::kMaxPathPoints;
	viz::RunScene::Path path;
	path.reserve(std::numeric_limits<int>::max());	// before: a reserve of 2^31 points, bad_alloc
	std::size_t capacity = 0;
	for (int k = 0; k < 5 * kMax + 7; ++k)
	{
		path.add(Eigen::Vector3d(k, 0, 0));
		if (k == 0) capacity = path.points().capacity();
		const std::vector<Eigen::Vector3d>& p = path.points();
		const int stride = path.stride();
		if (k + 1 == kMax - 1 || k + 1 == kMax || k + 1 == 2 * kMax + 1 || k % 99991 == 0 || k == 5 * kMax + 6)
		{
			SCOPED_TRACE(k);
			ASSERT_LE(p.size(), static_cast<std::size_t>(kMax) + 1);
			if (k < kMax - 1) ASSERT_EQ(stride, 1);
			EXPECT_EQ(p.back().x(), k);
			for (std::size_t i = 0; i + 1 < p.size(); ++i) ASSERT_EQ(p[i].x(), static_cast<double>(i) * stride);
			// The last kept frame of the stride is within one stride of the newest.
			if (p.size() > 1) EXPECT_LE(k - p[p.size() - 2].x(), stride);
		}
	}
	EXPECT_EQ(path.points().capacity(), capacity);	// no allocation after the first frame
	EXPECT_EQ(capacity, static_cast<std::size_t>(kMax) + 1);
}
