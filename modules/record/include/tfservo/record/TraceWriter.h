#pragma once
/// trace.csv: one row per frame (a FrameRecord), full double precision,
/// flushed row by row so that an interrupted run keeps every frame it
/// recorded. Columns:
/// frame,t,q1..qN,dq1..dqN,err_px,h_s,det_j,jl1..jlN,status,s1..sm,sd1..sdm
/// (SI units; N the robot's joints, 6 for the gantry; jl = (q - q_end) /
/// (q_max - q_end); det_j NaN for N != 6), then task_scale when asked for
/// (limits = sns), then manipulability when it is the singularity measure:
/// new columns go at the end, so that a trace without them keeps its bytes.
/// The columns are one table (TraceColumns.h), a header word and a cell each.

#include <tfservo/core/FrameRecord.h>
#include <tfservo/core/joints.h>
#include <tfservo/record/TraceColumns.h>

#include <cstdio>
#include <string>
#include <vector>

namespace tfservo::record
{
class TraceWriter
{
   public:
	/// Creates `path` (a symlink there is an error) and writes the header
	/// (with the task_scale and manipulability columns if asked); throws
	/// std::runtime_error naming the file on failure. The joint count is
	/// that of `limits`.
	TraceWriter(
		const std::string& path, int feature_count, bool task_scale, const JointLimitsX& limits,
		bool manipulability = false);
	~TraceWriter();
	TraceWriter(const TraceWriter&) = delete;
	TraceWriter& operator=(const TraceWriter&) = delete;

	/// Writes and flushes one row; a write error throws, naming the file.
	void write(const FrameRecord& frame);
	/// Closes the file, checked: a write error throws, naming the file.
	void close();

	static std::string header(int feature_count, bool task_scale, int joints, bool manipulability = false);

   private:
	void flush();

	std::FILE* file_ = nullptr;
	std::string path_;
	std::vector<TraceColumn> columns_;
};

}  // namespace tfservo::record
