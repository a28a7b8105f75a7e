#pragma once
/// Between Simbody's and Eigen's frames, and the twist of a one-axis
/// mobilizer read from its realized frames: what the gantry and the URDF
/// arms share. Private: a file that includes it is compiled without NDEBUG
/// (see CMakeLists.txt).

#include <tfservo/core/joints.h>

#include <Eigen/Geometry>
#include <Simbody.h>

namespace tfservo::robot
{
inline Eigen::Matrix3d toEigen(const SimTK::Rotation& R)
{
	Eigen::Matrix3d m;
	for (int r = 0; r < 3; ++r)
		for (int c = 0; c < 3; ++c) m(r, c) = R[r][c];
	return m;
}

inline Eigen::Isometry3d toEigen(const SimTK::Transform& X)
{
	Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
	T.linear() = toEigen(X.R());
	T.translation() << X.p()[0], X.p()[1], X.p()[2];
	return T;
}

inline SimTK::Vec3 toSimTK(const Eigen::Vector3d& v) { return {v.x(), v.y(), v.z()}; }

inline SimTK::Transform toSimTK(const Eigen::Isometry3d& T)
{
	const auto& L = T.linear();
	const SimTK::Mat33 R(L(0, 0), L(0, 1), L(0, 2), L(1, 0), L(1, 1), L(1, 2), L(2, 0), L(2, 1), L(2, 2));
	// Taken as it is, not re-orthonormalized: the same bits as the URDF's frame.
	return SimTK::Transform(SimTK::Rotation(R, true), toSimTK(Eigen::Vector3d(T.translation())));
}

/// The twist (v, omega) of the point at `camera_origin` per unit rate of a
/// Slider (moves along its mobilizer frame M's x) or a Pin (turns about M's
/// z through M's origin), in the frame whose rotation from the base is cRf:
/// what SimbodyMatterSubsystem::calcFrameJacobian computes, without its
/// heap allocations.
inline Vector6d mobilizerTwist(
	const SimTK::MobilizedBody& mobod, const SimTK::State& state, bool prismatic, const Eigen::Vector3d& camera_origin,
	const Eigen::Matrix3d& cRf)
{
	const SimTK::Transform X_GM = mobod.getBodyTransform(state) * mobod.getOutboardFrame(state);
	Eigen::Vector3d v, w;
	if (prismatic)
	{
		const SimTK::UnitVec3& x = X_GM.x();
		v << x[0], x[1], x[2];
		w.setZero();
	}
	else
	{
		const SimTK::UnitVec3& z = X_GM.z();
		w << z[0], z[1], z[2];
		const Eigen::Vector3d origin(X_GM.p()[0], X_GM.p()[1], X_GM.p()[2]);
		v = w.cross(camera_origin - origin);
	}
	Vector6d twist;
	twist.head<3>() = cRf * v;
	twist.tail<3>() = cRf * w;
	return twist;
}

}  // namespace tfservo::robot
