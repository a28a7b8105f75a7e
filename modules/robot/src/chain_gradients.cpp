#include "tfservo/robot/chain_gradients.h"

#include <Eigen/Geometry>
#include <Eigen/LU>

namespace tfservo::robot
{
Vector6d twistBracket(const Vector6d& a, const Vector6d& b)
{
	const Eigen::Vector3d v_a = a.head<3>(), w_a = a.tail<3>();
	const Eigen::Vector3d v_b = b.head<3>(), w_b = b.tail<3>();
	Vector6d c;
	c.head<3>() = w_a.cross(v_b) - w_b.cross(v_a);
	c.tail<3>() = w_a.cross(w_b);
	return c;
}

Vector6d chainDeterminantGradient(const Matrix6d& J)
{
	// Joint j's twist xi_j, in the base frame, depends on the joints before
	// it only, and d(xi_j)/dQ_i = [xi_i, xi_j] for i < j: moving joint i
	// carries xi_j along the rigid motion exp(xi_i dQ_i), whose derivative
	// is ad(xi_i). So d(det J)/dQ_i, det being linear in each column, is the
	// sum over j > i of det(J with column j -> [xi_i, xi_j]). In another
	// frame the columns are Ad xi_j with det Ad = 1 and Ad [a, b] =
	// [Ad a, Ad b], so the same sum over that frame's columns gives it too.
	Vector6d grad = Vector6d::Zero();
	for (int i = 0; i < kJoints; ++i)
		for (int j = i + 1; j < kJoints; ++j)
		{
			Matrix6d M = J;
			M.col(j) = twistBracket(J.col(i), J.col(j));
			grad[i] += M.determinant();
		}
	return grad;
}

}  // namespace tfservo::robot
