#pragma once
/// When a closed-loop run ends: the status of one frame as a pure function
/// of that frame's state, apart from the loop (Experiment.h) so that every
/// branch and their order can be tested alone.

#include <tfservo/core/FrameRecord.h>

#include <cmath>

namespace tfservo::experiment
{
/// The run's stop thresholds ([experiment], the target's motion).
struct StopRule
{
	double error_px = 1.0;
	/// A line converges only when theta is within error_theta_rad too (NaN:
	/// never); so does any task whose image error gives a theta (a task
	/// given through LoopParts).
	bool line = false;
	double error_theta_rad = 0;
	/// The time from which the target stays still (infinity if it never
	/// does): no convergence before it.
	double target_rest_s = 0;
	int lost_frames_max = 5;
	int max_frames = 3000;

	/// The status of frame f (its status member aside), in order of
	/// precedence: joint_limit (halted, whatever else); then converged
	/// (found, errors below the thresholds, t >= target_rest_s) or
	/// target_lost (lost more than lost_frames_max frames running); then
	/// interrupted (`stop_requested`, e.g. SIGINT); then max_frames (this is
	/// the last frame allowed); else running.
	RunStatus status(const FrameRecord& f, bool stop_requested) const
	{
		if (f.halted) return RunStatus::JointLimit;
		if (f.found)
		{
			const bool theta_ok = (!line && std::isnan(f.err_theta_rad)) || f.err_theta_rad < error_theta_rad;
			if (f.err_px < error_px && theta_ok && f.t >= target_rest_s) return RunStatus::Converged;
		}
		else if (f.lost_frames > lost_frames_max)
			return RunStatus::TargetLost;
		if (stop_requested) return RunStatus::Interrupted;
		if (f.k + 1 >= max_frames) return RunStatus::MaxFrames;
		return RunStatus::Running;
	}
};

}  // namespace tfservo::experiment
