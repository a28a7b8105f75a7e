#pragma once
/// trace.csv: one row per frame, full double precision, flushed row by row
/// so that an interrupted run keeps every frame it recorded. Columns:
/// frame,t,q1..q6,dq1..dq6,err_px,h_s,det_j,jl1..jl6,status,s1..sm,sd1..sdm
/// (SI units; jl = (q - q_end) / (q_max - q_end)), then task_scale when
/// asked for (limits = sns): new columns go at the end, so that a trace
/// without them keeps its bytes.

#include <tfservo/core/joints.h>

#include <cstdio>
#include <string>

namespace tfservo::record
{
struct TraceRow
{
	int frame = 0;
	double t = 0;
	Vector6d q = Vector6d::Zero();
	Vector6d dq = Vector6d::Zero();
	double err_px = 0;
	double h_s = 0;
	double det_j = 0;
	Vector6d jl = Vector6d::Zero();
	const char* status = "running";
	const double* s = nullptr;	///< feature_count values
	const double* sd = nullptr;	 ///< feature_count values
	double task_scale = 1;	///< written only with the task_scale column
};

class TraceWriter
{
   public:
	/// Creates `path` (a symlink there is an error) and writes the header
	/// (with the task_scale column if asked); throws std::runtime_error
	/// naming the file on failure.
	TraceWriter(const std::string& path, int feature_count, bool task_scale = false);
	~TraceWriter();
	TraceWriter(const TraceWriter&) = delete;
	TraceWriter& operator=(const TraceWriter&) = delete;

	/// Writes and flushes one row; a write error throws, naming the file.
	void write(const TraceRow& row);
	/// Closes the file, checked: a write error throws, naming the file.
	void close();

	static std::string header(int feature_count, bool task_scale = false);

   private:
	void flush();

	std::FILE* file_ = nullptr;
	std::string path_;
	int feature_count_;
	bool task_scale_;
};

}  // namespace tfservo::record
