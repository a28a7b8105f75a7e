/// One writer per output folder (OutputLock): a second lock of the same
/// process is refused, and neither its refusal nor a forked child's copy
/// of the first lock's file moves the first lock. The other process is a
/// child forked here, which takes its own lock as tfservo-run would.

#include <tfservo/config/ConfigError.h>
#include <tfservo/experiment/OutputFolder.h>
#include <tfservo/test/scratch.h>

#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <optional>
#include <string>

using namespace tfservo;

namespace
{
/// What a forked child, taking its own lock on `dir`, gets: 0 refused, 1
/// taken, 2 anything else.
int lockInAChild(const std::string& dir)
{
	const pid_t child = fork();
	if (child == 0)
	{
		try
		{
			const experiment::OutputLock lock(dir, "--out");
			_exit(1);
		}
		catch (const config::ConfigError&)
		{
			_exit(0);
		}
		catch (...)
		{
			_exit(2);
		}
	}
	int status = 0;
	waitpid(child, &status, 0);
	return WIFEXITED(status) ? WEXITSTATUS(status) : 2;
}

constexpr int kRefused = 0, kTaken = 1;
}  // namespace

TEST(OutputLock, ASecondLockOfTheSameProcessIsRefusedAndTheFirstKeepsItsLock)
{
	// Before (a POSIX record lock, the process's): the second lock was
	// granted, and its release dropped the first one's, so that another
	// process was then let in.
	const std::string dir = test::scratch("lock_in_process").string();
	std::optional<experiment::OutputLock> first;
	first.emplace(dir, "--out");
	try
	{
		const experiment::OutputLock second(dir, "--out");
		ADD_FAILURE() << "a second lock of the same process was granted";
	}
	catch (const config::ConfigError& e)
	{
		EXPECT_NE(std::string(e.what()).find("process " + std::to_string(getpid()) + " holds"), std::string::npos)
			<< e.what();
	}
	EXPECT_EQ(lockInAChild(dir), kRefused) << "the refused second lock released the first";
	first.reset();
	EXPECT_EQ(lockInAChild(dir), kTaken) << "the folder stays locked after its writer";
}

TEST(OutputLock, AForkedChildHoldsNoLockOfItsParent)
{
	// A child forked while the lock is held (a campaign's run) does not keep
	// it once the parent lets it go, even while the child lives on.
	const std::string dir = test::scratch("lock_forked").string();
	std::optional<experiment::OutputLock> lock;
	lock.emplace(dir, "--out");
	int ready[2], started[2];
	ASSERT_EQ(pipe(ready), 0);
	ASSERT_EQ(pipe(started), 0);
	const pid_t child = fork();
	if (child == 0)
	{
		::close(ready[1]);
		::close(started[0]);
		// fork() has returned here, so its child handler has closed the lock.
		const char up = 1;
		if (write(started[1], &up, 1) != 1) _exit(1);
		char byte = 0;
		_exit(read(ready[0], &byte, 1) == 1 ? 0 : 1);  // lives until the parent writes
	}
	::close(ready[0]);
	::close(started[1]);
	// The parent lets go only once the child runs: before, its copy of the
	// descriptor can still be open, which is the race this test is not about.
	char up = 0;
	ASSERT_EQ(read(started[0], &up, 1), 1);
	::close(started[0]);
	lock.reset();
	EXPECT_EQ(lockInAChild(dir), kTaken) << "the living child kept its parent's lock";
	std::optional<experiment::OutputLock> again;
	EXPECT_NO_THROW(again.emplace(dir, "--out"));
	ASSERT_EQ(write(ready[1], "x", 1), 1);
	::close(ready[1]);
	int status = 0;
	waitpid(child, &status, 0);
	EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0);
}
