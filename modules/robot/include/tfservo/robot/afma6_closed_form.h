#pragma once
/// Closed-form Afma6 kinematics (docs/paper-corrections.md, "The robot"),
/// independent of Simbody:
/// the reference the Simbody model is tested against, and the allocation-free
/// path benchmarked beside it.

#include <tfservo/core/joints.h>
#include <tfservo/robot/GantryGeometry.h>

namespace tfservo::robot::afma6
{
/// Base -> end effector.
Eigen::Isometry3d fMe(const GantryGeometry& g, const Vector6d& q);

/// Base -> camera: fMe * eMc.
Eigen::Isometry3d fMc(const GantryGeometry& g, const Vector6d& q);

/// 6x6 camera Jacobian: camera twist (v, omega) expressed in the camera
/// frame, v first, per joint rate qdot. `f_M_c` (optional) receives fMc,
/// which the Jacobian computes on the way.
Matrix6d cameraJacobian(const GantryGeometry& g, const Vector6d& q, Eigen::Isometry3d* f_M_c = nullptr);

/// det of cameraJacobian: cos q5 (the wrist singularity is q5 = +-90 deg).
inline double jacobianDeterminant(const Vector6d& q) { return std::cos(q[4]); }

/// d(det J)/dq = (0, 0, 0, 0, -sin q5, 0), whatever L, gamma and the camera
/// mount: the slides give an identity block, the mount is a rigid motion of
/// determinant 1, and the wrist axes (z, a5 - gamma z_e, z_e) span a volume
/// of cos q5.
inline Vector6d jacobianDeterminantGradient(const Vector6d& q)
{
	Vector6d g = Vector6d::Zero();
	g[4] = -std::sin(q[4]);
	return g;
}

}  // namespace tfservo::robot::afma6
