/// The closed loop's parts, each alone (ExperimentSession::Impl::frame() is
/// their sequence):
/// - SimulatedPlant: a command acts latency_frames frames later, one period
///   at a time (ideal servo: q moves by dt times the command of latency
///   frames ago); what the controller reads is the truth without encoder
///   errors, q + bias with a bias, and its noise has the configured sd;
/// - SimulatedSource: the target where [target] puts it at each time, the
///   measurement the exact projection of that pose, frames lost at the
///   configured rate;
/// - VisualTask: the tasks' features, recorded features and image errors by
///   hand;
/// - RunAccumulator: the summary's gathered fields by hand;
/// - SimulatedClock: frame k at k dt.
///
/// And the loop's seams (LoopParts), each used by a part written here as
/// CONTRIBUTING.md's recipes say (a new source, plant or clock is this much
/// code):
/// - a feature source that replays the measurements of an earlier run (a
///   camera's stand-in: it knows no target pose) gives that run again, frame
///   for frame: the loop measures only through its source;
/// - a robot driver's stand-in, a plant that integrates its commands in
///   closed form (q += dt qdot) and asks the model only for kinematics,
///   follows the simulated robot's ideal servo to 1e-9;
/// - a wall clock that paces frames at their period: the same frames, each
///   started no earlier than its time;
/// - a task on one corner of the tag as a point (2 rows, from a corners
///   measurement): its interaction matrix is the corner's (a finite
///   difference of the projection), and the run brings that corner to its
///   goal pixel (the pinhole projection of the recorded poses), recorded
///   with the task's own columns.
/// A plant of the wrong joint count is refused with the counts named, a
/// task whose features the image overlay cannot draw with both counts.

#include <tfservo/experiment/Clock.h>
#include <tfservo/experiment/Experiment.h>
#include <tfservo/experiment/ExperimentConfig.h>
#include <tfservo/experiment/FeatureSource.h>
#include <tfservo/experiment/Plant.h>
#include <tfservo/experiment/RunAccumulator.h>
#include <tfservo/experiment/VisualTask.h>
#include <tfservo/record/TraceReader.h>
#include <tfservo/robot/Robot.h>
#include <tfservo/test/scratch.h>
#include <tfservo/vision/projection.h>

#include <gtest/gtest.h>
#include <mrpt/system/COutputLogger.h>

#include <chrono>
#include <cmath>
#include <filesystem>
#include <thread>
#include <vector>

using namespace tfservo;
using experiment::ExperimentConfig;

namespace
{
ExperimentConfig table1(std::vector<std::string> overrides = {})
{
	overrides.push_back("features.source=projection");
	return ExperimentConfig::load(tfservo::test::paperIni("table1_thresholds"), overrides);
}
}  // namespace

TEST(LoopParts, APlantsCommandActsLatencyFramesLater)
{
	for (const int latency : {0, 1, 3})
	{
		SCOPED_TRACE(latency);
		const ExperimentConfig c = table1({"experiment.latency_frames=" + std::to_string(latency)});
		experiment::SimulatedPlant plant(c);
		const double dt = c.experiment.frame_period_s;
		std::vector<JointVectorX> sent;
		JointVectorX expected = c.robot.q_init;
		for (int k = 0; k < 8; ++k)
		{
			// Small distinct rates, within the limits and the speed limits.
			JointVectorX qdot = JointVectorX::Zero(6);
			qdot[1] = 1e-3 * (k + 1);
			qdot[3] = -2e-3 * (k + 1);
			sent.push_back(qdot);
			plant.command(qdot, dt);
			if (k >= latency) expected += dt * sent[static_cast<std::size_t>(k - latency)];
			EXPECT_TRUE(plant.jointPositions().isApprox(expected, 1e-12)) << k;
			const JointVectorX applied =
				k >= latency ? sent[static_cast<std::size_t>(k - latency)] : JointVectorX::Zero(6);
			EXPECT_TRUE(plant.appliedRates().isApprox(applied, 1e-12)) << k;
		}
	}
}

