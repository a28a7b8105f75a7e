#pragma once
/// One closed-loop experiment, frame by frame (docs/architecture.md). Each
/// frame, at the clock's time for it:
///   1. sense: the plant's state (joints, the camera's pose, the
///      singularity measure), and the feature source's measurement from
///      there (rendered image + detector, or exact projection);
///   2. perturb: the caller's own filter of a found measurement;
///   3. control: target found, qdot(k) and the feature error from the
///      controller, on what the plant lets it read (encoders, belief);
///   4. decide the frame's status (StopRule.h);
///   5. record frame k (trace.csv, rawlog, images, 3D scene);
///   6. running: command the plant with qdot(k) for one frame period
///      (latency, saturation, hard stops), next frame.
/// A joint that reached its stop with on_joint_limit = stop halts the
/// robot: the next frame, measured where it stopped, is recorded with
/// status joint_limit (qdot 0, h_s NaN) and ends the run. Other ends: error
/// below the stop thresholds with the target at rest for good (converged),
/// target lost for more than lost_frames_max frames (target_lost, the robot
/// stopped), a stop request such as SIGINT (interrupted), max_frames
/// reached (max_frames).

#include <tfservo/experiment/Clock.h>
#include <tfservo/experiment/ExperimentConfig.h>
#include <tfservo/experiment/FeatureSource.h>
#include <tfservo/experiment/Plant.h>
#include <tfservo/experiment/RunSummary.h>
#include <tfservo/experiment/SignalStop.h>
#include <tfservo/experiment/StopRule.h>
#include <tfservo/experiment/VisualTask.h>
#include <tfservo/record/TraceColumns.h>
#include <tfservo/vision/FeatureMeasurement.h>
#include <tfservo/viz/FrameView.h>

#include <mrpt/system/COutputLogger.h>

#include <atomic>
#include <functional>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

namespace tfservo::experiment
{
/// A run that failed once started (a write error, the model's own error);
/// its summary.json says so (status error, the message) when it could be
/// written. The message is one line.
struct RunError : std::runtime_error
{
	using std::runtime_error::runtime_error;
};

/// The parts of the loop a caller gives in place of the ones of the
/// configuration (each null: the configuration's part): a plant (a robot
/// driver), a feature source (a camera), a clock (wall-clock pacing), a
/// task (what the controller servoes on: makeVisualTask's otherwise). The
/// simulated source, when none is given, places the target from the
/// plant's first pose. A plant must have the configuration's joints. A
/// task may have other features than [target] type's: the record (s*
/// columns, trace.csv's header, the rawlog) takes the task's count, but the
/// recorded image overlay, which draws [target] type's features, refuses
/// it (both counts named).
struct LoopParts
{
	std::unique_ptr<Plant> plant;
	std::unique_ptr<FeatureSource> source;
	std::unique_ptr<Clock> clock;
	std::unique_ptr<VisualTask> task;
};

/// One experiment as a steppable session, for callers that drive the loop
/// themselves (benchmarks, a GUI): the constructor does everything run()
/// does before the first frame (out_dir, effective.ini, the gantry, the
/// feature extractor, the controller, the recorder), step() runs one frame
/// of the loop above and returns false once the run has ended, finish()
/// writes summary.json and returns the summary. Experiment::run is exactly
/// this sequence. `config` and `log` must outlive the session. An empty
/// `out_dir` writes no file at all (a campaign's summary-only runs): the
/// summary is only returned. A failure (a write error, the model's own
/// error) in the constructor, step() or finish() throws RunError after
/// writing summary.json with status error, and ends the run: step() is
/// then false and finish() returns that summary.
class ExperimentSession
{
   public:
	ExperimentSession(
		const ExperimentConfig& config, const std::string& out_dir, const std::atomic<bool>* stop,
		mrpt::system::COutputLogger& log, LoopParts parts = {});
	~ExperimentSession();
	ExperimentSession(const ExperimentSession&) = delete;
	ExperimentSession& operator=(const ExperimentSession&) = delete;

	/// One frame; false when the run has ended or finish() was called (then a no-op).
	bool step();
	/// Called on each found measurement before the controller reads it
	/// (after [features] noise_px and the controller's intrinsics), to
	/// change it: a caller's own perturbation. Setting found = false loses
	/// the frame's target. Empty: none (the default). An exception it
	/// throws comes out of step() as it was: that frame is not taken, the
	/// run goes on.
	using MeasurementFilter = std::function<void(vision::FeatureMeasurement&)>;
	void setMeasurementFilter(MeasurementFilter filter);
	/// Completes the summary (final state, wall time), closes the files and
	/// writes summary.json; before the run's end, with status interrupted.
	/// Once: a second call returns the same summary.
	RunSummary finish();
	/// For a StopDeadline's thread, while a frame may be under way:
	/// summary.json of the frames completed so far with status interrupted,
	/// unless finish() wrote it already.
	void writeInterrupted();
	/// The summary so far (frames, margins).
	const RunSummary& summary() const;
	/// The frame the last step() ran, as the views draw it (the live window);
	/// its pointers are valid until the next step().
	viz::FrameView lastFrame() const;

   private:
	struct Impl;
	std::unique_ptr<Impl> impl_;
};

class Experiment
{
   public:
	explicit Experiment(ExperimentConfig config);

	/// Runs into `out_dir` (created, and cleared of an earlier run's files:
	/// prepareRunFolder): effective.ini, trace.csv, <name>.rawlog,
	/// summary.json. `stop` (may be null) is polled once per frame. Every
	/// frame is on disk as soon as it is recorded. A failure throws RunError
	/// after writing summary.json with status error and the message.
	/// `on_frame`, when given, sees every frame as it is recorded.
	using FrameObserver = std::function<void(const viz::FrameView&)>;
	RunSummary run(
		const std::string& out_dir, const std::atomic<bool>* stop, mrpt::system::COutputLogger& log,
		const FrameObserver& on_frame = {});
	/// The run of a process that `stop` stops: a stop request the run has
	/// not answered within StopDeadline::kGrace (a slow frame), or a second
	/// signal, ends the process with exit code 0 and summary.json of the
	/// frames so far, status interrupted (the frame under way is lost),
	/// with `cut_exit_code` (0: as a run that completed).
	RunSummary run(
		const std::string& out_dir, const SignalStop& stop, mrpt::system::COutputLogger& log, int cut_exit_code = 0);

	const ExperimentConfig& config() const { return config_; }

   private:
	RunSummary run(
		const std::string& out_dir, const std::atomic<bool>* stop, const SignalStop* deadline_of,
		mrpt::system::COutputLogger& log, int cut_exit_code, const FrameObserver& on_frame);

	ExperimentConfig config_;
};

/// The columns of the run's trace.csv: [target] type's features, or
/// `feature_count` of them (a task given through LoopParts).
record::TraceLayout traceLayout(const ExperimentConfig& config);
record::TraceLayout traceLayout(const ExperimentConfig& config, int feature_count);

/// What the views (overlay, 3D scene, live window) need of a configuration.
viz::RunSetup runSetup(const ExperimentConfig& config);

}  // namespace tfservo::experiment
