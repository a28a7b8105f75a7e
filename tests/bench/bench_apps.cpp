/// Whole closed-loop frames and whole experiments (modules/apps), through
/// ExperimentSession, the steppable form of Experiment::run:
/// - one image-mode frame (render 640x480, detect, control, record, gantry
///   step) for the point (table1_thresholds.ini) and the line
///   (line_thresholds.ini), with these kinds of recording: none (no rawlog,
///   no trace.csv), numbers (rawlog without images + trace.csv), images
///   (rawlog with the grey images inline + trace.csv), images_overlay (the
///   same images in colour with the feature overlay, viz/Overlay.h), and
///   numbers_scene (numbers + the 3D scene's per-frame bookkeeping);
/// - one whole 1000-frame projection-mode experiment (table1_position.ini),
///   setup and summary.json included, recording on (rawlog + trace.csv) and
///   off, and on with the .3Dscene written at its end;
/// - one run of the Table 1 random-start campaign as a summary-only
///   campaign worker runs it (no file), and the campaign's plan.
/// - one projection-mode frame of the gantry (table1_thresholds.ini) and of
///   the arms (ini/robot/<arm>_point.ini), side by side, no recording;
/// - one whole summary-only run of an arm's point task from its start, as a
///   campaign worker runs it, beside the gantry's campaign run.
/// The experiments are those of ini/paper-guessed/, the workload the
/// figures of docs/performance.md were measured on, and the shipped arms.
/// Outputs go to a scratch folder under the system temp directory.

#include <tfservo/campaign/CampaignPlan.h>
#include <tfservo/campaign/RunStore.h>
#include <tfservo/experiment/Experiment.h>
#include <tfservo/experiment/ExperimentConfig.h>

#include <benchmark/benchmark.h>
#include <mrpt/system/COutputLogger.h>

#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "alloc_counter.h"

using namespace tfservo;

namespace
{
namespace fs = std::filesystem;

enum class Recording
{
	None,
	Numbers,
	Images,
	ImagesOverlay,
	NumbersScene
};

/// The views are off unless named: the figures of the other kinds stay
/// comparable with those before the views existed.
std::vector<std::string> recordingOverrides(Recording r)
{
	switch (r)
	{
		case Recording::None: return {"output.rawlog=false", "output.csv=false", "output.scene3d=false"};
		case Recording::Numbers:
			return {"output.rawlog=true", "output.images=none", "output.csv=true", "output.scene3d=false"};
		case Recording::Images:
			return {
				"output.rawlog=true", "output.images=inline", "output.overlay=false", "output.csv=true",
				"output.scene3d=false"};
		case Recording::ImagesOverlay:
			return {
				"output.rawlog=true", "output.images=inline", "output.overlay=true", "output.csv=true",
				"output.scene3d=false"};
		case Recording::NumbersScene:
			return {"output.rawlog=true", "output.images=none", "output.csv=true", "output.scene3d=true"};
	}
	return {};
}

experiment::ExperimentConfig paperConfig(const std::string& file, std::vector<std::string> overrides)
{
	return experiment::ExperimentConfig::load(
		std::string(TFSERVO_SOURCE_DIR) + "/ini/paper-guessed/" + file, overrides);
}

std::string scratch(const std::string& name)
{
	const fs::path p = fs::temp_directory_path() / "tfservo-bench" / name;
	fs::create_directories(p);
	return p.string();
}

mrpt::system::COutputLogger& quietLogger()
{
	static mrpt::system::COutputLogger log("tfservo-bench");
	log.setMinLoggingLevel(mrpt::system::LVL_ERROR);
	return log;
}

experiment::ExperimentConfig armConfig(const std::string& arm, std::vector<std::string> overrides)
{
	return experiment::ExperimentConfig::load(
		std::string(TFSERVO_SOURCE_DIR) + "/ini/robot/" + arm + "_point.ini", overrides);
}

/// One closed-loop frame in image mode. The run never converges (a stop
/// error of 1e-9 px) and is restarted, outside the timing, when it ends
/// and every 1000 frames (which bounds the rawlog on disk).
void BM_ClosedLoopFrame(benchmark::State& st, const char* file, Recording rec)
{
	std::vector<std::string> ov = recordingOverrides(rec);
	ov.push_back("features.source=image");
	ov.push_back("experiment.stop_error_px=1e-9");
	ov.push_back("experiment.stop_error_theta_deg=1e-9");
	ov.push_back("experiment.max_frames=1000");
	const experiment::ExperimentConfig config = paperConfig(file, ov);
	const std::string out = scratch(std::string("frame_") + config.experiment.name);
	auto session = std::make_unique<experiment::ExperimentSession>(config, out, nullptr, quietLogger());
	// The first frame searches the whole image; time the tracked ones.
	session->step();
	bench::AllocationMeter allocs(st);
	int restarts = 0;
	allocs.start();
	for (auto _ : st)
	{
		if (!session->step())
		{
			allocs.pause();
			session.reset();
			session = std::make_unique<experiment::ExperimentSession>(config, out, nullptr, quietLogger());
			session->step();
			++restarts;
			allocs.resume();
		}
	}
	allocs.stop();
	st.counters["restarts"] = restarts;
}
BENCHMARK_CAPTURE(BM_ClosedLoopFrame, point_record_none, "table1_thresholds.ini", Recording::None)
	->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_ClosedLoopFrame, point_record_numbers, "table1_thresholds.ini", Recording::Numbers)
	->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_ClosedLoopFrame, point_record_images, "table1_thresholds.ini", Recording::Images)
	->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_ClosedLoopFrame, point_record_images_overlay, "table1_thresholds.ini", Recording::ImagesOverlay)
	->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_ClosedLoopFrame, point_record_numbers_scene, "table1_thresholds.ini", Recording::NumbersScene)
	->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_ClosedLoopFrame, line_record_none, "line_thresholds.ini", Recording::None)
	->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_ClosedLoopFrame, line_record_numbers, "line_thresholds.ini", Recording::Numbers)
	->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_ClosedLoopFrame, line_record_images, "line_thresholds.ini", Recording::Images)
	->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_ClosedLoopFrame, line_record_images_overlay, "line_thresholds.ini", Recording::ImagesOverlay)
	->Unit(benchmark::kMillisecond);