TEST(LoopParts, WhatTheControllerReadsIsTheTruthBarItsEncodersAndMount)
{
	{
		experiment::SimulatedPlant plant(table1());
		const robot::RobotKinematics truth = plant.sense();
		const experiment::Plant::Reading r = plant.read();
		EXPECT_EQ(r.q, plant.jointPositions());
		EXPECT_EQ(r.kinematics.J, truth.J);
	}
	{
		experiment::SimulatedPlant plant(table1({"robot.joint_encoder_bias=[0.01 0 0 2 0 0]"}));
		plant.sense();
		const JointVectorX q = plant.read().q;
		JointVectorX expected = plant.jointPositions();
		expected[0] += 0.01;
		expected[3] += radiansFromDegrees(2);
		EXPECT_TRUE(q.isApprox(expected, 1e-15));
	}
	{
		// sd 1 mm on q1: the readings' mean and sd over 4,000 frames.
		experiment::SimulatedPlant plant(table1({"robot.joint_encoder_noise=[0.001 0 0 0 0 0]"}));
		plant.sense();
		const double q1 = plant.jointPositions()[0];
		double sum = 0, sum2 = 0;
		const int n = 4000;
		for (int i = 0; i < n; ++i)
		{
			const double e = plant.read().q[0] - q1;
			sum += e;
			sum2 += e * e;
			EXPECT_EQ(plant.read().q[2], plant.jointPositions()[2]);
		}
		const double mean = sum / n, sd = std::sqrt(sum2 / n - mean * mean);
		EXPECT_LT(std::abs(mean), 4 * 0.001 / std::sqrt(n));
		EXPECT_NEAR(sd, 0.001, 0.001 * 4 / std::sqrt(2.0 * n));
	}
}

TEST(LoopParts, ASimulatedSourceSeesTheTargetWhereItsScheduleTakesIt)
{
	const ExperimentConfig c = table1({"target.motion_schedule=[0 0.02 -0.01 0  1 0 0 0]"});
	const Eigen::Isometry3d fMc_init = experiment::SimulatedPlant(c).sense().fMc;
	experiment::SimulatedSource source(c, fMc_init);
	for (const double t : {0.0, 0.4, 0.96, 2.0})
	{
		const vision::FeatureMeasurement& m = source.measure({t, fMc_init});
		ASSERT_TRUE(source.targetPose());
		const Eigen::Isometry3d fMt = c.target.poseInBase(fMc_init, t);
		EXPECT_TRUE(source.targetPose()->isApprox(fMt, 1e-15)) << t;
		// Until t = 1 s it moves at (0.02, -0.01, 0) m/s, then stays.
		const double moved = std::min(t, 1.0);
		const Eigen::Isometry3d fMt0 = c.target.poseInBase(fMc_init, 0);
		EXPECT_TRUE((fMt.translation() - fMt0.translation()).isApprox(Eigen::Vector3d(0.02, -0.01, 0) * moved, 1e-12))
			<< t;
		const vision::FeatureMeasurement exact =
			vision::projectPoint(fMc_init.inverse() * fMt, c.target.size_m, c.camera.intrinsics);
		ASSERT_TRUE(m.found);
		EXPECT_EQ(m.s, exact.s) << t;
	}
	EXPECT_TRUE(source.image().empty());
}

TEST(LoopParts, ASimulatedSourceLosesFramesAtItsRate)
{
	const ExperimentConfig c = table1({"experiment.frame_drop_rate=0.3"});
	const Eigen::Isometry3d fMc = experiment::SimulatedPlant(c).sense().fMc;
	experiment::SimulatedSource source(c, fMc);
	const int n = 5000;
	int lost = 0;
	for (int k = 0; k < n; ++k)
	{
		const vision::FeatureMeasurement& m = source.measure({0.0, fMc});
		lost += !m.found;
		if (!m.found)
		{
			EXPECT_TRUE(std::isnan(m.s[0]));
		}
	}
	// The binomial's 4 standard deviations.
	EXPECT_NEAR(static_cast<double>(lost) / n, 0.3, 4 * std::sqrt(0.3 * 0.7 / n));
}

