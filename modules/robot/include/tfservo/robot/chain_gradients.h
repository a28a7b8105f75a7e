#pragma once
/// Derivatives of a serial chain's Jacobian measures from the chain's own
/// twists: d(xi_j)/dq_i = [xi_i, xi_j] (the Lie bracket) for i < j, 0
/// otherwise, so that no finite difference and no second model is needed.
/// Eigen only.

#include <tfservo/core/joints.h>

namespace tfservo::robot
{
/// The Lie bracket [a, b] of two twists (v, omega), v first:
/// (omega_a x v_b - omega_b x v_a, omega_a x omega_b).
Vector6d twistBracket(const Vector6d& a, const Vector6d& b);

/// d(det J)/dQ_i of a serial chain's 6x6 Jacobian J whose column j is the
/// twist (v, omega) of joint j per unit rate Q_j, all in one frame (any
/// frame: the value does not depend on it), joint j carried by joints 1 to
/// j - 1 only: sum over j > i of det(J with column j replaced by the Lie
/// bracket [J_i, J_j]). Multilinear in the columns, so valid at det J = 0.
Vector6d chainDeterminantGradient(const Matrix6d& J);

}  // namespace tfservo::robot
