#pragma once
/// Reproducible random joint positions of a URDF arm inside its limits (for
/// the tests that link tfservo::robot; random_joints.h needs core only).

#include <tfservo/robot/UrdfChain.h>
#include <tfservo/robot/chain_gradients.h>
#include <tfservo/test/random_joints.h>

#include <random>

namespace tfservo::test
{
inline robot::ArmVector randomJoints(const robot::UrdfChain& chain, std::mt19937& rng)
{
	robot::ArmVector lower(chain.jointCount()), upper(chain.jointCount());
	for (int i = 0; i < chain.jointCount(); ++i)
	{
		lower[i] = chain.joints[static_cast<std::size_t>(i)].lower;
		upper[i] = chain.joints[static_cast<std::size_t>(i)].upper;
	}
	return randomWithin(lower, upper, rng);
}
}  // namespace tfservo::test