TEST(LoopParts, TheTasksBuildTheirFeaturesAndErrors)
{
	vision::FeatureMeasurement m;
	m.found = true;
	m.s = {0.1, -0.05};
	m.depth_m = 1.5;
	const ExperimentConfig point = table1({"controller.depth_source=true", "controller.depth_scale=2"});
	const auto pt = experiment::makeVisualTask(point);
	control::Task task;
	pt->build(m, task);
	ASSERT_EQ(task.size(), 1);
	EXPECT_EQ(task[0].s, m.s);
	EXPECT_EQ(task[0].s_star, point.features.desiredFeature(vision::TargetType::Point));
	EXPECT_EQ(task[0].Z, 3.0);	// the depth off by depth_scale
	FrameRecord f;
	f.error = control::TaskVector(2);
	f.error << 0.01, -0.02;
	pt->imageError(f);
	const vision::Intrinsics K = point.camera.controllerIntrinsics();
	EXPECT_DOUBLE_EQ(f.err_px, std::hypot(K.fx * 0.01, K.fy * 0.02));

	const ExperimentConfig corners = ExperimentConfig::load(
		std::string(TFSERVO_SOURCE_DIR) + "/ini/strategies/corners_large_marey.ini", {"features.source=projection"});
	const auto ct = experiment::makeVisualTask(corners);
	for (int i = 0; i < 4; ++i) m.corners[i] = {0.01 * i, -0.02 * i};
	const control::TaskVector s = ct->recorded(m);
	ASSERT_EQ(s.size(), 8);
	for (int i = 0; i < 4; ++i) EXPECT_EQ(s.segment<2>(2 * i), m.corners[i]);
	f.error = control::TaskVector::Zero(8);
	f.error[6] = 0.03;	// the fourth corner's x: the largest
	f.error[1] = 0.01;
	ct->imageError(f);
	EXPECT_DOUBLE_EQ(f.err_px, corners.camera.controllerIntrinsics().fx * 0.03);

	const ExperimentConfig line = ExperimentConfig::load(tfservo::test::paperIni("line_thresholds"));
	const auto lt = experiment::makeVisualTask(line);
	f.error = control::TaskVector(2);
	f.error << -0.004, 0.2;
	lt->imageError(f);
	EXPECT_DOUBLE_EQ(f.err_px, 0.004 * line.camera.controllerIntrinsics().fx);
	EXPECT_DOUBLE_EQ(f.err_theta_rad, 0.2);
}

TEST(LoopParts, TheAccumulatorGathersWhatTheSummaryReports)
{
	const ExperimentConfig c = table1({"controller.limits=sns", "target.motion_schedule=[0.08 0.01 0 0  0.16 0 0 0]"});
	experiment::RunAccumulator acc(c);
	const JointLimitsX& lim = c.robot.limits;
	std::vector<FrameRecord> frames(4);
	double min_margin = 0.5;
	for (int k = 0; k < 4; ++k)
	{
		FrameRecord& f = frames[static_cast<std::size_t>(k)];
		f.k = k;
		f.t = 0.04 * k;
		f.q = lim.middle() + (0.1 * k) * (lim.q_max - lim.middle());
		f.found = k != 2;
		f.err_px = 10.0 + k;
		f.task_scale = k == 1 ? 0.25 : k == 3 ? std::nan("") : 0.5;
		min_margin = std::min(min_margin, lim.margin(f.q).minCoeff());
		acc.add(f);
	}
	experiment::RunSummary s;
	acc.summarizeInto(s, frames.back());
	EXPECT_EQ(s.frames, 4);
	EXPECT_DOUBLE_EQ(s.min_limit_margin, min_margin);
	EXPECT_EQ(s.task_scale_min, 0.25);
	// The target moves over [0.08, 0.16): frames 2 (lost) and 3 (t = 0.12).
	EXPECT_DOUBLE_EQ(s.mean_err_moving_px, 13.0);
	EXPECT_EQ(s.q_final, frames.back().q);
	EXPECT_TRUE(s.joints_at_limit.empty());

	experiment::RunAccumulator soft(table1());
	soft.add(frames[1]);
	experiment::RunSummary t;
	soft.summarizeInto(t, frames[1]);
	EXPECT_TRUE(std::isnan(t.task_scale_min));	// a controller that scales nothing
	EXPECT_TRUE(std::isnan(t.mean_err_moving_px));	// a static target
}

