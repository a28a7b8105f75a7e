/// The shipped arms (share/tfservo/robots/, ini/robot/<arm>_point.ini) in
/// closed loop:
/// - each arm's point task converges from its shipped start, features from
///   rendered images and the AprilTag detector, no frame outside the limits,
///   the trace holding q1..qN, dq1..dqN, jl1..jlN of its N joints;
/// - a 7-joint run (the Panda) equals, frame by frame over 300 frames, an
///   independent reimplementation of the loop: KDL's kinematics of the same
///   URDF (built from urdfdom, not from tfservo's chain), the point's exact
///   projection, the controller's law on KDL's Jacobian, the ideal servo
///   with the URDF's speed limits;
/// - with on_joint_limit = stop an arm halts on its hard stop, as the gantry;
/// - under servo = dynamic each arm converges, lagging its ideal run, and an
///   arm without inertials is refused;
/// - for a 6-joint arm singularity_measure = manipulability gives the same
///   run as det (w = |det J|), and det with 7 joints is a config error.

#include <tfservo/config/ConfigError.h>
#include <tfservo/control/TaskFunctionController.h>
#include <tfservo/experiment/Experiment.h>
#include <tfservo/experiment/Plots.h>
#include <tfservo/record/TraceReader.h>
#include <tfservo/robot/Robot.h>
#include <tfservo/test/kdl_model.h>

#include <mrpt/system/COutputLogger.h>

#include <fstream>
#include <sstream>

#include "experiment_outcome.h"

using namespace tfservo;

namespace
{
std::string armIni(const std::string& arm)
{
	return std::string(TFSERVO_SOURCE_DIR) + "/ini/robot/" + arm + "_point.ini";
}

const std::vector<std::string> kArms = {"viper850", "ur5e", "panda", "iiwa14"};
}  // namespace

TEST(Arms, EveryShippedArmConvergesFromItsStartInsideItsLimits)
{
	for (const std::string& arm : kArms)
	{
		SCOPED_TRACE(arm);
		const test::Outcome r = test::runExperiment(armIni(arm), arm + "_point", {});
		EXPECT_EQ(r.summary.status, RunStatus::Converged) << r.summary.error;
		EXPECT_LT(r.summary.final_err_px, 1.0);
		const int n = r.config.robot.joints();
		EXPECT_EQ(n, arm == "panda" || arm == "iiwa14" ? 7 : 6);
		ASSERT_EQ(r.summary.q_final.size(), n);
		const record::TraceReader trace((r.dir / "trace.csv").string());
		EXPECT_EQ(static_cast<int>(trace.rows()), r.summary.frames);
		EXPECT_NO_THROW(trace.column("q" + std::to_string(n)));
		EXPECT_NO_THROW(trace.column("jl" + std::to_string(n)));
		EXPECT_THROW(trace.column("q" + std::to_string(n + 1)), std::exception);
		const JointLimitsX& lim = r.config.robot.limits;
		double margin = 0.5;
		for (int i = 0; i < n; ++i)
		{
			const auto q = trace.column("q" + std::to_string(i + 1));
			for (const double v : q)
				margin = std::min(margin, std::min(v - lim.q_min[i], lim.q_max[i] - v) / lim.range()[i]);
		}
		EXPECT_GT(margin, 0.0);
		EXPECT_DOUBLE_EQ(margin, r.summary.min_limit_margin);
	}
}

