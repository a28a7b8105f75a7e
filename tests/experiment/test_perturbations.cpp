/// The conditions of a real cell in the closed loop: a command that acts
/// latency_frames frames after it was computed (the trace's rates, shifted,
/// are the robot's motion), images lost at frame_drop_rate (a binomial
/// count, seeded), the controller's model apart from the truth (intrinsics
/// by hand from the wrong K, the mount's Jacobian by finite differences of
/// the believed camera, the encoders' sd by a chi-square bound), the
/// camera's defects (blur, illumination) against the sharp image's
/// detection, and values that cannot work refused naming their key.

#include <tfservo/config/ConfigError.h>
#include <tfservo/experiment/Experiment.h>
#include <tfservo/experiment/FeatureExtractor.h>
#include <tfservo/render/Scene.h>
#include <tfservo/robot/ControllerBelief.h>
#include <tfservo/robot/Robot.h>
#include <tfservo/test/poses.h>
#include <tfservo/test/scratch.h>
#include <tfservo/vision/TagDetector.h>
#include <tfservo/vision/line_convention.h>
#include <tfservo/vision/projection.h>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cmath>
#include <fstream>

using namespace tfservo;

namespace
{
experiment::ExperimentConfig noAvoidance(std::vector<std::string> more = {})
{
	// Away from every limit and rate bound: the robot applies its command
	// exactly, q(k+1) = q(k) + T qdot.
	std::vector<std::string> overrides{
		"features.source=projection", "output.rawlog=false", "robot.q_init=[0 0 0 0 30 0]"};
	overrides.insert(overrides.end(), more.begin(), more.end());
	return experiment::ExperimentConfig::load(
		std::string(TFSERVO_SOURCE_DIR) + "/ini/paper-guessed/table1_none.ini", overrides);
}

/// Every frame's record (q, the computed qdot, whether the target was seen).
std::vector<FrameRecord> frames(const experiment::ExperimentConfig& c)
{
	mrpt::system::COutputLogger log;
	experiment::ExperimentSession session(c, "", nullptr, log);
	std::vector<FrameRecord> out;
	while (session.step()) out.push_back(session.lastFrame().frame);
	out.push_back(session.lastFrame().frame);
	return out;
}

/// "key: expected" of the error that refuses `overrides`, "accepted"
/// without one; the error must be in `section`.
std::string refusal(const std::vector<std::string>& overrides, const std::string& section = "experiment")
{
	try
	{
		noAvoidance(overrides);
	}
	catch (const config::ConfigError& e)
	{
		EXPECT_EQ(e.section(), section);
		return e.key() + ": " + e.expected();
	}
	return "accepted";
}

experiment::ExperimentConfig shipped(const std::string& ini, std::vector<std::string> overrides = {})
{
	return experiment::ExperimentConfig::load(std::string(TFSERVO_SOURCE_DIR) + "/ini/" + ini, overrides);
}

/// The pose of frame a, moved by the twist xi (v, omega in a's own frame)
/// for unit time: the finite-difference reference of a camera's twist.
Eigen::Vector<double, 6> twistBetween(const Eigen::Isometry3d& before, const Eigen::Isometry3d& after, double dt)
{
	const Eigen::Isometry3d delta = before.inverse() * after;
	const Eigen::AngleAxisd turn(delta.linear());
	Eigen::Vector<double, 6> xi;
	xi << delta.translation() / dt, turn.angle() * turn.axis() / dt;
	return xi;
}
}  // namespace

TEST(Perturbations, LatencyDelaysTheAppliedRatesByExactlyItsFrames)
{
	for (const int d : {0, 1, 4})
	{
		const auto c = noAvoidance({"experiment.latency_frames=" + std::to_string(d)});
		const auto f = frames(c);
		ASSERT_GT(f.size(), 100u);
		const double T = c.experiment.frame_period_s;
		for (std::size_t k = 0; k + 1 < f.size(); ++k)
			for (int j = 0; j < 6; ++j)
			{
				const double applied = (f[k + 1].q[j] - f[k].q[j]) / T;
				const double sent = k >= static_cast<std::size_t>(d) ? f[k - static_cast<std::size_t>(d)].qdot[j] : 0.0;
				ASSERT_NEAR(applied, sent, 1e-12) << "latency " << d << ", frame " << k << ", joint " << j + 1;
			}
	}
}

