#include "tfservo/experiment/Experiment.h"

#include <tfservo/control/TaskFunctionController.h>
#include <tfservo/core/random.h>
#include <tfservo/core/text.h>
#include <tfservo/experiment/FeatureExtractor.h>
#include <tfservo/experiment/OutputFolder.h>
#include <tfservo/record/JsonWriter.h>
#include <tfservo/record/RawlogWriter.h>
#include <tfservo/record/TraceWriter.h>
#include <tfservo/record/atomic_file.h>
#include <tfservo/robot/ControllerBelief.h>
#include <tfservo/robot/Robot.h>
#include <tfservo/viz/Overlay.h>
#include <tfservo/viz/RunScene.h>

#include <mrpt/img/CImage.h>
#include <nlohmann/json.hpp>

#include <chrono>
#include <exception>
#include <filesystem>
#include <memory>
#include <mutex>
#include <optional>
#include <random>

namespace tfservo::experiment
{
namespace fs = std::filesystem;

namespace
{
bool isLine(const ExperimentConfig& c) { return c.target.type == vision::TargetType::Line; }

bool isCorners(const ExperimentConfig& c) { return c.target.type == vision::TargetType::Corners; }

bool manipulability(const ExperimentConfig& c)
{
	return c.controller.secondary.singularity_measure == SingularityMeasure::Manipulability;
}

/// The stop test's image error of a found target into f.err_px and
/// f.err_theta_rad: point |P - Pd| in pixels, line |rho - rho*| fx and the
/// theta error, corners the largest |P - Pd| of the four; in the pixels of
/// the controller's intrinsics K, where its goal is.
void setImageError(const ExperimentConfig& c, const vision::Intrinsics& K, FrameRecord& f)
{
	const auto& error = f.error;
	if (isLine(c))
	{
		f.err_px = std::abs(error[0]) * K.fx;
		f.err_theta_rad = std::abs(error[1]);
		return;
	}
	f.err_px = std::hypot(K.fx * error[0], K.fy * error[1]);
	for (int i = 2; i + 1 < error.size(); i += 2)
		f.err_px = std::max(f.err_px, std::hypot(K.fx * error[i], K.fy * error[i + 1]));
}

/// The time from which the target stays still (0 for a static target,
/// infinity if its last segment moves): a run cannot converge before it.
double restTime(const vision::TargetOptions& target)
{
	if (target.motion_schedule.empty()) return 0;
	const auto& last = target.motion_schedule.back();
	return last.v_mps.norm() > 0 ? std::numeric_limits<double>::infinity() : last.t_s;
}

bool targetMovesAt(const vision::TargetOptions& target, double t)
{
	const vision::MotionSegment* active = nullptr;
	for (const auto& seg : target.motion_schedule)
		if (seg.t_s <= t) active = &seg;
	return active && active->v_mps.norm() > 0;
}

StopRule stopRule(const ExperimentConfig& c)
{
	StopRule r;
	r.error_px = c.experiment.stop_error_px;
	r.line = isLine(c);
	r.error_theta_rad = c.experiment.stop_error_theta_rad;
	r.target_rest_s = restTime(c.target);
	r.lost_frames_max = c.experiment.lost_frames_max;
	r.max_frames = c.experiment.max_frames;
	return r;
}

/// The controller of the robot's joint count behind one interface: the loop
/// is written once for every robot, the control law keeps fixed-size math.
class ControlLaw
{
   public:
	struct Result
	{
		const control::TaskVector& error;
		const JointVectorX qdot;
		double h_s, task_scale;
		control::StepStatus status;
		const char* failure;
	};
	virtual ~ControlLaw() = default;
	virtual Result step(
		const control::Task& task, const robot::RobotKinematics& kin, const JointVectorX& q, const JointVectorX& qdot,
		double t) = 0;
};

template <int N>
class ControlLawOf final : public ControlLaw
{
   public:
	explicit ControlLawOf(const ExperimentConfig& c)
		: controller_(
			  c.controller.forJoints<N>(), JointLimitsTpl<N>(c.robot.limits), c.kalman,
			  {c.robot.dq_max, c.experiment.frame_period_s})
	{
		controller_.reset(c.robot.q_init, 0.0);
	}

