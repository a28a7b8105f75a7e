#include <tfservo/record/TraceWriter.h>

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
	file_ = std::fopen(path.c_str(), "w");
	if (!file_) throw std::runtime_error(path + ": cannot open for writing");
	std::fprintf(file_, "%s\n", header(feature_count, task_scale).c_str());
	std::fflush(file_);
}

TraceWriter::~TraceWriter() { close(); }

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
	if (std::fflush(file_) != 0) throw std::runtime_error(path_ + ": write error");
}

void TraceWriter::close()
{
	if (file_) std::fclose(file_);
	file_ = nullptr;
}

}  // namespace tfservo::record