TEST(Arms, SevenJointRunEqualsTheLoopOnKdlsKinematics)
{
	const experiment::ExperimentConfig c = experiment::ExperimentConfig::load(
		armIni("panda"), {"features.source=projection", "experiment.stop_error_px=1e-6", "experiment.max_frames=300"});
	ASSERT_EQ(c.robot.joints(), 7);
	mrpt::system::COutputLogger log;
	experiment::ExperimentSession session(c, "", nullptr, log);

	// The reimplementation: KDL's model of the same file and link names.
	test::KdlModel kdl(c.robot.urdf_path, c.robot.base_link, c.robot.camera_link, c.robot.cameraMount());
	control::TaskFunctionControllerTpl<7> law(
		c.controller.forJoints<7>(), JointLimitsTpl<7>(c.robot.limits), c.kalman,
		{c.robot.dq_max, c.experiment.frame_period_s});
	JointVector<7> q = c.robot.q_init, qdot_applied = JointVector<7>::Zero();
	law.reset(q, 0.0);
	Eigen::Matrix4d fMc_init;
	Eigen::MatrixXd J;
	kdl.at(q, fMc_init, J);
	const Eigen::Isometry3d fMt = c.target.poseInBase(Eigen::Isometry3d(fMc_init), 0.0);
	const Eigen::Vector2d s_star = c.features.desiredFeature(c.target.type);

	double q_err = 0, qdot_err = 0;
	int frames = 0;
	for (bool running = true; running;)
	{
		running = session.step();
		const FrameRecord& f = session.lastFrame().frame;
		Eigen::Matrix4d fMc;
		kdl.at(q, fMc, J);
		const Eigen::Vector3d P = (Eigen::Isometry3d(fMc).inverse() * fMt).translation();
		control::Task task;
		task.add(control::Feature::point({P.x() / P.z(), P.y() / P.z()}, s_star, P.z(), P.z()));
		control::RobotStateTpl<7> state;
		state.q = q;
		state.qdot = qdot_applied;
		state.J = J;
		state.det_J = 1.0;	// singularity_K = 0: read, never used
		const auto& rep = law.step(task, state, f.t);
		ASSERT_EQ(rep.status, control::StepStatus::Ok) << rep.failure;

		q_err = std::max(q_err, (f.q - q).cwiseAbs().maxCoeff());
		qdot_err = std::max(qdot_err, (f.qdot - rep.qdot).cwiseAbs().maxCoeff());
		++frames;
		// The ideal servo: the command scaled down whole to the speed limits.
		double scale = 1.0;
		for (int i = 0; i < 7; ++i) scale = std::min(scale, c.robot.dq_max[i] / std::abs(rep.qdot[i]));
		qdot_applied = scale * rep.qdot;
		q += c.experiment.frame_period_s * qdot_applied;
	}
	EXPECT_EQ(frames, 300);
	EXPECT_EQ(session.summary().frames, 300);
	// KDL and Simbody agree to ~1e-15 per kinematics call; 300 frames of
	// feedback keep the runs together far below 1e-9.
	EXPECT_LT(q_err, 1e-9);
	EXPECT_LT(qdot_err, 1e-9);
	std::printf("panda, 300 frames: max |q - q_kdl| = %.3g rad, max |qdot - qdot_kdl| = %.3g rad/s\n", q_err, qdot_err);
}

TEST(Arms, AnArmHaltsOnItsHardStopWithOnJointLimitStopAndIsClampedWithClamp)
{
	// The Panda's q4 ends at -0.0698 rad: 0.01 rad from it, pushed on at
	// 0.5 rad/s with q1 moving too, the stop is met 0.02 s into a 0.04 s step.
	for (const std::string policy : {"stop", "clamp"})
	{
		SCOPED_TRACE(policy);
		const experiment::ExperimentConfig c = experiment::ExperimentConfig::load(
			armIni("panda"), {"robot.on_joint_limit=" + policy, "robot.q_init=[0 -30 0 -4.5729578 0 90 45]"});
		const auto robot = robot::makeRobot(c.robot);
		const JointVectorX q0 = robot->jointPositions();
		EXPECT_NEAR(c.robot.limits.q_max[3] - q0[3], 0.01, 1e-4);
		JointVectorX qdot = JointVectorX::Zero(7);
		qdot[0] = 0.2;
		qdot[3] = 0.5;
		const robot::StepReportX r = robot->step(qdot, 0.04);
		EXPECT_TRUE(r.hit(3));
		EXPECT_FALSE(r.hit(0));
		const double fraction = (c.robot.limits.q_max[3] - q0[3]) / (0.5 * 0.04);
		EXPECT_NEAR(r.hit_time_s[3], fraction * 0.04, 1e-12);
		const JointVectorX q = robot->jointPositions();
		EXPECT_EQ(q[3], c.robot.limits.q_max[3]);  // on the stop, exactly
		if (policy == "stop")
		{
			EXPECT_TRUE(robot->halted());
			EXPECT_NEAR(q[0], 0.2 * fraction * 0.04, 1e-12);  // every joint stopped at the contact
			EXPECT_EQ(robot->step(qdot, 0.04).qdot_applied, JointVectorX::Zero(7));
			EXPECT_EQ(robot->jointPositions(), q);
		}
		else
		{
			EXPECT_FALSE(robot->halted());
			EXPECT_NEAR(q[0], 0.2 * 0.04, 1e-12);  // the others go on
		}
	}
}