	Result step(
		const control::Task& task, const robot::RobotKinematics& kin, const JointVectorX& q, const JointVectorX& qdot,
		double t) override
	{
		state_.q = q;
		state_.qdot = qdot;
		state_.J = kin.J;
		state_.det_J = kin.singularity;
		if (kin.dsingularity_dq.size() == N)
			state_.ddet_dq = kin.dsingularity_dq;
		else
			state_.ddet_dq.setZero();
		const auto& r = controller_.step(task, state_, t);
		// What slowed the task down: SNS's scale, or MoveIt's singularity scale.
		const double scale =
			controller_.params().limits == control::LimitMode::MoveitServo ? r.singularity_scale : r.task_scale;
		return {r.error, r.qdot, r.cost.h, scale, r.status, r.failure};
	}

   private:
	control::TaskFunctionControllerTpl<N> controller_;
	control::RobotStateTpl<N> state_;
};

std::unique_ptr<ControlLaw> makeControlLaw(const ExperimentConfig& c)
{
	if (c.robot.joints() == 6) return std::make_unique<ControlLawOf<6>>(c);
	if (c.robot.joints() == 7) return std::make_unique<ControlLawOf<7>>(c);
	throw std::invalid_argument(
		"the controller is built for 6 or 7 joints; the robot has " + std::to_string(c.robot.joints()));
}

/// An exception of the caller's measurement filter, carried out of the
/// frame as it was thrown: the caller's own error, not the run's.
struct FilterError
{
	std::exception_ptr thrown;
};

/// `s`, the summary of a run so far, as the run that failed with `why` (a
/// write error, the model's own error): status error and why, written into
/// out_dir when the folder can still take it. Returns the RunError's
/// message, which adds a failure to write that summary.
std::string recordFailure(const ExperimentConfig& c, const std::string& out_dir, const char* why, RunSummary& s)
{
	s.name = c.experiment.name;
	s.q_init = c.robot.q_init;
	s.status = RunStatus::Error;
	s.error = oneLine(why);
	s.final_err_px = s.mean_err_moving_px = std::nan("");
	s.q_final.setConstant(c.robot.joints(), std::nan(""));
	std::string message = s.error;
	try
	{
		if (!out_dir.empty() && fs::is_directory(out_dir))
			writeSummary(s, c, (fs::path(out_dir) / "summary.json").string());
	}
	catch (const std::exception& w)
	{
		if (oneLine(w.what()) != message) message += "; " + oneLine(w.what());
	}
	return message;
}

class Recorder
{
   public:
	Recorder(const ExperimentConfig& c, const std::string& out_dir, mrpt::Clock::time_point start)
		: config_(c), start_(start)
	{
		if (out_dir.empty()) return;  // a summary-only run records nothing
		if (c.output.csv)
		{
			const record::TraceLayout layout = traceLayout(c);
			trace_ = std::make_unique<record::TraceWriter>(
				(fs::path(out_dir) / "trace.csv").string(), layout.feature_count, layout.task_scale, layout.limits,
				layout.manipulability);
		}
		if (c.output.rawlog)
		{
			rawlog_ = std::make_unique<record::RawlogWriter>(
				(fs::path(out_dir) / (c.experiment.name + ".rawlog")).string(), c.output.images, c.camera.toTCamera());
			rawlog_->writeComment(c.effectiveIni(), start);
			if (c.output.overlay && c.output.images != record::ImageStorage::None)
				overlay_ = std::make_unique<viz::OverlayPainter>(runSetup(c));
		}
		if (c.output.scene3d)
		{
			scene_ = std::make_unique<viz::RunScene>(runSetup(c));
			scene_path_ = (fs::path(out_dir) / (c.experiment.name + ".3Dscene")).string();
		}
	}

	/// What the outputs could not draw as the run asked (a URDF's mesh).
	std::vector<std::string> warnings() const { return scene_ ? scene_->warnings() : std::vector<std::string>(); }

	void write(const viz::FrameView& view)
	{
		const FrameRecord& f = view.frame;
		if (scene_) scene_->addFrame(f);
		if (trace_) trace_->write(f);
		if (rawlog_)
		{
			mrpt::img::CImage image;
			const bool with_image = !view.image.empty() && f.k % config_.output.images_every == 0;
			// The overlay goes on a copy: the detectors saw the image clean.
			if (with_image)
				image = mrpt::img::CImage(overlay_ ? overlay_->draw(view) : view.image, mrpt::img::SHALLOW_COPY);
			rawlog_->writeFrame(
				f, with_image ? &image : nullptr, mrpt::Clock::fromDouble(mrpt::Clock::toDouble(start_) + f.t));
		}
	}

