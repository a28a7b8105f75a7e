#pragma once
/// Derivatives of a serial chain's Jacobian measures from the chain's own
/// twists: d(xi_j)/dq_i = [xi_i, xi_j] (the Lie bracket) for i < j, 0
/// otherwise, so that no finite difference and no second model is needed.
/// Eigen only; shared by the gantry and the URDF arms.

#include <tfservo/core/joints.h>

namespace tfservo::robot
{
/// The joint-space types of the arms the controller drives (6 or 7 joints):
/// runtime sized, never on the heap.
using ArmVector = JointVectorX;
using ArmJacobian = Eigen::Matrix<double, 6, Eigen::Dynamic, 0, 6, kMaxJoints>;

/// The Lie bracket [a, b] of two twists (v, omega), v first:
/// (omega_a x v_b - omega_b x v_a, omega_a x omega_b).
Vector6d twistBracket(const Vector6d& a, const Vector6d& b);

/// d(det J)/dQ_i of a serial chain's 6x6 Jacobian J whose column j is the
/// twist (v, omega) of joint j per unit rate Q_j, all in one frame (any
/// frame: the value does not depend on it), joint j carried by joints 1 to
/// j - 1 only: sum over j > i of det(J with column j replaced by the Lie
/// bracket [J_i, J_j]). Multilinear in the columns, so valid at det J = 0.
Vector6d chainDeterminantGradient(const Matrix6d& J);

/// Yoshikawa's manipulability w = sqrt(det(J J^T)) of a 6 x N chain
/// Jacobian (N = 6 or 7, columns as for chainDeterminantGradient) and its
/// gradient dw/dq.
struct Manipulability
{
	double w = 0;
	ArmVector dw_dq;
};

/// w = prod_k sigma_k and dw/dq_i = sum_k (prod_{j != k} sigma_j) u_k^T
/// (dJ/dq_i) v_k over the SVD J = U Sigma V^T, dJ/dq_i from the Lie
/// brackets. Where J has full rank it is the gradient of w (any SVD basis
/// gives the same sum). Where one sigma is 0, w (>= 0) has a kink and no
/// gradient: the sum is then the one-sided slope of w along the singular
/// pair (u_6, v_6) the SVD picked, a finite vector along which w grows
/// (w(q + h g) = h |g|^2 + O(h^2) for N = 6, at least that for N = 7); it
/// is 0 where two sigmas are 0. Frame-free as det J is: J and Ad J give the
/// same w and the same sum (det Ad = 1). Allocation-free.
Manipulability chainManipulability(const ArmJacobian& J);

}  // namespace tfservo::robot