TEST(Perturbations, FramesAreDroppedAtTheirRateReproducibly)
{
	// 1,000 frames that do not converge; a lost target never ends the run.
	const std::vector<std::string> long_run{
		"experiment.frame_drop_rate=0.2", "experiment.max_frames=1000", "experiment.stop_error_px=1e-12",
		"experiment.lost_frames_max=1000"};
	auto lost = [](const std::vector<FrameRecord>& f) {
		std::vector<bool> v;
		for (const auto& r : f) v.push_back(!r.found);
		return v;
	};
	const auto f = frames(noAvoidance(long_run));
	ASSERT_EQ(f.size(), 1000u);
	const auto dropped = lost(f);
	const auto n = std::count(dropped.begin(), dropped.end(), true);
	// Binomial(1000, 0.2): mean 200, sd 12.6; 4 sd.
	EXPECT_NEAR(static_cast<double>(n), 200.0, 51.0);
	// A dropped frame sends no command.
	for (const auto& r : f)
		if (!r.found)
		{
			EXPECT_EQ(r.qdot.norm(), 0.0) << r.k;
		}
	EXPECT_EQ(lost(frames(noAvoidance(long_run))), dropped);  // the seed fixes them
	auto other = long_run;
	other.push_back("experiment.seed=2");
	EXPECT_NE(lost(frames(noAvoidance(other))), dropped);
}

TEST(Perturbations, ValuesThatCannotWorkAreRefusedNamingTheirKey)
{
	EXPECT_EQ(
		refusal({"experiment.latency_frames=3000"}),
		"latency_frames: fewer frames than max_frames = 3000 (no command would ever act)");
	EXPECT_NE(refusal({"experiment.latency_frames=-1"}).find("latency_frames: an integer in [0"), std::string::npos);
	EXPECT_EQ(refusal({"experiment.frame_drop_rate=1"}), "frame_drop_rate: a number in [0, 1)");
	EXPECT_EQ(refusal({"experiment.frame_drop_rate=-0.1"}), "frame_drop_rate: a number in [0, 1)");
	EXPECT_EQ(refusal({"experiment.latency_frames=2", "experiment.frame_drop_rate=0.5"}), "accepted");
}

TEST(Perturbations, IntrinsicsErrorNormalizesTheMeasuredPixelsWithTheWrongK)
{
	vision::CameraOptions camera;
	camera.controller_intrinsics_error << 0.1, -0.05, 8, -6;  // fx +10 %, fy -5 %, cx +8 px, cy -6 px
	const vision::Intrinsics& K = camera.intrinsics;
	const double fx = 1.1 * K.fx, fy = 0.95 * K.fy, cx = K.cx + 8, cy = K.cy - 6;
	for (const vision::FeatureSource source : {vision::FeatureSource::Projection, vision::FeatureSource::Image})
	{
		vision::TargetOptions target;
		target.type = vision::TargetType::Corners;
		vision::FeatureOptions features;
		features.source = source;
		experiment::FeatureExtractor extractor(camera, target, features, 0);
		const Eigen::Isometry3d cMt = test::poseAlongRay(K, 250, 300, 0.8, 0.3, 1.0, 0.4);
		const vision::FeatureMeasurement& m = extractor.measure(cMt);
		ASSERT_TRUE(m.found);
		// By hand: the true pinhole gives each corner's pixel, the wrong K
		// normalizes it.
		const auto corners = vision::tagCorners(target.size_m);
		for (std::size_t i = 0; i < 4; ++i)
		{
			const Eigen::Vector3d P = cMt * corners[i];
			const double u = K.cx + K.fx * P.x() / P.z(), v = K.cy + K.fy * P.y() / P.z();
			const double tolerance_px = source == vision::FeatureSource::Projection ? 1e-9 : 0.1;
			EXPECT_NEAR(m.corners_px[i].x(), u, tolerance_px);
			EXPECT_NEAR(m.corners_px[i].y(), v, tolerance_px);
			EXPECT_NEAR(m.corners[i].x(), (m.corners_px[i].x() - cx) / fx, 1e-12);
			EXPECT_NEAR(m.corners[i].y(), (m.corners_px[i].y() - cy) / fy, 1e-12);
			EXPECT_NEAR(m.corners[i].x(), (u - cx) / fx, tolerance_px / fx);
		}
		EXPECT_NEAR(m.s.x(), (m.s_px.x() - cx) / fx, 1e-12);
		EXPECT_NEAR(m.s.y(), (m.s_px.y() - cy) / fy, 1e-12);
	}
	// A line: the true image line, written in the wrong K's normalized
	// coordinates; its points (u, v) satisfy x cos + y sin = rho there.
	vision::TargetOptions line;
	line.type = vision::TargetType::Line;
	vision::FeatureOptions projection;
	projection.source = vision::FeatureSource::Projection;
	projection.desired = {0, 90};
	experiment::FeatureExtractor extractor(camera, line, projection, 0);
	Eigen::Isometry3d cMt = Eigen::Isometry3d::Identity();
	cMt.linear() = Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitZ()).toRotationMatrix();
	cMt.translation() << 0.05, 0.02, 1.0;
	const vision::FeatureMeasurement& m = extractor.measure(cMt);
	ASSERT_TRUE(m.found);
	for (const double t : {-0.3, 0.0, 0.4})
	{
		const Eigen::Vector3d P = cMt * Eigen::Vector3d(t, 0, 0);
		const double u = K.cx + K.fx * P.x() / P.z(), v = K.cy + K.fy * P.y() / P.z();
		const double x = (u - cx) / fx, y = (v - cy) / fy;
		EXPECT_NEAR(x * std::cos(m.s.y()) + y * std::sin(m.s.y()), m.s.x(), 1e-12);
	}
}