TEST(Arms, UnderTheDynamicServoEveryArmConvergesLaggingItsIdealRun)
{
	// The drives' velocity loops (8 Hz) follow the commands a few frames
	// late: the same task converges inside the limits along a trajectory
	// that differs from the ideal servo's by the lag, mm not cm.
	for (const std::string& arm : kArms)
	{
		SCOPED_TRACE(arm);
		const std::vector<std::string> projection = {"features.source=projection"};
		auto dynamic = projection;
		dynamic.push_back("robot.servo=dynamic");
		const test::Outcome ideal = test::runExperiment(armIni(arm), arm + "_ideal", projection);
		const test::Outcome driven = test::runExperiment(armIni(arm), arm + "_dynamic", dynamic);
		ASSERT_EQ(driven.summary.status, RunStatus::Converged) << driven.summary.error;
		EXPECT_GT(driven.summary.min_limit_margin, 0.0);
		const record::TraceReader a((ideal.dir / "trace.csv").string()), b((driven.dir / "trace.csv").string());
		const int frames = std::min(ideal.summary.frames, driven.summary.frames);
		double largest_gap = 0;
		for (int i = 1; i <= driven.config.robot.joints(); ++i)
		{
			const auto qa = a.column("q" + std::to_string(i)), qb = b.column("q" + std::to_string(i));
			for (int k = 0; k < frames; ++k) largest_gap = std::max(largest_gap, std::abs(qa[k] - qb[k]));
		}
		EXPECT_GT(largest_gap, 1e-4);  // it lags (rad or m)
		EXPECT_LT(largest_gap, 0.05);
	}
}

TEST(Arms, DynamicServoWantsTheArmsInertials)
{
	// The made-up arm's upper_arm has no <inertial>: its mass matrix would
	// be singular. A kinematic model runs it, the dynamic servo is refused.
	const std::string ini = std::string(TFSERVO_SOURCE_DIR) + "/tests/data/bad-ini/urdf_dynamic_no_inertial.ini";
	EXPECT_NO_THROW(experiment::ExperimentConfig::load(ini, {"robot.servo=ideal"}));
	try
	{
		experiment::ExperimentConfig::load(ini, {});
		FAIL() << "no error";
	}
	catch (const config::ConfigError& e)
	{
		EXPECT_EQ(e.key(), "servo");
		EXPECT_NE(std::string(e.what()).find("<link name=\"upper_arm\">"), std::string::npos) << e.what();
	}
}

