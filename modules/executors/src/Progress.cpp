#include "tfservo/executors/Progress.h"

#include <unistd.h>

#include <algorithm>
#include <cstdio>

namespace tfservo::executors
{
namespace
{
std::string clock(double s)
{
	char buf[32];
	std::snprintf(buf, sizeof(buf), "%d:%02d", static_cast<int>(s) / 60, static_cast<int>(s) % 60);
	return buf;
}

/// Seconds between two progress lines of a campaign of short runs.
constexpr double kLineInterval_s = 5;
/// Seconds between two redraws of the bar.
constexpr double kRedraw_s = 0.1;
}  // namespace

Progress::Progress(std::size_t total, bool quiet, bool per_run_lines, Observer on_finished)
	: total_(total),
	  quiet_(quiet),
	  tty_(isatty(STDERR_FILENO)),
	  per_run_lines_(per_run_lines),
	  start_(std::chrono::steady_clock::now()),
	  on_finished_(std::move(on_finished))
{}

void Progress::finished(const std::string& name, const campaign::RunSummary& r, bool reused)
{
	++done_;
	if (reused)
		++reused_;
	else
		++counts_[r.status];
	if (on_finished_) on_finished_(done_, total_, name, r);
	if (quiet_) return;
	if (tty_)
		tick();
	else if (per_run_lines_)
		std::fprintf(
			stderr, "[%zu/%zu] %s: %s%s (%d frames, %.2f s)%s%s\n", done_, total_, name.c_str(), toString(r.status),
			reused ? ", reused" : "", r.frames, r.wall_time_s, r.error.empty() ? "" : ": ", r.error.c_str());
	else
		tick();
}

void Progress::tick()
{
	if (quiet_) return;
	if (tty_ && (elapsed() - last_line_s_ >= kRedraw_s || done_ == total_))
	{
		last_line_s_ = elapsed();
		draw();
	}
	else if (!tty_ && !per_run_lines_ && elapsed() - last_line_s_ >= kLineInterval_s)
	{
		last_line_s_ = elapsed();
		lined_ = done_;
		std::fprintf(stderr, "[%zu/%zu] elapsed %s%s\n", done_, total_, clock(elapsed()).c_str(), counts().c_str());
	}
}

void Progress::end()
{
	if (quiet_) return;
	if (tty_)
	{
		draw();
		std::fprintf(stderr, "\n");
	}
	else if (!per_run_lines_ && done_ != lined_)
		std::fprintf(stderr, "[%zu/%zu] elapsed %s%s\n", done_, total_, clock(elapsed()).c_str(), counts().c_str());
}

double Progress::elapsed() const
{
	return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
}

std::string Progress::counts() const
{
	auto list = campaign::byName(counts_);
	if (reused_) list.emplace_back("reused", reused_);
	std::sort(list.begin(), list.end());
	std::string text;
	for (const auto& [status, n] : list) text += " " + status + " " + std::to_string(n);
	return text;
}

void Progress::draw()
{
	const int width = 30;
	const int filled = total_ ? static_cast<int>(width * done_ / total_) : width;
	const double t = elapsed();
	const double eta = done_ ? t / done_ * (total_ - done_) : 0;
	std::fprintf(
		stderr, "\r[%s%s] %zu/%zu  elapsed %s  ETA %s %s\033[K", std::string(filled, '#').c_str(),
		std::string(width - filled, '.').c_str(), done_, total_, clock(t).c_str(), done_ ? clock(eta).c_str() : "--:--",
		counts().c_str());
}

}  // namespace tfservo::executors