	/// Closes the files, checked, and writes what is written once, at the
	/// run's end (the 3D scene): the summary is written after them.
	void close()
	{
		if (trace_) trace_->close();
		if (rawlog_) rawlog_->close();
		if (scene_ && scene_->frames() > 0) scene_->save(scene_path_);
	}

   private:
	const ExperimentConfig& config_;
	mrpt::Clock::time_point start_;
	std::unique_ptr<record::TraceWriter> trace_;
	std::unique_ptr<record::RawlogWriter> rawlog_;
	std::unique_ptr<viz::OverlayPainter> overlay_;
	std::unique_ptr<viz::RunScene> scene_;
	std::string scene_path_;
};

}  // namespace

/// The closed loop's state between frames: what run() used to keep on its
/// stack, in the same order of construction.
struct ExperimentSession::Impl
{
	const ExperimentConfig& c;
	const std::atomic<bool>* stop;
	mrpt::system::COutputLogger& log;
	std::string out_dir;
	std::chrono::steady_clock::time_point wall_start = std::chrono::steady_clock::now();
	bool out_dir_ready = prepareOutDir();
	std::unique_ptr<robot::Robot> robot = robot::makeRobot(c.robot);
	Eigen::Isometry3d fMc_init = robot->kinematics(c.controller.secondary.singularity_measure, false).fMc;
	FeatureExtractor extractor{c.camera, c.target, c.features, c.experiment.seed};
	std::unique_ptr<ControlLaw> controller = makeControlLaw(c);
	Recorder recorder;

	double dt = c.experiment.frame_period_s;
	vision::FeatureOptions::Corners corners_star =
		isCorners(c) ? c.features.desiredCorners(c.target.size_m) : vision::FeatureOptions::Corners{};
	control::TaskVector s_star = desired();
	StopRule stop_rule = stopRule(c);
	RunSummary summary;
	double moving_err_sum = 0;
	int moving_frames = 0;
	FrameRecord f;
	/// The last frame's measurement (the extractor's, valid until the next).
	const vision::FeatureMeasurement* m = nullptr;
	control::Task task;
	/// The rates the robot applied in the last step (the controller's q dot).
	JointVectorX qdot_applied = JointVectorX::Zero(c.robot.joints());
	/// latency_frames: the commands on their way, frame k's in slot
	/// k % (latency + 1); zero until the first arrives.
	std::vector<JointVectorX> commands_in_flight{
		static_cast<std::size_t>(c.experiment.latency_frames + 1), JointVectorX::Zero(c.robot.joints())};
	/// frame_drop_rate: its own stream, so that the image noise is the same.
	std::mt19937_64 drops = seededStream(c.experiment.seed, 0xd5u);
	robot::ControllerBelief belief{c.robot, c.experiment.seed};
	const vision::Intrinsics controller_K = c.camera.controllerIntrinsics();
	const vision::FeatureMeasurement dropped{};
	ExperimentSession::MeasurementFilter filter;
	vision::FeatureMeasurement filtered;
	int k = 0;	///< the next frame
	bool ended = false;
	/// What a StopDeadline writes from its thread while a frame is under
	/// way: the summary as of the last complete frame, and whether
	/// summary.json is written already.
	std::mutex published_mutex;
	RunSummary published;
	bool summary_written = false;
	/// finish() has closed the files; or the run failed (its summary is the error's).
	bool finished = false, failed = false;

	Impl(
		const ExperimentConfig& config, const std::string& dir, const std::atomic<bool>* stop_request,
		mrpt::system::COutputLogger& logger)
		: c(config), stop(stop_request), log(logger), out_dir(dir), recorder(c, out_dir, mrpt::Clock::now())
	{
		summary.name = c.experiment.name;
		summary.status = RunStatus::Running;
		summary.q_init = c.robot.q_init;
		summary.min_limit_margin = 0.5;	 // the largest margin there is: the middle of every range
		f.s_star = s_star;
		f.q = c.robot.q_init;
		f.err_px = std::nan("");
		published = summarized();
		for (const std::string& w : recorder.warnings()) log.logStr(mrpt::system::LVL_WARN, w);
	}

