#pragma once
/// trace.csv's columns as one table (TraceWriter.h lists them): the writer
/// prints each row from it, and a caller that keeps a run's trace in memory
/// (the Python package) takes the very same values.

#include <tfservo/core/FrameRecord.h>
#include <tfservo/core/joints.h>

#include <functional>
#include <string>
#include <vector>

namespace tfservo::record
{
/// What decides the columns of a run's trace.
struct TraceLayout
{
	int feature_count = 2;	///< 2 (point, line) or 8 (corners)
	bool task_scale = false;  ///< the task_scale column (limits = sns, moveit_servo)
	JointLimitsX limits;  ///< its joint count sizes the joint columns; jl = normalized(q)
	bool manipulability = false;  ///< the manipulability column
};

struct TraceColumn
{
	enum class Kind
	{
		Integer,  ///< the frame index
		Number,	 ///< a double, written with 17 significant digits (exact)
		Status	///< the frame's RunStatus, written as its word
	};
	std::string name;
	Kind kind = Kind::Number;
	/// The cell's value; for Kind::Status the status as its enum's number.
	std::function<double(const FrameRecord&)> value;
};

std::vector<TraceColumn> traceColumns(const TraceLayout& layout);

}  // namespace tfservo::record
