#pragma once
/// A run's random streams: one per perturbation, each seeded from the
/// run's seed and its own tag, so that turning one perturbation on leaves
/// the others' draws as they were.

#include <cstdint>
#include <random>

namespace tfservo
{
inline std::mt19937_64 seededStream(std::uint64_t seed, std::uint32_t tag)
{
	std::seed_seq sequence{static_cast<std::uint32_t>(seed), static_cast<std::uint32_t>(seed >> 32), tag};
	return std::mt19937_64(sequence);
}

}  // namespace tfservo
