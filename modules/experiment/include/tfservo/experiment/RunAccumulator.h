#pragma once
/// What a run's summary gathers frame by frame, as the loop feeds it each
/// frame's record: the frames, the smallest distance to a joint limit, the
/// smallest task scale (a controller that scales its task), the mean image
/// error while the target moves; then the final state of the last frame.

#include <tfservo/core/FrameRecord.h>
#include <tfservo/core/joints.h>
#include <tfservo/experiment/RunSummary.h>
#include <tfservo/vision/TargetOptions.h>

namespace tfservo::experiment
{
struct ExperimentConfig;

class RunAccumulator
{
   public:
	explicit RunAccumulator(const ExperimentConfig& c);

	void add(const FrameRecord& f);
	/// The gathered fields of `s`: frames, min_limit_margin, task_scale_min,
	/// mean_err_moving_px; its other fields untouched.
	void gatheredInto(RunSummary& s) const;
	/// gatheredInto(s) and the final state of `last` (status, final_err_px,
	/// q_final, joints_at_limit). Allocation-free once `s` holds the joints.
	void summarizeInto(RunSummary& s, const FrameRecord& last) const;

   private:
	JointLimitsX limits_;
	vision::TargetOptions target_;
	bool scales_task_;
	int frames_ = 0;
	/// The largest margin there is: the middle of every range.
	double min_margin_ = 0.5;
	double task_scale_min_ = kUnknown;
	double moving_err_sum_ = 0;
	int moving_frames_ = 0;
};

}  // namespace tfservo::experiment