	/// s*: the one feature, or the 4 desired corners stacked.
	control::TaskVector desired() const
	{
		control::TaskVector d(isCorners(c) ? 8 : 2);
		if (!isCorners(c)) return d = c.features.desiredFeature(c.target.type);
		for (int i = 0; i < 4; ++i) d.segment<2>(2 * i) = corners_star.s[i];
		return d;
	}

	/// The task of a found measurement. With depth_source = true the
	/// controller takes the scene's truth; a goal's depth that the file does
	/// not give (all but corners with desired_pose) is the current one.
	void buildTask(const vision::FeatureMeasurement& m)
	{
		task.clear();
		// depth_scale: every depth the controller is given, off by that factor.
		const double scale = c.controller.depth_scale;
		if (isLine(c))
		{
			const Eigen::Vector4d plane(m.plane[0], m.plane[1], m.plane[2], scale * m.plane[3]);
			task.add(control::Feature::line(m.s, s_star, plane, plane));
		}
		else if (!isCorners(c))
			task.add(control::Feature::point(m.s, s_star, scale * m.depth_m, scale * m.depth_m));
		else
			for (int i = 0; i < 4; ++i)
			{
				const double Z = m.corner_depth_m[i], Z_star = corners_star.depth_m[i];
				task.add(control::Feature::point(
					m.corners[i], corners_star.s[i], scale * Z, scale * (std::isnan(Z_star) ? Z : Z_star)));
			}
	}

	/// The measured features as trace.csv and the rawlog write them.
	control::TaskVector measured(const vision::FeatureMeasurement& m) const
	{
		if (!isCorners(c)) return m.s;
		control::TaskVector s(8);
		for (int i = 0; i < 4; ++i) s.segment<2>(2 * i) = m.corners[i];
		return s;
	}

	bool prepareOutDir()
	{
		if (out_dir.empty()) return false;
		prepareRunFolder(out_dir, c.experiment.name);
		record::writeFileAtomically((fs::path(out_dir) / "effective.ini").string(), c.effectiveIni());
		return true;
	}