/// One closed-loop frame in projection mode, no recording: the robot's
/// kinematics, the projection, the controller (thresholds), the step. The
/// run never converges and restarts, outside the timing, after 1000 frames.
/// `perturbed`: every condition of a real cell on top (2 frames of
/// latency, 5 % of the images lost, the controller's intrinsics, mount,
/// encoders and depths off, pixel noise), against the same frame without
/// them.
void BM_ProjectionFrame(benchmark::State& st, const char* robot, bool perturbed)
{
	std::vector<std::string> ov = {
		"features.source=projection", "output.rawlog=false",		   "output.csv=false",
		"output.scene3d=false",		  "experiment.stop_error_px=1e-9", "experiment.max_frames=1000"};
	if (perturbed)
		ov.insert(
			ov.end(),
			{"experiment.latency_frames=2", "experiment.frame_drop_rate=0.05", "experiment.lost_frames_max=1000",
			 "camera.controller_intrinsics_error=[5 -5 4 -4]", "robot.controller_mount_error_rxyz_deg=[1 -2 3]",
			 "robot.controller_mount_error_t_m=[0.005 0 -0.005]",
			 "robot.joint_encoder_noise=[1e-4 1e-4 1e-4 0.01 0.01 0.01]",
			 "robot.joint_encoder_bias=[1e-4 0 0 0.01 0 0]", "controller.depth_source=true",
			 "controller.depth_scale=1.2", "features.noise_px=0.5"});
	const experiment::ExperimentConfig config =
		std::string(robot) == "afma6" ? paperConfig("table1_thresholds.ini", ov) : armConfig(robot, ov);
	auto session = std::make_unique<experiment::ExperimentSession>(config, "", nullptr, quietLogger());
	session->step();
	bench::AllocationMeter allocs(st);
	allocs.start();
	for (auto _ : st)
		if (!session->step())
		{
			allocs.pause();
			session = std::make_unique<experiment::ExperimentSession>(config, "", nullptr, quietLogger());
			session->step();
			allocs.resume();
		}
	allocs.stop();
}
BENCHMARK_CAPTURE(BM_ProjectionFrame, afma6, "afma6", false);
BENCHMARK_CAPTURE(BM_ProjectionFrame, afma6_perturbed, "afma6", true);
BENCHMARK_CAPTURE(BM_ProjectionFrame, viper850, "viper850", false);
BENCHMARK_CAPTURE(BM_ProjectionFrame, ur5e, "ur5e", false);
BENCHMARK_CAPTURE(BM_ProjectionFrame, panda, "panda", false);
BENCHMARK_CAPTURE(BM_ProjectionFrame, iiwa14, "iiwa14", false);

