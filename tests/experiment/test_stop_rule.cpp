/// The stop rule of the closed loop, branch by branch and in its order of
/// precedence: joint_limit, then converged or target_lost, then
/// interrupted, then max_frames.

#include <tfservo/experiment/SignalStop.h>
#include <tfservo/experiment/StopRule.h>

#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <csignal>
#include <limits>
#include <thread>

using namespace tfservo;

namespace
{
/// A frame's record and whether a stop is asked for: what the rule looks at.
struct FrameFacts : FrameRecord
{
	bool stop_requested = false;
};

RunStatus statusOf(const experiment::StopRule& rule, const FrameFacts& f) { return rule.status(f, f.stop_requested); }

experiment::StopRule pointRule()
{
	experiment::StopRule r;
	r.error_px = 1.0;
	r.target_rest_s = 2.0;
	r.lost_frames_max = 5;
	r.max_frames = 100;
	return r;
}

/// A frame that goes on: target found, error above the threshold.
FrameFacts running()
{
	FrameFacts f;
	f.k = 10;
	f.t = 3.0;
	f.found = true;
	f.err_px = 4.0;
	return f;
}

FrameFacts converging()
{
	FrameFacts f = running();
	f.err_px = 0.5;
	return f;
}

FrameFacts lost(int frames)
{
	FrameFacts f = running();
	f.found = false;
	f.lost_frames = frames;
	f.err_px = std::numeric_limits<double>::quiet_NaN();
	return f;
}
}  // namespace

TEST(StopRule, RunningWhenNothingEndsTheRun) { EXPECT_EQ(statusOf(pointRule(), running()), RunStatus::Running); }

TEST(StopRule, ConvergedBelowTheErrorOnceTheTargetRests)
{
	const experiment::StopRule r = pointRule();
	EXPECT_EQ(statusOf(r, converging()), RunStatus::Converged);
	FrameFacts f = converging();
	f.err_px = 1.0;	 // strictly below
	EXPECT_EQ(statusOf(r, f), RunStatus::Running);
	f = converging();
	f.t = 1.96;	 // the target still moves
	EXPECT_EQ(statusOf(r, f), RunStatus::Running);
	f.t = 2.0;
	EXPECT_EQ(statusOf(r, f), RunStatus::Converged);
	experiment::StopRule moving = r;
	moving.target_rest_s = std::numeric_limits<double>::infinity();
	f.t = 1e9;
	EXPECT_EQ(statusOf(moving, f), RunStatus::Running);
}

TEST(StopRule, ConvergedNeedsTheTarget)
{
	// A lost frame never converges, whatever error it carries.
	FrameFacts f = converging();
	f.found = false;
	f.lost_frames = 1;
	EXPECT_EQ(statusOf(pointRule(), f), RunStatus::Running);
}

TEST(StopRule, ALineAlsoNeedsTheThetaError)
{
	experiment::StopRule r = pointRule();
	FrameFacts f = converging();
	// A point ignores theta (NaN for a point).
	EXPECT_EQ(statusOf(r, f), RunStatus::Converged);
	r.line = true;
	r.error_theta_rad = 0.01;
	EXPECT_EQ(statusOf(r, f), RunStatus::Running);
	f.err_theta_rad = 0.01;
	EXPECT_EQ(statusOf(r, f), RunStatus::Running);
	f.err_theta_rad = 0.005;
	EXPECT_EQ(statusOf(r, f), RunStatus::Converged);
	f.err_px = 2.0;
	EXPECT_EQ(statusOf(r, f), RunStatus::Running);
}

TEST(StopRule, ATaskThatGivesAThetaErrorNeedsItToo)
{
	// A task of the caller's (LoopParts::task) under a point's rule.
	experiment::StopRule r = pointRule();
	r.error_theta_rad = 0.01;
	FrameFacts f = converging();
	f.err_theta_rad = 0.02;
	EXPECT_EQ(statusOf(r, f), RunStatus::Running);
	f.err_theta_rad = 0.005;
	EXPECT_EQ(statusOf(r, f), RunStatus::Converged);
}

TEST(StopRule, TargetLostAfterMoreThanLostFramesMax)
{
	const experiment::StopRule r = pointRule();
	EXPECT_EQ(statusOf(r, lost(1)), RunStatus::Running);
	EXPECT_EQ(statusOf(r, lost(5)), RunStatus::Running);
	EXPECT_EQ(statusOf(r, lost(6)), RunStatus::TargetLost);
	experiment::StopRule strict = r;
	strict.lost_frames_max = 0;
	EXPECT_EQ(statusOf(strict, lost(1)), RunStatus::TargetLost);
}