	/// Frame k, one way: the gantry's kinematics, the features, the
	/// controller, the status, the record; false when the run ends with it.
	/// A gantry halted by the previous step gives the frame where it stopped
	/// (status joint_limit): the controller's command is not applied, so the
	/// frame records qdot 0 and h_s NaN.
	bool frame()
	{
		f.k = k;
		f.t = k * dt;
		f.q = robot->jointPositions();
		const robot::RobotKinematics kin =
			robot->kinematics(c.controller.secondary.singularity_measure, c.controller.secondary.singularity_K != 0.0);
		f.fMc = kin.fMc;
		f.det_j = kin.det_J;
		f.singularity = kin.singularity;
		f.fMt = c.target.poseInBase(fMc_init, f.t);
		m = &extractor.measure(f.fMc.inverse() * f.fMt);
		if (c.experiment.frame_drop_rate > 0 &&
			std::uniform_real_distribution<double>(0.0, 1.0)(drops) < c.experiment.frame_drop_rate)
			m = &dropped;
		if (filter && m->found)
		{
			filtered = *m;
			try
			{
				filter(filtered);
			}
			catch (...)
			{
				throw FilterError{std::current_exception()};
			}
			if (!filtered.found) filtered.setLost();
			m = &filtered;
		}
		f.found = m->found;
		f.s = measured(*m);
		f.qdot.setZero(f.q.size());
		f.h_s = std::nan("");
		f.task_scale = std::nan("");
		f.error.setConstant(s_star.size(), std::nan(""));
		f.err_px = f.err_theta_rad = std::nan("");
		if (f.found)
		{
			f.lost_frames = 0;
			buildTask(*m);
			const JointVectorX& q_read = belief.readJoints(f.q);
			const robot::RobotKinematics& believed = belief.kinematics(
				*robot, q_read, kin, c.controller.secondary.singularity_measure,
				c.controller.secondary.singularity_K != 0.0);
			const ControlLaw::Result rep = controller->step(task, believed, q_read, qdot_applied, f.t);
			f.error = rep.error;
			f.qdot = rep.qdot;
			f.h_s = rep.h_s;
			f.task_scale = rep.task_scale;
			setImageError(c, controller_K, f);
			if (rep.status != control::StepStatus::Ok)
				summary.error = "frame " + std::to_string(k) + ": the controller's step failed (" +
								toString(rep.status) + ": " + rep.failure + "), the robot stopped";
		}
		else
			++f.lost_frames;
		f.halted = robot->halted();
		f.status = summary.error.empty() ? stop_rule.status(f, stop && stop->load()) : RunStatus::Error;
		if (f.halted)
		{
			f.qdot.setZero();
			f.h_s = std::nan("");
			f.task_scale = std::nan("");
		}

		recorder.write({f, *m, extractor.image()});
		summary.frames = k + 1;
		// 0 on the halted frame: the axes that hit sit exactly on their stop.
		summary.min_limit_margin = std::min(summary.min_limit_margin, c.robot.limits.margin(f.q).minCoeff());
		if (c.controller.limits != control::LimitMode::Soft && std::isfinite(f.task_scale))
			summary.task_scale_min = std::fmin(summary.task_scale_min, f.task_scale);
		if (targetMovesAt(c.target, f.t) && f.found)
		{
			moving_err_sum += f.err_px;
			++moving_frames;
		}
		{
			const std::lock_guard<std::mutex> lock(published_mutex);
			summarizeInto(published);
		}
		if (f.status != RunStatus::Running) return false;

		const std::size_t slots = commands_in_flight.size();
		commands_in_flight[static_cast<std::size_t>(k) % slots] = f.qdot;
		// The slot after frame k's holds frame k - latency's command.
		qdot_applied = robot->step(commands_in_flight[static_cast<std::size_t>(k + 1) % slots], dt).qdot_applied;
		// logFmt formats (and allocates) before it looks at the level.
		if (k % 100 == 0 && log.getMinLoggingLevel() <= mrpt::system::LVL_DEBUG)
			log.logFmt(mrpt::system::LVL_DEBUG, "frame %d: err %.3f px", k, f.err_px);
		++k;
		return true;
	}

	/// The summary as the run would end with the last frame.
	RunSummary summarized() const
	{
		RunSummary s;
		summarizeInto(s);
		return s;
	}

	/// summarized() into `s`, reusing its strings' and lists' storage: the
	/// per-frame copy for the deadline's thread allocates nothing.
	void summarizeInto(RunSummary& s) const
	{
		s = summary;
		s.status = f.status;
		s.final_err_px = f.err_px;
		s.q_final = f.q;
		s.joints_at_limit.clear();
		for (int i = 0; i < f.q.size(); ++i)
			if (f.q[i] <= c.robot.limits.q_min[i] || f.q[i] >= c.robot.limits.q_max[i])
				s.joints_at_limit.push_back(i + 1);
		s.mean_err_moving_px = moving_frames ? moving_err_sum / moving_frames : std::nan("");
		s.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
	}

	/// Writes summary.json once, whoever comes first: the run's end or the
	/// deadline's thread.
	void writeOnce(const RunSummary& s)
	{
		const std::lock_guard<std::mutex> lock(published_mutex);
		if (!out_dir_ready || summary_written) return;
		writeSummary(s, c, (fs::path(out_dir) / "summary.json").string());
		summary_written = true;
	}

	RunSummary finish()
	{
		if (finished || failed) return summary;
		summary = summarized();
		// Finished before its end (a caller's loop that stopped early): interrupted, never running.
		if (!ended) summary.status = RunStatus::Interrupted;
		ended = finished = true;  // no frame after the files are closed
		recorder.close();
		writeOnce(summary);
		return summary;
	}

	/// The run failed (a write error, the model's own error): it has ended
	/// with status error, and its summary.json says why (recordFailure).
	RunError fail(const std::exception& e)
	{
		ended = failed = true;
		const std::lock_guard<std::mutex> lock(published_mutex);
		const std::string message = recordFailure(c, out_dir_ready ? out_dir : "", e.what(), summary);
		published = summary;
		summary_written = true;
		return RunError(message);
	}

