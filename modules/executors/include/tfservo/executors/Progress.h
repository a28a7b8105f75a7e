#pragma once
/// A campaign's progress on stderr, the same for every executor (local
/// processes, local workers, a Slurm job followed with --wait): on a
/// terminal a bar redrawn in place with runs done/total, elapsed time, ETA
/// and the counts per status; otherwise one line per finished run, or, for
/// many short runs (per_run_lines = false), one line every few seconds.

#include <tfservo/campaign/CampaignResult.h>

#include <chrono>
#include <functional>
#include <string>

namespace tfservo::executors
{
class Progress
{
   public:
	/// `on_finished` (may be empty) is told of every finished run, quiet or not.
	using Observer = std::function<void(std::size_t, std::size_t, const std::string&, const campaign::RunSummary&)>;
	Progress(std::size_t total, bool quiet, bool per_run_lines = true, Observer on_finished = {});

	/// A run ended, or was found complete (`reused`, counted apart).
	void finished(const std::string& name, const campaign::RunSummary& r, bool reused = false);
	/// Redraws the bar (elapsed time, ETA) without a new run.
	void tick();
	/// Ends the display (the bar's line, the last periodic line).
	void end();
	double elapsed() const;

   private:
	void draw();
	std::string counts() const;

	std::size_t total_, done_ = 0;
	std::size_t lined_ = static_cast<std::size_t>(-1);	///< done_ at the last periodic line
	bool quiet_, tty_, per_run_lines_;
	std::chrono::steady_clock::time_point start_;
	double last_line_s_ = 0;  ///< the last line or redraw
	campaign::StatusCounts counts_;
	int reused_ = 0;  ///< counted apart from their status
	Observer on_finished_;
};

}  // namespace tfservo::executors
