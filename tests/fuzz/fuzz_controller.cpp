/// libFuzzer target over the controller's inputs: bytes -> a controller
/// problem (tests/control/hostile.h: every strategy, N = 6 and 7, NaN, Inf
/// and 1e+-300 among plausible values) -> construction and three steps. A
/// finding is a broken contract (non-finite or unbounded rates with status
/// ok, non-zero rates on a failure, an exception other than
/// std::invalid_argument at construction), a sanitizer report, or a step
/// that does not return (libFuzzer's -timeout).

#include <cstdio>
#include <cstdlib>

#include "hostile.h"

namespace
{
template <int N>
void check(tfservo::control::test::ByteSource& in)
{
	const auto violation = tfservo::control::test::contractViolation<N>(tfservo::control::test::hostileCase<N>(in), 3);
	if (!violation) return;
	std::fprintf(stderr, "fuzz_controller: N = %d: %s\n", N, violation->c_str());
	std::abort();
}
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
	tfservo::control::test::ByteSource in(data, size);
	if (in.byte() % 2)
		check<7>(in);
	else
		check<6>(in);
	return 0;
}