TEST(Arms, DriveKeysOfAnArmDefaultToItsUrdfAndGantryKeysAreRefused)
{
	const experiment::ExperimentConfig c = experiment::ExperimentConfig::load(armIni("panda"), {"robot.servo=dynamic"});
	JointVectorX franka_efforts(7);	 // panda.urdf's <limit effort>s, N m
	franka_efforts << 87, 87, 87, 87, 12, 12, 12;
	EXPECT_EQ(c.robot.dynamic_effort_max, franka_efforts);
	EXPECT_EQ(c.robot.dynamic_bandwidth_hz, JointVectorX::Constant(7, 8.0));
	EXPECT_EQ(c.robot.dynamic_gravity_mps2, Eigen::Vector3d(0, 0, -9.81));
	const experiment::ExperimentConfig slow = experiment::ExperimentConfig::load(
		armIni("panda"), {"robot.servo=dynamic", "robot.dynamic_effort_max=[50 50 50 50 5 5 5]"});
	EXPECT_EQ(slow.robot.dynamic_effort_max[4], 5.0);
	for (const std::string key : {"wrist_offset_m=0.1", "coupling_56=0", "dynamic_masses_kg=[1 1 1 1 1 1]"})
	{
		SCOPED_TRACE(key);
		try
		{
			experiment::ExperimentConfig::load(armIni("ur5e"), {"robot." + key});
			ADD_FAILURE() << "no error";
		}
		catch (const config::ConfigError& e)
		{
			EXPECT_EQ(e.key(), key.substr(0, key.find('=')));
			EXPECT_NE(std::string(e.what()).find("with model = urdf (an afma6 key"), std::string::npos) << e.what();
		}
	}
}

TEST(Arms, ManipulabilityOfASixJointArmIsItsDeterminantsRun)
{
	// |det J| and det J give the same cost and gradient (secondary.h): with
	// the singularity cost on, the two runs are the same frame by frame.
	const std::vector<std::string> on = {"controller.singularity_K=0.01", "features.source=projection"};
	auto with = [&](const std::string& measure) {
		auto o = on;
		o.push_back("controller.singularity_measure=" + measure);
		return test::runExperiment(armIni("ur5e"), "ur5e_" + measure, o);
	};
	const test::Outcome det = with("det"), w = with("manipulability");
	EXPECT_EQ(det.summary.frames, w.summary.frames);
	EXPECT_EQ(det.summary.q_final, w.summary.q_final);
	const record::TraceReader a((det.dir / "trace.csv").string()), b((w.dir / "trace.csv").string());
	EXPECT_EQ(a.column("h_s"), b.column("h_s"));
}

TEST(Arms, DetWithSevenJointsIsAConfigError)
{
	try
	{
		experiment::ExperimentConfig::load(armIni("panda"), {"controller.singularity_measure=det"});
		FAIL() << "no error";
	}
	catch (const config::ConfigError& e)
	{
		EXPECT_EQ(e.section(), "controller");
		EXPECT_EQ(e.key(), "singularity_measure");
		EXPECT_NE(std::string(e.what()).find("manipulability with a robot of 7 joints"), std::string::npos) << e.what();
	}
}

TEST(Arms, FiguresDrawEveryJointOfASevenJointArm)
{
	const test::Outcome r = test::runExperiment(armIni("panda"), "panda_figures", {"features.source=projection"});
	const std::vector<std::string> files = experiment::plotRun(r.dir.string());
	EXPECT_FALSE(files.empty());
	std::ifstream in(r.dir / "plots" / "figures.gp");
	std::stringstream text;
	text << in.rdbuf();
	const std::string gp = text.str();
	// jl7 and dq7 after the 22 columns of a point run, in their figures.
	EXPECT_NE(gp.find("$trace using 1:23 with lines lw 2 title 'q7'"), std::string::npos);
	EXPECT_NE(gp.find("$trace using 1:24 with lines lw 2 title 'dq7 (rad/s)'"), std::string::npos);
	const std::string first_row =
		gp.substr(gp.find("<< EOD\n") + 7, gp.find('\n', gp.find("<< EOD\n") + 7) - gp.find("<< EOD\n") - 7);
	std::istringstream cells(first_row);
	std::vector<double> row;
	for (double v; cells >> v;) row.push_back(v);
	ASSERT_EQ(row.size(), 24u) << first_row;
	const record::TraceReader trace((r.dir / "trace.csv").string());
	// The figures' data block has 10 significant digits.
	EXPECT_NEAR(row[22], trace.column("jl7").front(), 1e-9 * std::abs(row[22]));
	EXPECT_NEAR(row[23], trace.column("dq7").front(), 1e-9 * std::abs(row[23]));
}