TEST(LoopParts, ASimulatedClockIsTheFramesPeriod)
{
	experiment::SimulatedClock clock(0.04);
	for (const int k : {0, 1, 25, 2999}) EXPECT_EQ(clock.frameTime(k), k * 0.04);
}

namespace
{
/// Every frame's q and the measurement the controller was given.
struct Frames
{
	std::vector<JointVectorX> q;
	std::vector<vision::FeatureMeasurement> measured;
	experiment::RunSummary summary;
};

Frames runSession(const ExperimentConfig& c, experiment::LoopParts parts = {})
{
	mrpt::system::COutputLogger log;
	experiment::ExperimentSession session(c, "", nullptr, log, std::move(parts));
	Frames frames;
	while (true)
	{
		const bool more = session.step();
		const viz::FrameView view = session.lastFrame();
		frames.q.push_back(view.frame.q);
		frames.measured.push_back(view.measurement);
		if (!more) break;
	}
	frames.summary = session.finish();
	return frames;
}

/// A source of recorded measurements, one per frame, in order.
class ReplayedSource final : public experiment::FeatureSource
{
   public:
	explicit ReplayedSource(std::vector<vision::FeatureMeasurement> frames) : frames_(std::move(frames)) {}
	const vision::FeatureMeasurement& measure(const experiment::SensingContext&) override
	{
		return frames_.at(next_++);
	}
	const cv::Mat& image() const override { return no_image_; }
	std::optional<Eigen::Isometry3d> targetPose() const override { return std::nullopt; }

   private:
	std::vector<vision::FeatureMeasurement> frames_;
	std::size_t next_ = 0;
	const cv::Mat no_image_;
};

/// A driver's stand-in: the joints integrate their command exactly, and the
/// model answers only what the kinematics are at q.
class IntegratingDriver final : public experiment::Plant
{
   public:
	explicit IntegratingDriver(const ExperimentConfig& c)
		: model_(robot::makeRobot(c.robot)),
		  measure_(c.controller.secondary.singularity_measure),
		  gradient_(c.controller.secondary.singularity_K != 0.0),
		  q_(c.robot.q_init),
		  rates_(JointVectorX::Zero(q_.size()))
	{}
	int joints() const override { return static_cast<int>(q_.size()); }
	const robot::RobotKinematics& sense() override
	{
		kinematics_ = model_->kinematicsAt(q_, measure_, gradient_);
		return kinematics_;
	}
	const JointVectorX& jointPositions() const override { return q_; }
	Reading read() override { return {q_, kinematics_}; }
	const JointVectorX& appliedRates() const override { return rates_; }
	bool halted() const override { return false; }
	void command(const JointVectorX& qdot, double dt) override
	{
		rates_ = qdot;
		q_ += dt * qdot;
	}

   private:
	std::unique_ptr<robot::Robot> model_;
	SingularityMeasure measure_;
	bool gradient_;
	JointVectorX q_, rates_;
	robot::RobotKinematics kinematics_;
};

/// Frame k starts no earlier than k periods after the first frame; each
/// frame's start (s after the first) goes into `started`, which outlives
/// the session that owns the clock.
class WallClock final : public experiment::Clock
{
   public:
	WallClock(double period_s, std::vector<double>& started) : period_s_(period_s), started_(started) {}
	double frameTime(int k) const override { return k * period_s_; }
	void awaitFrame(int k) override
	{
		if (k == 0) start_ = std::chrono::steady_clock::now();
		std::this_thread::sleep_until(start_ + std::chrono::duration<double>(k * period_s_));
		started_.push_back(std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count());
	}

