#pragma once
/// SIGINT and SIGTERM as a stop request: the one signal handler of every
/// tfservo process. While a SignalStop lives, these signals set its flag
/// instead of ending the process; a run polls the flag once per frame (it
/// ends with status interrupted and a complete summary; StopDeadline cuts
/// a frame that takes too long), a campaign stops starting runs and stops
/// those under way, and the reports are still written. One at a time; the
/// destructor puts the previous handlers back. A process forked while it
/// lives (a campaign's run or worker) inherits the handler and its own copy
/// of the flag: a signal to that process stops that process's run.

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <functional>
#include <mutex>
#include <thread>

namespace tfservo::experiment
{
class SignalStop
{
   public:
	SignalStop();
	~SignalStop();
	SignalStop(const SignalStop&) = delete;
	SignalStop& operator=(const SignalStop&) = delete;

	/// A SIGINT or SIGTERM arrived since construction, or request() was called.
	bool requested() const;
	/// The flag a run polls (ExperimentSession's stop request).
	const std::atomic<bool>& flag() const;
	/// A stop asked for otherwise (the live window closed).
	void request();
	/// Signals this close after the first are the same stop: Ctrl-C sends
	/// SIGINT to a campaign and its runs at once, and the campaign forwards
	/// SIGTERM to them within its 50 ms poll.
	static constexpr std::chrono::milliseconds kSameStop{150};

	/// How many stops by SIGINT or SIGTERM arrived since construction: a
	/// signal within kSameStop of the first does not count.
	int signals() const;

   private:
	using Handler = void (*)(int);
	Handler previous_int_, previous_term_;
};

/// Stop means stop, even in the middle of a slow frame: while a
/// StopDeadline lives, a stop request that is still not answered after
/// `grace`, or a second signal, ends the process from the deadline's own
/// thread: `last_words()` (what can be written of the record, e.g. an
/// interrupted summary of the frames so far), then _exit(`exit_code`). A
/// thread rather than the signal handler: what is written allocates and
/// does I/O, which a handler may not do, and the loop may be anywhere.
class StopDeadline
{
   public:
	/// A frame at video rate takes 40 ms; the rest of the second is for the
	/// summary and a campaign's tables.
	static constexpr std::chrono::milliseconds kGrace{500};

	StopDeadline(
		const SignalStop& stop, std::function<void()> last_words, int exit_code,
		std::chrono::milliseconds grace = kGrace);
	/// The run has answered the stop (its loop ended): what is left, writing
	/// its files, is not cut after the grace; a second signal still cuts it.
	void answered() { answered_ = true; }
	/// The process answered: the deadline is off.
	~StopDeadline();
	StopDeadline(const StopDeadline&) = delete;
	StopDeadline& operator=(const StopDeadline&) = delete;

   private:
	std::atomic<bool> done_{false}, answered_{false};
	/// Wakes the thread from its poll when the run ends, so that a
	/// campaign's worker does not wait out the period after every run.
	std::mutex mutex_;
	std::condition_variable ended_;
	std::thread thread_;
};

}  // namespace tfservo::experiment