TEST(Perturbations, MountErrorJacobianIsTheBelievedCamerasTwistByFiniteDifferences)
{
	// The believed camera is the true one moved by E (R = Rx Ry Rz, then t):
	// its twist per joint rate, by central differences of the model, is the
	// Jacobian the controller is handed.
	for (const std::string ini : {"paper-guessed/table1_none.ini", "robot/ur5e_point.ini", "robot/panda_point.ini"})
	{
		const auto c = shipped(
			ini,
			{"robot.controller_mount_error_rxyz_deg=[3 -5 8]", "robot.controller_mount_error_t_m=[0.01 -0.02 0.03]"});
		const auto robot = robot::makeRobot(c.robot);
		robot::ControllerBelief belief(c.robot, 1);
		ASSERT_FALSE(belief.exact());
		const Eigen::Isometry3d E = c.robot.controllerMountError();
		const JointVectorX q = c.robot.q_init;
		const robot::RobotKinematics truth = robot->kinematics(SingularityMeasure::Manipulability, false);
		const robot::RobotKinematics believed =
			belief.kinematics(*robot, belief.readJoints(q), truth, SingularityMeasure::Manipulability, false);
		EXPECT_TRUE(believed.fMc.isApprox(truth.fMc, 0)) << ini << ": the scene stays the truth";
		const double h = 1e-6;
		for (int j = 0; j < q.size(); ++j)
		{
			JointVectorX plus = q, minus = q;
			plus[j] += h;
			minus[j] -= h;
			const Eigen::Isometry3d before =
				robot->kinematicsAt(minus, SingularityMeasure::Manipulability, false).fMc * E;
			const Eigen::Isometry3d after =
				robot->kinematicsAt(plus, SingularityMeasure::Manipulability, false).fMc * E;
			// The twist of the believed frame over 2h, in its frame halfway.
			const Eigen::Isometry3d middle = robot->kinematicsAt(q, SingularityMeasure::Manipulability, false).fMc * E;
			const Eigen::Vector<double, 6> xi_before = twistBetween(middle, after, h);
			const Eigen::Vector<double, 6> xi_after = -twistBetween(middle, before, h);
			const Eigen::Vector<double, 6> fd = 0.5 * (xi_before + xi_after);
			for (int r = 0; r < 6; ++r)
				EXPECT_NEAR(believed.J(r, j), fd[r], 1e-6) << ini << ", row " << r << ", joint " << j + 1;
		}
		// det J is a frame's invariant: the measure is the truth's.
		EXPECT_NEAR(believed.singularity, truth.singularity, 1e-12 * std::max(1.0, std::abs(truth.singularity)));
	}
}

