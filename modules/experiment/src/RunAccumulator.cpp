#include "tfservo/experiment/RunAccumulator.h"

#include <tfservo/experiment/ExperimentConfig.h>

#include <algorithm>
#include <cmath>

namespace tfservo::experiment
{
namespace
{
bool targetMovesAt(const vision::TargetOptions& target, double t)
{
	const vision::MotionSegment* active = nullptr;
	for (const auto& seg : target.motion_schedule)
		if (seg.t_s <= t) active = &seg;
	return active && active->v_mps.norm() > 0;
}
}  // namespace

RunAccumulator::RunAccumulator(const ExperimentConfig& c)
	: limits_(c.robot.limits), target_(c.target), scales_task_(c.controller.limits != control::LimitMode::Soft)
{}

void RunAccumulator::add(const FrameRecord& f)
{
	++frames_;
	// 0 on a halted frame: the axes that hit sit exactly on their stop.
	min_margin_ = std::min(min_margin_, limits_.margin(f.q).minCoeff());
	if (scales_task_ && std::isfinite(f.task_scale)) task_scale_min_ = std::fmin(task_scale_min_, f.task_scale);
	if (f.found && targetMovesAt(target_, f.t))
	{
		moving_err_sum_ += f.err_px;
		++moving_frames_;
	}
}

void RunAccumulator::gatheredInto(RunSummary& s) const
{
	s.frames = frames_;
	s.min_limit_margin = min_margin_;
	s.task_scale_min = task_scale_min_;
	s.mean_err_moving_px = moving_frames_ ? moving_err_sum_ / moving_frames_ : kUnknown;
}

void RunAccumulator::summarizeInto(RunSummary& s, const FrameRecord& last) const
{
	gatheredInto(s);
	s.status = last.status;
	s.final_err_px = last.err_px;
	s.q_final = last.q;
	s.joints_at_limit.clear();
	for (int i = 0; i < last.q.size(); ++i)
		if (last.q[i] <= limits_.q_min[i] || last.q[i] >= limits_.q_max[i]) s.joints_at_limit.push_back(i + 1);
}

}  // namespace tfservo::experiment
