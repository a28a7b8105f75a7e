#pragma once
/// Faults on purpose, for the tests of the executors' crash handling. They
/// exist only in a build with the tests (TFSERVO_BUILD_TESTS defines
/// TFSERVO_TEST_HOOKS for the apps library); the Debian package, built
/// without tests, has none.

#include <cstdlib>
#include <sstream>
#include <string>

namespace tfservo::apps
{
/// With TFSERVO_TEST_CRASH_RUNS="name1 name2 ..." in the environment, the
/// process of a run of one of these names aborts (SIGABRT) as it starts.
inline void crashIfTestAsks([[maybe_unused]] const std::string& run_name)
{
#ifdef TFSERVO_TEST_HOOKS
	const char* names = std::getenv("TFSERVO_TEST_CRASH_RUNS");
	std::istringstream list(names ? names : "");
	for (std::string n; list >> n;)
		if (n == run_name) std::abort();
#endif
}

}  // namespace tfservo::apps