TEST(Perturbations, EncoderNoiseHasItsSdAndBiasOverTenThousandReadings)
{
	const auto c = shipped(
		"robot/panda_point.ini",
		{"robot.joint_encoder_noise=[0.1 0.2 0.05 0.3 0 0.1 1]", "robot.joint_encoder_bias=[0.5 0 -0.2 0 0.1 0 0]"});
	robot::ControllerBelief belief(c.robot, 7);
	const JointVectorX q = c.robot.q_init;
	const int n = 10000;
	const int N = static_cast<int>(q.size());
	Eigen::VectorXd sum = Eigen::VectorXd::Zero(N), sum2 = Eigen::VectorXd::Zero(N);
	for (int k = 0; k < n; ++k)
	{
		const JointVectorX e = belief.readJoints(q) - q;
		sum += e;
		sum2 += e.cwiseProduct(e);
	}
	for (int j = 0; j < N; ++j)
	{
		const double sd = c.robot.joint_encoder_noise[j], bias = c.robot.joint_encoder_bias[j];
		const double mean = sum[j] / n;
		if (sd == 0)
		{
			EXPECT_NEAR(sum2[j] / n, bias * bias, 1e-12 * bias * bias) << "joint " << j + 1 << ": the bias alone";
			continue;
		}
		// (n - 1) s^2 / sd^2 is chi-square with n - 1 degrees of freedom:
		// within 4 of its standard deviations sqrt(2 (n - 1)) of n - 1.
		const double s2 = (sum2[j] - n * mean * mean) / (n - 1);
		const double chi2 = (n - 1) * s2 / (sd * sd);
		EXPECT_NEAR(chi2, n - 1, 4 * std::sqrt(2.0 * (n - 1))) << "joint " << j + 1;
		EXPECT_NEAR(mean, bias, 4 * sd / std::sqrt(n)) << "joint " << j + 1;
	}
	// Seeded: the same seed reads the same sequence.
	robot::ControllerBelief a(c.robot, 3), b(c.robot, 3);
	for (int k = 0; k < 10; ++k) ASSERT_EQ(a.readJoints(q), b.readJoints(q));
}

TEST(Perturbations, AnEncoderBiasOnlyTheJointLimitCostSeesLeavesThePrimaryTaskAlone)
{
	// The gantry's camera Jacobian does not depend on the slides q1..q3: with
	// no avoidance a bias on them changes nothing, with the thresholds it
	// moves the cost, and a bias on the wrist changes the task itself.
	const auto ideal = frames(noAvoidance());
	const auto slides = frames(noAvoidance({"robot.joint_encoder_bias=[0.05 -0.03 0.02 0 0 0]"}));
	ASSERT_EQ(slides.size(), ideal.size());
	// Equal to rounding: the probe's camera origin is elsewhere.
	for (std::size_t k = 0; k < ideal.size(); ++k)
		ASSERT_LT((slides[k].qdot - ideal[k].qdot).norm(), 1e-9) << "frame " << k;
	const auto wrist = frames(noAvoidance({"robot.joint_encoder_bias=[0 0 0 0 2 0]"}));
	EXPECT_GT((wrist[1].qdot - ideal[1].qdot).norm(), 1e-6);
	// The bias reads q1 5 mm from its upper limit, inside its threshold.
	const auto thresholds = frames(noAvoidance({"controller.secondary=thresholds"}));
	const double q1_max_m = noAvoidance().robot.limits.q_max[0];
	const auto thresholds_biased = frames(noAvoidance(
		{"controller.secondary=thresholds",
		 "robot.joint_encoder_bias=[" + config::formatDouble(q1_max_m - 0.005) + " 0 0 0 0 0]"}));
	EXPECT_GT((thresholds_biased[1].qdot - thresholds[1].qdot).norm(), 1e-9);
}

TEST(Perturbations, DepthScaleHandsTheControllerTheScenesDepthsTimesIt)
{
	// The first command with true depths times s is the one of the assumed
	// depth s Z0, Z0 the first frame's true depth (a point's current and
	// desired depths are its measured one).
	const auto truth = frames(noAvoidance({"controller.depth_source=true"}));
	mrpt::system::COutputLogger log;
	const auto first = noAvoidance({"controller.depth_source=true"});
	experiment::ExperimentSession session(first, "", nullptr, log);
	session.step();
	const double Z0 = session.lastFrame().measurement.depth_m;
	ASSERT_GT(Z0, 0.1);
	for (const double s : {0.5, 2.0})
	{
		const auto scaled =
			frames(noAvoidance({"controller.depth_source=true", "controller.depth_scale=" + std::to_string(s)}));
		const auto assumed = frames(noAvoidance({"controller.depth_m=" + config::formatDouble(s * Z0)}));
		for (int j = 0; j < 6; ++j) EXPECT_NEAR(scaled[0].qdot[j], assumed[0].qdot[j], 1e-12) << "scale " << s;
		EXPECT_GT((scaled[0].qdot - truth[0].qdot).norm(), 1e-6) << "scale " << s;
	}
}