TEST(StopRule, InterruptedOnRequest)
{
	FrameFacts f = running();
	f.stop_requested = true;
	EXPECT_EQ(statusOf(pointRule(), f), RunStatus::Interrupted);
	f = lost(2);
	f.stop_requested = true;
	EXPECT_EQ(statusOf(pointRule(), f), RunStatus::Interrupted);
}

TEST(StopRule, MaxFramesOnTheLastFrameAllowed)
{
	const experiment::StopRule r = pointRule();
	FrameFacts f = running();
	f.k = 98;
	EXPECT_EQ(statusOf(r, f), RunStatus::Running);
	f.k = 99;  // the 100th frame
	EXPECT_EQ(statusOf(r, f), RunStatus::MaxFrames);
	f = lost(1);
	f.k = 99;
	EXPECT_EQ(statusOf(r, f), RunStatus::MaxFrames);
}

TEST(StopRule, JointLimitWhenHaltedWhateverElse)
{
	const experiment::StopRule r = pointRule();
	for (FrameFacts f : {running(), converging(), lost(1), lost(6)})
	{
		f.halted = true;
		f.stop_requested = true;
		f.k = 99;
		EXPECT_EQ(statusOf(r, f), RunStatus::JointLimit);
	}
}

TEST(StopRule, ConvergedAndTargetLostComeBeforeInterruptedAndMaxFrames)
{
	const experiment::StopRule r = pointRule();
	for (FrameFacts f : {converging(), lost(6)})
	{
		const RunStatus alone = statusOf(r, f);
		f.stop_requested = true;
		EXPECT_EQ(statusOf(r, f), alone);
		f.k = 99;
		EXPECT_EQ(statusOf(r, f), alone);
		f.stop_requested = false;
		EXPECT_EQ(statusOf(r, f), alone);
	}
	FrameFacts f = running();
	f.stop_requested = true;
	f.k = 99;
	EXPECT_EQ(statusOf(r, f), RunStatus::Interrupted);
}

/// Ctrl-C reaches a campaign and its runs at once, and the campaign then
/// forwards SIGTERM: the run must see one stop (ended after its frame), not
/// two (cut at once). A signal later than SignalStop::kSameStop is a
/// second stop.
TEST(SignalStop, ASignalSoonAfterTheFirstIsTheSameStop)
{
	using namespace std::chrono_literals;
	experiment::SignalStop stop;
	EXPECT_EQ(stop.signals(), 0);
	std::raise(SIGINT);
	std::raise(SIGTERM);  // the forwarded one, at once
	EXPECT_TRUE(stop.requested());
	EXPECT_EQ(stop.signals(), 1);
	std::this_thread::sleep_for(experiment::SignalStop::kSameStop + 50ms);
	std::raise(SIGTERM);
	EXPECT_EQ(stop.signals(), 2);
}

/// A run that has answered the stop (its loop ended) writes its files
/// however long they take: the grace no longer cuts it (before, a run
/// stopped by ESC whose .3Dscene took over 0.5 s was cut, its summary the
/// deadline's); a second signal still does. In a child process, since the
/// cut is _exit.
TEST(StopDeadline, AnAnsweredStopIsNotCutButASecondSignalIs)
{
	using namespace std::chrono_literals;
	const auto child = [](bool second_signal) {
		const pid_t pid = fork();
		if (pid == 0)
		{
			experiment::SignalStop stop;
			experiment::StopDeadline deadline(
				stop, [] {}, 3, 100ms);
			stop.request();
			deadline.answered();
			std::this_thread::sleep_for(300ms);	 // three graces of writing files
			if (second_signal)
			{
				std::raise(SIGTERM);
				std::this_thread::sleep_for(experiment::SignalStop::kSameStop + 50ms);
				std::raise(SIGTERM);
				std::this_thread::sleep_for(2s);
			}
			_exit(7);
		}
		int status = 0;
		waitpid(pid, &status, 0);
		return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
	};
	EXPECT_EQ(child(false), 7) << "an answered stop was cut";
	EXPECT_EQ(child(true), 3) << "a second signal did not cut";
}
