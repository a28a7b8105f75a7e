#include "tfservo/experiment/SignalStop.h"

#include <time.h>
#include <unistd.h>

#include <csignal>

namespace tfservo::experiment
{
namespace
{
// Lock-free, so that a signal handler may set them.
std::atomic<bool> g_stop{false};
std::atomic<int> g_signals{0};
std::atomic<long long> g_first_signal_ns{0};
static_assert(
	std::atomic<bool>::is_always_lock_free && std::atomic<int>::is_always_lock_free &&
	std::atomic<long long>::is_always_lock_free);

long long monotonicNs()
{
	timespec now{};
	clock_gettime(CLOCK_MONOTONIC, &now);  // async-signal-safe
	return now.tv_sec * 1000000000LL + now.tv_nsec;
}

void requestStop(int)
{
	g_stop = true;
	const long long now = monotonicNs();
	if (g_signals == 0)
	{
		g_first_signal_ns = now;
		g_signals = 1;
	}
	else if (now - g_first_signal_ns >= SignalStop::kSameStop.count() * 1000000LL)
		++g_signals;
}
}  // namespace

SignalStop::SignalStop()
{
	g_stop = false;
	g_signals = 0;
	previous_int_ = std::signal(SIGINT, requestStop);
	previous_term_ = std::signal(SIGTERM, requestStop);
}

SignalStop::~SignalStop()
{
	std::signal(SIGINT, previous_int_);
	std::signal(SIGTERM, previous_term_);
}

bool SignalStop::requested() const { return g_stop; }

const std::atomic<bool>& SignalStop::flag() const { return g_stop; }

void SignalStop::request() { g_stop = true; }

int SignalStop::signals() const { return g_signals; }

StopDeadline::StopDeadline(
	const SignalStop& stop, std::function<void()> last_words, int exit_code, std::chrono::milliseconds grace)
{
	thread_ = std::thread([this, &stop, last_words = std::move(last_words), exit_code, grace] {
		// Polled: a signal handler cannot notify a condition variable.
		constexpr std::chrono::milliseconds period{10};
		std::chrono::steady_clock::time_point asked{};
		for (std::unique_lock<std::mutex> lock(mutex_); !done_;
			 ended_.wait_for(lock, period, [this] { return done_.load(); }))
		{
			if (!stop.requested()) continue;
			const auto now = std::chrono::steady_clock::now();
			if (asked == std::chrono::steady_clock::time_point{}) asked = now;
			if (stop.signals() < 2 && (answered_ || now - asked < grace)) continue;
			if (done_) return;
			lock.unlock();
			try
			{
				last_words();
			}
			catch (...)
			{
				// Nothing more can be written: the process ends all the same.
			}
			_exit(exit_code);
		}
	});
}

StopDeadline::~StopDeadline()
{
	{
		const std::lock_guard<std::mutex> lock(mutex_);
		done_ = true;
	}
	ended_.notify_all();
	thread_.join();
}

}  // namespace tfservo::experiment