   private:
	double period_s_;
	std::chrono::steady_clock::time_point start_;
	std::vector<double>& started_;
};

/// The tag's first corner alone, as a point (2 rows) at its goal of the
/// configuration's corners, at its measured depth: what a corners
/// measurement gives.
class OneCornerTask final : public experiment::VisualTask
{
   public:
	explicit OneCornerTask(const ExperimentConfig& c)
		: goal_(c.features.desiredCorners(c.target.size_m)), s_star_(goal_.s[0]), K_(c.camera.controllerIntrinsics())
	{}
	const control::TaskVector& desired() const override { return s_star_; }
	void build(const vision::FeatureMeasurement& m, control::Task& task) const override
	{
		task.clear();
		// A goal's depth the file does not give (desired, not desired_pose) is the current one.
		const double Z = m.corner_depth_m[0], Z_star = goal_.depth_m[0];
		task.add(control::Feature::point(m.corners[0], goal_.s[0], Z, std::isnan(Z_star) ? Z : Z_star));
	}
	control::TaskVector recorded(const vision::FeatureMeasurement& m) const override { return m.corners[0]; }
	void imageError(FrameRecord& f) const override { f.err_px = std::hypot(K_.fx * f.error[0], K_.fy * f.error[1]); }

   private:
	vision::FeatureOptions::Corners goal_;
	control::TaskVector s_star_;
	vision::Intrinsics K_;
};

/// The six-DOF corners task from the Table 1 start, exactly projected.
ExperimentConfig cornersConfig(std::vector<std::string> overrides = {})
{
	overrides.push_back("features.source=projection");
	return ExperimentConfig::load(
		std::string(TFSERVO_SOURCE_DIR) + "/ini/strategies/corners_classic_thresholds.ini", overrides);
}

/// The tag's first corner (libapriltag's (-1, +1)) in the camera, from the
/// base's camera and target poses.
Eigen::Vector3d firstCorner(const Eigen::Isometry3d& fMc, const Eigen::Isometry3d& fMt, double size_m)
{
	const double h = 0.5 * size_m;
	return fMc.inverse() * fMt * Eigen::Vector3d(-h, h, 0);
}
}  // namespace

TEST(LoopSeams, AReplayedSourceGivesTheRunItsMeasurementsCameFrom)
{
	for (const char* target : {"point", "line"})
	{
		SCOPED_TRACE(target);
		const ExperimentConfig c = table1({std::string("target.type=") + target, "experiment.max_frames=120"});
		const Frames recorded = runSession(c);
		experiment::LoopParts parts;
		parts.source = std::make_unique<ReplayedSource>(recorded.measured);
		const Frames replayed = runSession(c, std::move(parts));
		ASSERT_EQ(replayed.q.size(), recorded.q.size());
		for (std::size_t k = 0; k < recorded.q.size(); ++k) ASSERT_EQ(replayed.q[k], recorded.q[k]) << k;
		EXPECT_EQ(replayed.summary.status, recorded.summary.status);
		EXPECT_EQ(replayed.summary.frames, recorded.summary.frames);
	}
}

TEST(LoopSeams, ADriverThatIntegratesItsCommandsFollowsTheIdealServo)
{
	// Table 1's run stays inside the speed limits and the joint ranges, where
	// the ideal servo is exactly q(k+1) = q(k) + dt qdot(k).
	const ExperimentConfig c = table1({"experiment.max_frames=150"});
	const Frames simulated = runSession(c);
	experiment::LoopParts parts;
	parts.plant = std::make_unique<IntegratingDriver>(c);
	const Frames driven = runSession(c, std::move(parts));
	ASSERT_EQ(driven.q.size(), simulated.q.size());
	double largest = 0;
	for (std::size_t k = 0; k < simulated.q.size(); ++k)
		largest = std::max(largest, (driven.q[k] - simulated.q[k]).cwiseAbs().maxCoeff());
	EXPECT_LT(largest, 1e-9);
	// The run did move: the comparison is not of two robots at rest.
	EXPECT_GT((simulated.q.back() - simulated.q.front()).norm(), 1e-2);
	EXPECT_EQ(driven.summary.status, simulated.summary.status);
}

