#include "tfservo/record/TraceWriter.h"

#include <tfservo/record/atomic_file.h>

#include <fcntl.h>
#include <unistd.h>

#include <stdexcept>

namespace tfservo::record
{
namespace
{
void number(std::FILE* f, double v) { std::fprintf(f, "%.17g", v); }
}  // namespace

std::vector<TraceColumn> traceColumns(const TraceLayout& layout)
{
	using Kind = TraceColumn::Kind;
	const int joints = layout.limits.joints();
	std::vector<TraceColumn> c;
	c.push_back({"frame", Kind::Integer, [](const FrameRecord& r) { return double(r.k); }});
	c.push_back({"t", Kind::Number, [](const FrameRecord& r) { return r.t; }});
	for (int i = 0; i < joints; ++i)
		c.push_back({"q" + std::to_string(i + 1), Kind::Number, [i](const FrameRecord& r) { return r.q[i]; }});
	for (int i = 0; i < joints; ++i)
		c.push_back({"dq" + std::to_string(i + 1), Kind::Number, [i](const FrameRecord& r) { return r.qdot[i]; }});
	c.push_back({"err_px", Kind::Number, [](const FrameRecord& r) { return r.err_px; }});
	c.push_back({"h_s", Kind::Number, [](const FrameRecord& r) { return r.h_s; }});
	c.push_back({"det_j", Kind::Number, [](const FrameRecord& r) { return r.det_j; }});
	for (int i = 0; i < joints; ++i)
		c.push_back({"jl" + std::to_string(i + 1), Kind::Number, [i, limits = layout.limits](const FrameRecord& r) {
						 return limits.normalized(r.q)[i];
					 }});
	c.push_back({"status", Kind::Status, [](const FrameRecord& r) { return double(static_cast<int>(r.status)); }});
	for (int i = 0; i < layout.feature_count; ++i)
		c.push_back({"s" + std::to_string(i + 1), Kind::Number, [i](const FrameRecord& r) { return r.s[i]; }});
	for (int i = 0; i < layout.feature_count; ++i)
		c.push_back({"sd" + std::to_string(i + 1), Kind::Number, [i](const FrameRecord& r) { return r.s_star[i]; }});
	if (layout.task_scale) c.push_back({"task_scale", Kind::Number, [](const FrameRecord& r) { return r.task_scale; }});
	if (layout.manipulability)
		c.push_back({"manipulability", Kind::Number, [](const FrameRecord& r) { return r.singularity; }});
	return c;
}

std::string TraceWriter::header(int feature_count, bool task_scale, int joints, bool manipulability)
{
	std::string h;
	TraceLayout layout{feature_count, task_scale, {}, manipulability};
	layout.limits.q_min.setZero(joints);
	layout.limits.q_max.setZero(joints);
	for (const auto& column : traceColumns(layout)) h += (h.empty() ? "" : ",") + column.name;
	return h;
}

TraceWriter::TraceWriter(
	const std::string& path, int feature_count, bool task_scale, const JointLimitsX& limits, bool manipulability)
	: path_(path), columns_(traceColumns({feature_count, task_scale, limits, manipulability}))
{
	// O_NOFOLLOW: a symlink left at `path` is an error, never written through.
	const int fd = ::open(path.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_NOFOLLOW | O_CLOEXEC, 0666);
	if (fd < 0 || !(file_ = fdopen(fd, "w")))
	{
		const std::string why = systemError();
		if (fd >= 0) ::close(fd);
		throw std::runtime_error(path + ": cannot open for writing (" + why + ")");
	}
	std::fprintf(file_, "%s\n", header(feature_count, task_scale, limits.joints(), manipulability).c_str());
	flush();
}

TraceWriter::~TraceWriter()
{
	// Not checked here: a destructor runs when the run has already failed.
	if (file_) std::fclose(file_);
}

void TraceWriter::flush()
{
	if (std::ferror(file_) || std::fflush(file_) != 0)
		throw std::runtime_error(path_ + ": write error (" + systemError() + ")");
}

void TraceWriter::write(const FrameRecord& frame)
{
	for (std::size_t i = 0; i < columns_.size(); ++i)
	{
		if (i > 0) std::fputc(',', file_);
		const TraceColumn& column = columns_[i];
		switch (column.kind)
		{
			case TraceColumn::Kind::Integer: std::fprintf(file_, "%d", static_cast<int>(column.value(frame))); break;
			case TraceColumn::Kind::Number: number(file_, column.value(frame)); break;
			case TraceColumn::Kind::Status: std::fputs(toString(frame.status), file_); break;
		}
	}
	std::fputc('\n', file_);
	flush();
}

void TraceWriter::close()
{
	if (!file_) return;
	std::FILE* f = file_;
	file_ = nullptr;
	const bool failed = std::ferror(f);
	if (std::fclose(f) != 0 || failed) throw std::runtime_error(path_ + ": write error (" + systemError() + ")");
}

}  // namespace tfservo::record