TEST(Perturbations, BlurKeepsTheTagCentroidWithinATenthOfAPixel)
{
	// The blur spreads the image's grey levels without moving their mass:
	// the centroid of the darkness around the tag stays where it was. The
	// detector's centre moves more where the tag is tilted (its corners
	// are rounded off): within 0.1 px in the median, as docs/robustness.md
	// says.
	vision::CameraOptions sharp, blurred;
	blurred.blur_sigma_px = 1;
	vision::TargetOptions target;
	vision::FeatureOptions features;
	features.roi_margin_px = 0;
	const vision::Intrinsics& K = sharp.intrinsics;
	std::mt19937 rng(5);
	std::vector<double> detector_shift;
	for (int i = 0; i < 40; ++i)
	{
		const Eigen::Isometry3d cMt = test::randomPose(K, rng);
		const vision::FeatureMeasurement truth = vision::projectPoint(cMt, target.size_m, K);
		if (!truth.found) continue;
		render::Scene a(sharp, target, 0), b(blurred, target, 0);
		cv::Mat ia, ib;
		a.render(cMt, ia);
		b.render(cMt, ib);
		// The tag's box, 10 px (10 sigma) wider on every side, inside the image.
		double u0 = K.width, v0 = K.height, u1 = 0, v1 = 0;
		for (const auto& c : truth.corners_px)
		{
			u0 = std::min(u0, c.x()), v0 = std::min(v0, c.y());
			u1 = std::max(u1, c.x()), v1 = std::max(v1, c.y());
		}
		if (u0 < 10 || v0 < 10 || u1 > K.width - 11 || v1 > K.height - 11) continue;
		auto centroid = [&](const cv::Mat& image) {
			Eigen::Vector2d sum = Eigen::Vector2d::Zero();
			double mass = 0;
			for (int v = static_cast<int>(v0) - 10; v <= static_cast<int>(v1) + 10; ++v)
				for (int u = static_cast<int>(u0) - 10; u <= static_cast<int>(u1) + 10; ++u)
				{
					const double dark = 255.0 - image.at<std::uint8_t>(v, u);
					sum += dark * Eigen::Vector2d(u, v);
					mass += dark;
				}
			return Eigen::Vector2d(sum / mass);
		};
		EXPECT_LT((centroid(ia) - centroid(ib)).norm(), 0.1) << "pose " << i;
		experiment::FeatureExtractor ea(sharp, target, features, 0), eb(blurred, target, features, 0);
		const vision::FeatureMeasurement& ma = ea.measure(cMt);
		const vision::FeatureMeasurement& mb = eb.measure(cMt);
		if (ma.found && mb.found) detector_shift.push_back((ma.s_px - mb.s_px).norm());
	}
	ASSERT_GE(detector_shift.size(), 15u);
	EXPECT_LT(test::median(detector_shift), 0.1);
}

TEST(Perturbations, GainAndOffsetLightTheImageAndTheTagIsStillFoundWhereItIs)
{
	vision::CameraOptions plain, lit;
	lit.gain = 0.6;
	lit.offset = 40;
	vision::TargetOptions target;
	const Eigen::Isometry3d cMt = test::poseAlongRay(plain.intrinsics, 300, 220, 0.7, 0.2, 0.5, 0.3);
	render::Scene a(plain, target, 1), b(lit, target, 1);
	cv::Mat ia, ib;
	a.render(cMt, ia);
	b.render(cMt, ib);
	cv::Mat expected;
	ia.convertTo(expected, -1, 0.6, 40);
	EXPECT_EQ(cv::norm(ib, expected, cv::NORM_INF), 0.0);
	double lo, hi;
	cv::minMaxLoc(ib, &lo, &hi);
	EXPECT_GE(lo, 40);
	EXPECT_LE(hi, 0.6 * 255 + 40 + 1);
	vision::FeatureOptions features;
	experiment::FeatureExtractor ea(plain, target, features, 1), eb(lit, target, features, 1);
	const vision::FeatureMeasurement& ma = ea.measure(cMt);
	const vision::FeatureMeasurement& mb = eb.measure(cMt);
	ASSERT_TRUE(ma.found && mb.found);
	EXPECT_LT((ma.s_px - mb.s_px).norm(), 0.1);
}

