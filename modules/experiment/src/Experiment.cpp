#include "tfservo/experiment/Experiment.h"

#include <tfservo/control/TaskFunctionController.h>
#include <tfservo/core/random.h>
#include <tfservo/core/text.h>
#include <tfservo/experiment/OutputFolder.h>
#include <tfservo/experiment/RunAccumulator.h>
#include <tfservo/experiment/VisualTask.h>
#include <tfservo/record/JsonWriter.h>
#include <tfservo/record/RawlogWriter.h>
#include <tfservo/record/TraceWriter.h>
#include <tfservo/record/atomic_file.h>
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

/// The feature rows of [target] type's task: the point or line, or the four corners.
int configuredFeatures(const ExperimentConfig& c) { return isCorners(c) ? 8 : 2; }

bool manipulability(const ExperimentConfig& c)
{
	return c.controller.secondary.singularity_measure == SingularityMeasure::Manipulability;
}

/// The time from which the target stays still (0 for a static target,
/// infinity if its last segment moves): a run cannot converge before it.
double restTime(const vision::TargetOptions& target)
{
	if (target.motion_schedule.empty()) return 0;
	const auto& last = target.motion_schedule.back();
	return last.v_mps.norm() > 0 ? std::numeric_limits<double>::infinity() : last.t_s;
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
	/// `feature_count`: the task's features (s, s*), which may not be [target] type's.
	Recorder(const ExperimentConfig& c, const std::string& out_dir, mrpt::Clock::time_point start, int feature_count)
		: config_(c), start_(start)
	{
		if (out_dir.empty()) return;  // a summary-only run records nothing
		if (c.output.csv)
		{
			const record::TraceLayout layout = traceLayout(c, feature_count);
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
			{
				// The overlay draws s* as [target] type's features.
				if (feature_count != configuredFeatures(c))
					throw std::invalid_argument(
						"the task given has " + std::to_string(feature_count) + " features; [target] type = " +
						toString(c.target.type) + " has " + std::to_string(configuredFeatures(c)) +
						", which the image overlay draws: set [output] overlay = false or images = none");
				overlay_ = std::make_unique<viz::OverlayPainter>(runSetup(c));
			}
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

/// The closed loop's state between frames: its parts, built once in this
/// order, and the frame under way.
struct ExperimentSession::Impl
{
	const ExperimentConfig& c;
	const std::atomic<bool>* stop;
	mrpt::system::COutputLogger& log;
	std::string out_dir;
	std::chrono::steady_clock::time_point wall_start = std::chrono::steady_clock::now();
	bool out_dir_ready = prepareOutDir();
	std::unique_ptr<Clock> clock;
	std::unique_ptr<Plant> plant;
	std::unique_ptr<FeatureSource> source;
	std::unique_ptr<VisualTask> visual_task;
	std::unique_ptr<ControlLaw> controller = makeControlLaw(c);
	Recorder recorder;
	StopRule stop_rule = stopRule(c);
	RunAccumulator accumulator{c};
	RunSummary summary;
	ExperimentSession::MeasurementFilter filter;

	// The frame under way.
	int k = 0;	///< the next frame
	FrameRecord f;
	/// The frame's measurement (the source's, or `filtered`), valid until the next.
	const vision::FeatureMeasurement* m = nullptr;
	vision::FeatureMeasurement filtered;
	control::Task task;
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
		mrpt::system::COutputLogger& logger, LoopParts& parts)
		: c(config),
		  stop(stop_request),
		  log(logger),
		  out_dir(dir),
		  clock(parts.clock ? std::move(parts.clock) : std::make_unique<SimulatedClock>(c.experiment.frame_period_s)),
		  plant(givenPlant(c, parts)),
		  // The target is placed from the camera's first pose (pose_frame = camera_init).
		  source(parts.source ? std::move(parts.source) : std::make_unique<SimulatedSource>(c, plant->sense().fMc)),
		  visual_task(parts.task ? std::move(parts.task) : makeVisualTask(c)),
		  recorder(c, out_dir, mrpt::Clock::now(), static_cast<int>(visual_task->desired().size()))
	{
		summary.name = c.experiment.name;
		summary.status = RunStatus::Running;
		summary.q_init = c.robot.q_init;
		accumulator.gatheredInto(summary);
		f.s_star = visual_task->desired();
		f.q = c.robot.q_init;
		f.err_px = std::nan("");
		published = summarized();
		for (const std::string& w : recorder.warnings()) log.logStr(mrpt::system::LVL_WARN, w);
	}

	static std::unique_ptr<Plant> givenPlant(const ExperimentConfig& c, LoopParts& parts)
	{
		if (!parts.plant) return std::make_unique<SimulatedPlant>(c);
		const int expected = static_cast<int>(c.robot.q_init.size());
		if (parts.plant->joints() != expected)
			throw std::invalid_argument(
				"the plant given has " + std::to_string(parts.plant->joints()) + " joints; [robot] has " +
				std::to_string(expected));
		return std::move(parts.plant);
	}

	bool prepareOutDir()
	{
		if (out_dir.empty()) return false;
		prepareRunFolder(out_dir, c.experiment.name);
		record::writeFileAtomically((fs::path(out_dir) / "effective.ini").string(), c.effectiveIni());
		return true;
	}

	/// Frame k, the paper's loop: sense, features, control, the stop rule,
	/// the record, act; false when the run ends with it. A robot halted by
	/// the previous step gives the frame where it stopped (status
	/// joint_limit): its command is not applied, so the frame records qdot 0
	/// and h_s NaN.
	bool frame()
	{
		clock->awaitFrame(k);
		begin();
		sense();
		perturb();
		if (f.found)
			control();
		else
			++f.lost_frames;
		decide();
		record();
		if (f.status != RunStatus::Running) return false;
		plant->command(f.qdot, c.experiment.frame_period_s);
		logProgress();
		++k;
		return true;
	}

	/// The frame's time; what the controller gives it is unknown until it runs.
	void begin()
	{
		f.k = k;
		f.t = clock->frameTime(k);
		f.qdot.setZero(plant->joints());
		f.h_s = f.task_scale = f.err_px = f.err_theta_rad = std::nan("");
		f.error.setConstant(visual_task->desired().size(), std::nan(""));
	}

	/// The plant's state, and the source's measurement from there.
	void sense()
	{
		const robot::RobotKinematics& kin = plant->sense();
		f.q = plant->jointPositions();
		f.fMc = kin.fMc;
		f.det_j = kin.det_J;
		f.singularity = kin.singularity;
		m = &source->measure({f.t, f.fMc});
		if (const auto fMt = source->targetPose()) f.fMt = *fMt;
	}

	/// The caller's own perturbation of a found measurement (setMeasurementFilter).
	void perturb()
	{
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
		f.s = visual_task->recorded(*m);
		requireFeatures("recorded", f.s.size());
	}

	/// A task's features are as many as its desired() ones, each frame: the
	/// record's columns are sized by them.
	void requireFeatures(const char* what, Eigen::Index n) const
	{
		if (n != f.s_star.size())
			throw std::logic_error(
				"frame " + std::to_string(k) + ": the task " + what + " " + std::to_string(n) +
				" features; its desired() has " + std::to_string(f.s_star.size()));
	}

	/// The task of the measurement, and the controller's step on what it
	/// reads of the plant; a failed step ends the run with status error.
	void control()
	{
		f.lost_frames = 0;
		visual_task->build(*m, task);
		requireFeatures("built", task.rows());
		const Plant::Reading reading = plant->read();
		const ControlLaw::Result r = controller->step(task, reading.kinematics, reading.q, plant->appliedRates(), f.t);
		f.error = r.error;
		f.qdot = r.qdot;
		f.h_s = r.h_s;
		f.task_scale = r.task_scale;
		visual_task->imageError(f);
		if (r.status != control::StepStatus::Ok)
			summary.error = "frame " + std::to_string(k) + ": the controller's step failed (" + toString(r.status) +
							": " + r.failure + "), the robot stopped";
	}

	/// The frame's status (StopRule); a halted robot commands nothing.
	void decide()
	{
		f.halted = plant->halted();
		f.status = summary.error.empty() ? stop_rule.status(f, stop && stop->load()) : RunStatus::Error;
		if (!f.halted) return;
		f.qdot.setZero();
		f.h_s = f.task_scale = std::nan("");
	}

	/// The frame into the files and the summary.
	void record()
	{
		recorder.write({f, *m, source->image()});
		accumulator.add(f);
		accumulator.gatheredInto(summary);
		const std::lock_guard<std::mutex> lock(published_mutex);
		summarizeInto(published);
	}

	void logProgress()
	{
		// logFmt formats (and allocates) before it looks at the level.
		if (k % 100 == 0 && log.getMinLoggingLevel() <= mrpt::system::LVL_DEBUG)
			log.logFmt(mrpt::system::LVL_DEBUG, "frame %d: err %.3f px", k, f.err_px);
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
		accumulator.summarizeInto(s, f);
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
	mrpt::system::COutputLogger& log, LoopParts parts)
try : impl_(std::make_unique<Impl>(config, out_dir, stop, log, parts))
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

viz::FrameView ExperimentSession::lastFrame() const { return {impl_->f, *impl_->m, impl_->source->image()}; }

record::TraceLayout traceLayout(const ExperimentConfig& c) { return traceLayout(c, configuredFeatures(c)); }

record::TraceLayout traceLayout(const ExperimentConfig& c, int feature_count)
{
	// task_scale only with sns or moveit_servo: the other traces keep their columns.
	return {feature_count, c.controller.limits != control::LimitMode::Soft, c.robot.limits, manipulability(c)};
}

viz::RunSetup runSetup(const ExperimentConfig& c)
{
	viz::RunSetup s;
	s.name = c.experiment.name;
	s.camera = c.camera;
	s.target = c.target;
	s.workspace = c.robot.workspaceBox();
	s.arm = c.robot.chain;
	s.camera_mount = c.robot.cameraMount();
	if (c.controller.secondary.joint == control::JointCost::Thresholds)
		s.activation_box = c.robot.workspaceBox(c.controller.secondary.rho);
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