TEST(LoopSeams, AWallClockPacesTheSameFramesAtTheirPeriod)
{
	const ExperimentConfig c = table1({"experiment.max_frames=6"});
	const Frames simulated = runSession(c);
	std::vector<double> started;
	experiment::LoopParts parts;
	parts.clock = std::make_unique<WallClock>(0.02, started);
	const Frames timed = runSession(c, std::move(parts));
	ASSERT_EQ(timed.q.size(), simulated.q.size());
	for (std::size_t k = 0; k < simulated.q.size(); ++k) EXPECT_EQ(timed.q[k], simulated.q[k]) << k;
	ASSERT_EQ(started.size(), simulated.q.size());
	for (std::size_t k = 0; k < started.size(); ++k) EXPECT_GE(started[k], 0.02 * k - 1e-9) << k;
}

TEST(LoopSeams, APlantOfOtherJointsIsRefusedWithBothCounts)
{
	const ExperimentConfig gantry = table1();
	const ExperimentConfig panda =
		ExperimentConfig::load(std::string(TFSERVO_SOURCE_DIR) + "/ini/robot/panda_point.ini", {});
	experiment::LoopParts parts;
	parts.plant = std::make_unique<IntegratingDriver>(panda);
	mrpt::system::COutputLogger log;
	try
	{
		experiment::ExperimentSession session(gantry, "", nullptr, log, std::move(parts));
		FAIL() << "a 7-joint plant was taken for the gantry";
	}
	catch (const experiment::RunError& e)
	{
		EXPECT_NE(std::string(e.what()).find("the plant given has 7 joints; [robot] has 6"), std::string::npos)
			<< e.what();
	}
}

TEST(LoopSeams, ATaskOnOneCornerGivesThatCornersInteractionMatrix)
{
	const ExperimentConfig c = cornersConfig();
	const Eigen::Isometry3d fMc = experiment::SimulatedPlant(c).sense().fMc;
	experiment::SimulatedSource source(c, fMc);
	const vision::FeatureMeasurement& m = source.measure({0.0, fMc});
	ASSERT_TRUE(m.found);
	ASSERT_TRUE(source.targetPose());
	const Eigen::Isometry3d fMt = *source.targetPose();
	const OneCornerTask one(c);
	control::Task task;
	one.build(m, task);
	ASSERT_EQ(task.rows(), one.desired().size());
	const control::Feature& f = task[0];
	const Eigen::Vector3d P = firstCorner(fMc, fMt, c.target.size_m);
	EXPECT_TRUE(f.s.isApprox(P.head<2>() / P.z(), 1e-12));
	EXPECT_NEAR(f.Z, P.z(), 1e-12);
	// L at the feature's s and depth, against the corner's motion in the
	// image when the camera moves along each axis of its twist (v, omega):
	// a central difference of the projection.
	const control::Matrix26d L = control::pointInteraction(f.s[0], f.s[1], f.Z);
	const double d = 1e-6;
	for (int j = 0; j < 6; ++j)
	{
		auto seen = [&](double step) {
			Eigen::Isometry3d cMc = Eigen::Isometry3d::Identity();
			if (j < 3)
				cMc.translation()[j] = step;
			else
				cMc.linear() = Eigen::AngleAxisd(step, Eigen::Vector3d::Unit(j - 3)).toRotationMatrix();
			const Eigen::Vector3d Q = cMc.inverse() * P;
			return Eigen::Vector2d(Q.head<2>() / Q.z());
		};
		const Eigen::Vector2d rate = (seen(d) - seen(-d)) / (2 * d);
		EXPECT_NEAR(L(0, j), rate[0], 1e-7) << j;
		EXPECT_NEAR(L(1, j), rate[1], 1e-7) << j;
	}
}