/// A whole experiment of exactly 1000 frames with exact projection (the
/// run cannot converge: stop error 1e-12 px), from the configuration to
/// summary.json. The configuration is parsed once, outside the timing.
void BM_Experiment1000Projection(benchmark::State& st, Recording rec)
{
	std::vector<std::string> ov = recordingOverrides(rec);
	ov.push_back("features.source=projection");
	ov.push_back("experiment.stop_error_px=1e-12");
	ov.push_back("experiment.max_frames=1000");
	experiment::Experiment experiment(paperConfig("table1_position.ini", ov));
	const std::string out = scratch("experiment_projection");
	int frames = 0;
	bench::AllocationMeter allocs(st);
	allocs.start();
	for (auto _ : st)
	{
		const experiment::RunSummary s = experiment.run(out, nullptr, quietLogger());
		frames = s.frames;
	}
	allocs.stop();
	if (frames != 1000) st.SkipWithError(("ran " + std::to_string(frames) + " frames, not 1000").c_str());
	st.counters["frames"] = frames;
}
BENCHMARK_CAPTURE(BM_Experiment1000Projection, record_off, Recording::None)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_Experiment1000Projection, record_on, Recording::Numbers)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_Experiment1000Projection, record_on_scene, Recording::NumbersScene)->Unit(benchmark::kMillisecond);

const char* randomStarts() { return TFSERVO_SOURCE_DIR "/ini/campaigns/random_starts.ini"; }

/// One run of the Table 1 random-start campaign (ini/campaigns/random_starts.ini:
/// thresholds, exact projection) as a summary-only campaign worker runs it:
/// its planned configuration to its record, no file written. The
/// iterations take the campaign's 100 starts in turn.
void BM_CampaignRunSummaryOnly(benchmark::State& st)
{
	const auto plan = campaign::CampaignPlan::load(randomStarts());
	std::size_t next = 0;
	long frames = 0, runs = 0;
	bench::AllocationMeter allocs(st);
	allocs.start();
	for (auto _ : st)
	{
		experiment::Experiment experiment(*plan.runs[next].config);
		frames += experiment.run("", nullptr, quietLogger()).frames;
		++runs;
		next = (next + 1) % plan.runs.size();
	}
	allocs.stop();
	st.counters["frames"] = static_cast<double>(frames) / static_cast<double>(runs);
}
BENCHMARK(BM_CampaignRunSummaryOnly)->Unit(benchmark::kMillisecond);

/// One summary-only run of an arm's point task from its shipped start
/// (exact projection, about 250 frames to convergence), as a campaign
/// worker runs it: the Simbody model built, the loop, the record.
void BM_ArmRunSummaryOnly(benchmark::State& st, const char* arm)
{
	const experiment::ExperimentConfig config = armConfig(arm, {"features.source=projection"});
	long frames = 0, runs = 0;
	for (auto _ : st)
	{
		experiment::Experiment experiment(config);
		frames += experiment.run("", nullptr, quietLogger()).frames;
		++runs;
	}
	st.counters["frames"] = static_cast<double>(frames) / static_cast<double>(runs);
	st.counters["runs_per_s"] = benchmark::Counter(static_cast<double>(runs), benchmark::Counter::kIsRate);
}
BENCHMARK_CAPTURE(BM_ArmRunSummaryOnly, panda, "panda")->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_ArmRunSummaryOnly, ur5e, "ur5e")->Unit(benchmark::kMillisecond);

/// The plan of that campaign with 10,000 starts: the file, the starts,
/// every run's validated configuration and its configuration hash.
void BM_CampaignPlan10000(benchmark::State& st)
{
	for (auto _ : st)
		benchmark::DoNotOptimize(campaign::CampaignPlan::load(randomStarts(), {"random.starts.count=10000"}));
}
BENCHMARK(BM_CampaignPlan10000)->Unit(benchmark::kMillisecond);

/// The same 10,000 hashes, each from the run's whole effective INI: what
/// the plan record paid before the plan kept the hashes of its variants.
void BM_CampaignHashesOfWholeText10000(benchmark::State& st)
{
	const auto plan = campaign::CampaignPlan::load(randomStarts(), {"random.starts.count=10000"});
	for (auto _ : st)
		for (const auto& run : plan.runs) benchmark::DoNotOptimize(campaign::configHash(run.config->effectiveIni()));
}
BENCHMARK(BM_CampaignHashesOfWholeText10000)->Unit(benchmark::kMillisecond);

}  // namespace
