#pragma once
/// Whether this test binary is built with AddressSanitizer (make
/// test-sanitize; GCC defines __SANITIZE_ADDRESS__): a wall-time bound
/// such as "a stop ends a slow frame within a second" is tested in the
/// Release build only, since frames there are tens of times slower.

namespace tfservo::test
{
#if defined(__SANITIZE_ADDRESS__)
constexpr bool kSanitized = true;
#else
constexpr bool kSanitized = false;
#endif
}  // namespace tfservo::test