TEST(LoopSeams, ATaskOnOneCornerBringsThatCornerToItsGoal)
{
	const ExperimentConfig c = cornersConfig({"output.images=none", "output.scene3d=true"});
	const std::filesystem::path out = tfservo::test::scratch("one_corner_task");
	mrpt::system::COutputLogger log;
	experiment::LoopParts parts;
	parts.task = std::make_unique<OneCornerTask>(c);
	experiment::ExperimentSession session(c, out.string(), nullptr, log, std::move(parts));
	FrameRecord first, last;
	for (bool more = true; more;)
	{
		more = session.step();
		last = session.lastFrame().frame;
		if (last.k == 0) first = last;
	}
	const experiment::RunSummary s = session.finish();
	ASSERT_EQ(s.status, RunStatus::Converged) << s.error;
	// Where the camera saw that corner at the end, by the pinhole model.
	const vision::Intrinsics& K = c.camera.intrinsics;
	const Eigen::Vector3d P = firstCorner(last.fMc, last.fMt, c.target.size_m);
	const Eigen::Vector2d pixel(K.cx + K.fx * P.x() / P.z(), K.cy + K.fy * P.y() / P.z());
	const Eigen::Vector2d goal = K.pixel(c.features.desiredCorners(c.target.size_m).s[0]);
	EXPECT_LT((pixel - goal).norm(), c.experiment.stop_error_px);
	// It went there: it started far from it.
	const Eigen::Vector3d P0 = firstCorner(first.fMc, first.fMt, c.target.size_m);
	EXPECT_GT((K.pixel(P0.head<2>() / P0.z()) - goal).norm(), 20 * c.experiment.stop_error_px);
	// The record has the task's features, that corner, not the type's four.
	const record::TraceReader trace((out / "trace.csv").string());
	ASSERT_EQ(trace.rows(), static_cast<std::size_t>(s.frames));
	for (const char* column : {"s1", "s2", "sd1", "sd2"}) EXPECT_TRUE(trace.hasColumn(column)) << column;
	EXPECT_FALSE(trace.hasColumn("s3"));
	EXPECT_NEAR(trace.column("s1").back(), P.x() / P.z(), 1e-12);
	EXPECT_NEAR(trace.column("s2").back(), P.y() / P.z(), 1e-12);
	EXPECT_TRUE(std::filesystem::is_regular_file(out / (c.experiment.name + ".3Dscene")));
}

TEST(LoopSeams, ATaskTheOverlayCannotDrawIsRefusedWithBothCounts)
{
	const ExperimentConfig c = cornersConfig({"output.images=external", "output.overlay=true"});
	experiment::LoopParts parts;
	parts.task = std::make_unique<OneCornerTask>(c);
	mrpt::system::COutputLogger log;
	try
	{
		experiment::ExperimentSession session(
			c, tfservo::test::scratch("one_corner_overlay").string(), nullptr, log, std::move(parts));
		FAIL() << "an overlay of four corners was drawn for one";
	}
	catch (const experiment::RunError& e)
	{
		EXPECT_NE(
			std::string(e.what()).find("the task given has 2 features; [target] type = corners has 8"),
			std::string::npos)
			<< e.what();
	}
}

TEST(LoopSeams, ATaskThatRecordsOtherFeaturesThanItsGoalFailsTheRunNamingBoth)
{
	/// The corner and its neighbour recorded, the corner's goal alone.
	class Miscounted final : public experiment::VisualTask
	{
	   public:
		explicit Miscounted(const ExperimentConfig& c) : one_(c) {}
		const control::TaskVector& desired() const override { return one_.desired(); }
		void build(const vision::FeatureMeasurement& m, control::Task& task) const override { one_.build(m, task); }
		control::TaskVector recorded(const vision::FeatureMeasurement& m) const override
		{
			control::TaskVector s(4);
			s << m.corners[0], m.corners[1];
			return s;
		}
		void imageError(FrameRecord& f) const override { one_.imageError(f); }

	   private:
		OneCornerTask one_;
	};
	const ExperimentConfig c = cornersConfig();
	experiment::LoopParts parts;
	parts.task = std::make_unique<Miscounted>(c);
	mrpt::system::COutputLogger log;
	experiment::ExperimentSession session(c, "", nullptr, log, std::move(parts));
	try
	{
		session.step();
		FAIL() << "4 features recorded under 2 columns";
	}
	catch (const experiment::RunError& e)
	{
		EXPECT_NE(std::string(e.what()).find("the task recorded 4 features; its desired() has 2"), std::string::npos)
			<< e.what();
	}
	EXPECT_EQ(session.finish().status, RunStatus::Error);
}
