#pragma once
/// A pose read back from an mrpt::opengl scene as an Eigen matrix, for the
/// tests of the views to compare with the models' frames.

#include <Eigen/Core>
#include <mrpt/math/CMatrixFixed.h>
#include <mrpt/poses/CPose3D.h>

namespace tfservo::test
{
inline Eigen::Matrix4d matrix(const mrpt::poses::CPose3D& p)
{
	Eigen::Matrix4d m;
	const auto h = p.getHomogeneousMatrixVal<mrpt::math::CMatrixDouble44>();
	for (int r = 0; r < 4; ++r)
		for (int c = 0; c < 4; ++c) m(r, c) = h(r, c);
	return m;
}
}  // namespace tfservo::test