	void writeInterrupted()
	{
		RunSummary s;
		{
			const std::lock_guard<std::mutex> lock(published_mutex);
			s = published;
		}
		s.status = RunStatus::Interrupted;
		s.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
		writeOnce(s);
	}
};

ExperimentSession::ExperimentSession(
	const ExperimentConfig& config, const std::string& out_dir, const std::atomic<bool>* stop,
	mrpt::system::COutputLogger& log)
try : impl_(std::make_unique<Impl>(config, out_dir, stop, log))
{}
catch (const std::exception& e)
{
	RunSummary s;
	throw RunError(recordFailure(config, out_dir, e.what(), s));
}

ExperimentSession::~ExperimentSession() = default;

bool ExperimentSession::step()
{
	if (impl_->ended) return false;
	try
	{
		impl_->ended = !impl_->frame();
	}
	catch (const FilterError& e)
	{
		std::rethrow_exception(e.thrown);  // the frame is not taken; the run goes on
	}
	catch (const std::exception& e)
	{
		throw impl_->fail(e);
	}
	return !impl_->ended;
}

void ExperimentSession::setMeasurementFilter(MeasurementFilter filter) { impl_->filter = std::move(filter); }

RunSummary ExperimentSession::finish()
{
	try
	{
		return impl_->finish();
	}
	catch (const std::exception& e)
	{
		throw impl_->fail(e);
	}
}

void ExperimentSession::writeInterrupted() { impl_->writeInterrupted(); }

const RunSummary& ExperimentSession::summary() const { return impl_->summary; }

viz::FrameView ExperimentSession::lastFrame() const { return {impl_->f, *impl_->m, impl_->extractor.image()}; }

record::TraceLayout traceLayout(const ExperimentConfig& c)
{
	// task_scale only with sns or moveit_servo: the other traces keep their columns.
	return {isCorners(c) ? 8 : 2, c.controller.limits != control::LimitMode::Soft, c.robot.limits, manipulability(c)};
}

viz::RunSetup runSetup(const ExperimentConfig& c)
{
	viz::RunSetup s;
	s.name = c.experiment.name;
	s.camera = c.camera;
	s.target = c.target;
	// The gantry's workspace box is its three slides' range; an arm is drawn itself.
	if (c.robot.model == robot::RobotModel::Afma6) s.limits = JointLimits(c.robot.limits);
	s.arm = c.robot.chain;
	s.camera_mount = c.robot.cameraMount();
	if (c.controller.secondary.joint == control::JointCost::Thresholds) s.activation_rho = c.controller.secondary.rho;
	s.secondary = control::strategyName(c.controller);
	s.frame_period_s = c.experiment.frame_period_s;
	s.max_frames = c.experiment.max_frames;
	return s;
}

Experiment::Experiment(ExperimentConfig config) : config_(std::move(config)) {}

RunSummary Experiment::run(
	const std::string& out_dir, const std::atomic<bool>* stop, mrpt::system::COutputLogger& log,
	const FrameObserver& on_frame)
{
	return run(out_dir, stop, nullptr, log, 0, on_frame);
}

RunSummary Experiment::run(
	const std::string& out_dir, const SignalStop& stop, mrpt::system::COutputLogger& log, int cut_exit_code)
{
	return run(out_dir, &stop.flag(), &stop, log, cut_exit_code, {});
}

RunSummary Experiment::run(
	const std::string& out_dir, const std::atomic<bool>* stop, const SignalStop* deadline_of,
	mrpt::system::COutputLogger& log, int cut_exit_code, const FrameObserver& on_frame)
{
	std::unique_ptr<ExperimentSession> session;
	try
	{
		session = std::make_unique<ExperimentSession>(config_, out_dir, stop, log);
		std::optional<StopDeadline> deadline;
		if (deadline_of)
			deadline.emplace(
				*deadline_of, [&] { session->writeInterrupted(); }, cut_exit_code);
		for (bool running = true; running;)
		{
			running = session->step();
			if (on_frame) on_frame(session->lastFrame());
		}
		if (deadline) deadline->answered();
		return session->finish();
	}
	catch (const RunError&)
	{
		throw;	// the session has written its summary
	}
	catch (const std::exception& e)
	{
		// The frame observer failed: the run fails with it.
		RunSummary s = session ? session->summary() : RunSummary{};
		throw RunError(recordFailure(config_, out_dir, e.what(), s));
	}
}

}  // namespace tfservo::experiment
