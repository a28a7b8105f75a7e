#pragma once
/// What the controller servoes on, from a frame's measurement: the task's
/// features (control::Task: s, s*, their depths or planes), and what the
/// record and the stop rule read of it (s as trace.csv writes it, the image
/// error). One per target type, all image-based today: a point (the tag's
/// centre), a line, the tag's four corners; a pose task is another. A
/// caller's own is given to the loop through LoopParts::task (Experiment.h);
/// its features may be other than [target] type's, from the measurement
/// the type gives.

#include <tfservo/control/features.h>
#include <tfservo/core/FrameRecord.h>
#include <tfservo/vision/FeatureMeasurement.h>

#include <memory>

namespace tfservo::experiment
{
struct ExperimentConfig;

class VisualTask
{
   public:
	virtual ~VisualTask() = default;
	/// s*, as the record writes it.
	virtual const control::TaskVector& desired() const = 0;
	/// The task of a found measurement `m` into `task` (cleared first), of
	/// desired()'s rows.
	virtual void build(const vision::FeatureMeasurement& m, control::Task& task) const = 0;
	/// The measured features as trace.csv and the rawlog write them: as
	/// many as desired()'s, found or not (NaN when lost).
	virtual control::TaskVector recorded(const vision::FeatureMeasurement& m) const = 0;
	/// The stop test's image error of `f.error` into f.err_px and
	/// f.err_theta_rad, in the pixels of the controller's intrinsics, where
	/// its goal is.
	virtual void imageError(FrameRecord& f) const = 0;
};

/// The task of [target] type with [features] desired (or desired_pose) and
/// [controller] depth_scale.
std::unique_ptr<VisualTask> makeVisualTask(const ExperimentConfig& c);

}  // namespace tfservo::experiment
