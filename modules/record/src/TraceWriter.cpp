#include <fcntl.h>
#include <tfservo/record/TraceWriter.h>
#include <tfservo/record/atomic_file.h>
#include <unistd.h>

#include <stdexcept>

namespace tfservo::record
{
namespace
{
void column(std::FILE* f, double v) { std::fprintf(f, ",%.17g", v); }
}  // namespace

std::string TraceWriter::header(int feature_count, bool task_scale)
{
	std::string h = "frame,t";
	for (const char* group : {"q", "dq"})
		for (int i = 1; i <= kJoints; ++i) h += "," + std::string(group) + std::to_string(i);
	h += ",err_px,h_s,det_j";
	for (int i = 1; i <= kJoints; ++i) h += ",jl" + std::to_string(i);
	h += ",status";
	for (const char* group : {"s", "sd"})
		for (int i = 1; i <= feature_count; ++i)
			h += "," + std::string(group) + std::to_string(i);
	if (task_scale) h += ",task_scale";
	return h;
}

TraceWriter::TraceWriter(const std::string& path, int feature_count, bool task_scale)
	: path_(path), feature_count_(feature_count), task_scale_(task_scale)
{
	// O_NOFOLLOW: a symlink left at `path` is an error, never written through.
	const int fd = ::open(path.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_NOFOLLOW | O_CLOEXEC, 0666);
	if (fd < 0 || !(file_ = fdopen(fd, "w")))
	{
		const std::string why = systemError();
		if (fd >= 0) ::close(fd);
		throw std::runtime_error(path + ": cannot open for writing (" + why + ")");
	}
	std::fprintf(file_, "%s\n", header(feature_count, task_scale).c_str());
	flush();
}

TraceWriter::~TraceWriter()
{
	// Not checked here: a destructor runs when the run has already failed.
	if (file_) std::fclose(file_);
}

void TraceWriter::flush()
{
	if (std::ferror(file_) || std::fflush(file_) != 0) throw std::runtime_error(path_ + ": write error (" + systemError() + ")");
}

void TraceWriter::write(const TraceRow& r)
{
	std::fprintf(file_, "%d", r.frame);
	column(file_, r.t);
	for (int i = 0; i < kJoints; ++i) column(file_, r.q[i]);
	for (int i = 0; i < kJoints; ++i) column(file_, r.dq[i]);
	column(file_, r.err_px);
	column(file_, r.h_s);
	column(file_, r.det_j);
	for (int i = 0; i < kJoints; ++i) column(file_, r.jl[i]);
	std::fprintf(file_, ",%s", r.status);
	for (int i = 0; i < feature_count_; ++i) column(file_, r.s[i]);
	for (int i = 0; i < feature_count_; ++i) column(file_, r.sd[i]);
	if (task_scale_) column(file_, r.task_scale);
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
