#include "tfservo/robot/chain_gradients.h"

#include <Eigen/Geometry>
#include <Eigen/LU>
#include <Eigen/SVD>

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
	for (int i = 0; i < J.cols(); ++i)
		for (int j = i + 1; j < J.cols(); ++j)
		{
			Matrix6d M = J;
			M.col(j) = twistBracket(J.col(i), J.col(j));
			grad[i] += M.determinant();
		}
	return grad;
}

Manipulability chainManipulability(const ArmJacobian& J)
{
	const int n = static_cast<int>(J.cols());
	// Full V: at a singularity the right singular vector of sigma_6 = 0 is
	// still needed, and a thin V of a rank-deficient J has it anyway, but a
	// full one costs nothing more at 7 columns.
	const Eigen::JacobiSVD<ArmJacobian> svd(J, Eigen::ComputeFullU | Eigen::ComputeFullV);
	const Vector6d sigma = svd.singularValues();
	Manipulability m;
	m.w = sigma.prod();
	// M = sum_k (prod_{j != k} sigma_j) u_k v_k^T, products taken directly
	// (no division by a sigma that may be 0); then dw/dq_i = sum_{j > i}
	// M_j . [xi_i, xi_j], column j of dJ/dq_i being that bracket.
	Vector6d cofactor;
	for (int k = 0; k < 6; ++k)
	{
		cofactor[k] = 1;
		for (int j = 0; j < 6; ++j)
			if (j != k) cofactor[k] *= sigma[j];
	}
	const ArmJacobian M = svd.matrixU() * cofactor.asDiagonal() * svd.matrixV().leftCols(6).transpose();
	m.dw_dq = ArmVector::Zero(n);
	for (int i = 0; i < n; ++i)
		for (int j = i + 1; j < n; ++j) m.dw_dq[i] += M.col(j).dot(twistBracket(J.col(i), J.col(j)));
	return m;
}

}  // namespace tfservo::robot