TEST(Perturbations, PixelNoiseHasItsSdOnEachCoordinate)
{
	vision::CameraOptions camera;
	vision::TargetOptions target;
	vision::FeatureOptions noisy;
	noisy.source = vision::FeatureSource::Projection;
	noisy.noise_px = 1.5;
	experiment::FeatureExtractor extractor(camera, target, noisy, 9);
	const Eigen::Isometry3d cMt = test::poseAlongRay(camera.intrinsics, 320, 240, 1.0, 0.1, 0.0, 0.0);
	const vision::FeatureMeasurement truth = vision::projectPoint(cMt, target.size_m, camera.intrinsics);
	const int n = 10000;
	double sum2 = 0;
	for (int k = 0; k < n; ++k)
	{
		const vision::FeatureMeasurement& m = extractor.measure(cMt);
		sum2 += (m.s_px - truth.s_px).squaredNorm();
		ASSERT_NEAR(m.s.x(), camera.intrinsics.normalized(m.s_px).x(), 1e-15);
	}
	// 2n squared normals: chi-square with 2n degrees of freedom.
	EXPECT_NEAR(sum2 / (1.5 * 1.5), 2 * n, 4 * std::sqrt(4.0 * n));
}

TEST(Perturbations, ARunRecordsItsPerturbationsInSummaryJson)
{
	const auto dir = test::scratch("perturbed_run");
	mrpt::system::COutputLogger log;
	experiment::Experiment(noAvoidance(
							   {"output.csv=false", "camera.controller_intrinsics_error=[5 5 0 0]",
								"robot.joint_encoder_noise=[0 0 0 0.1 0.1 0.1]", "experiment.latency_frames=2"}))
		.run(dir.string(), nullptr, log);
	std::ifstream in(dir / "summary.json");
	const auto json = nlohmann::json::parse(in);
	ASSERT_TRUE(json.contains("perturbations"));
	const nlohmann::json expected = {
		{"experiment.latency_frames", "2"},
		{"robot.joint_encoder_noise", "[0 0 0 0.1 0.1 0.1]"},
		{"camera.controller_intrinsics_error", "[5 5 0 0]"}};
	EXPECT_EQ(json["perturbations"], expected);
	// An ideal run's summary has none (its bytes are the earlier ones).
	EXPECT_TRUE(noAvoidance().perturbations().empty());
}

TEST(Perturbations, ModelErrorsThatCannotWorkAreRefusedNamingTheirKey)
{
	EXPECT_EQ(
		refusal({"camera.controller_intrinsics_error=[-100 0 0 0]"}, "camera"),
		"controller_intrinsics_error: errors of fx and fy above -100 % (the controller's K must stay invertible)");
	EXPECT_EQ(
		refusal({"camera.controller_intrinsics_error=[5 5]"}, "camera"),
		"controller_intrinsics_error: 4 numbers in brackets, e.g. [0 0 0 0]");
	EXPECT_EQ(
		refusal({"robot.joint_encoder_noise=[0 0 -1 0 0 0]"}, "robot"),
		"joint_encoder_noise: 6 non-negative numbers (m m m deg deg deg)");
	EXPECT_EQ(
		refusal({"controller.depth_scale=2"}, "controller"),
		"depth_scale: 1 with depth_source = config (the assumed depth is depth_m itself)");
	EXPECT_NE(refusal({"features.noise_px=-1"}, "features").find("noise_px: a number in [0, 100]"), std::string::npos);
	EXPECT_EQ(refusal({"camera.gain=-1"}, "camera"), "gain: a number in [0, 10]");
	try
	{
		shipped("paper-guessed/line_none.ini", {"features.noise_px=1"});
		ADD_FAILURE() << "noise_px with a line accepted";
	}
	catch (const config::ConfigError& e)
	{
		EXPECT_EQ(e.key(), "noise_px");
		EXPECT_NE(e.expected().find("0 with [target] type = line"), std::string::npos) << e.expected();
	}
	EXPECT_EQ(
		refusal(
			{"camera.controller_intrinsics_error=[20 -20 10 -10]", "robot.joint_encoder_bias=[0 0 0 -1 1 0]",
			 "controller.depth_source=true", "controller.depth_scale=0.5", "features.noise_px=2", "camera.offset=-30"},
			""),
		"accepted");
}
