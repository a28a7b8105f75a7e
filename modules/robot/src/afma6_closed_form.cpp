#include "tfservo/robot/afma6_closed_form.h"

namespace tfservo::robot::afma6
{
Eigen::Isometry3d fMe(const GantryGeometry& g, const Vector6d& q)
{
	const double c4 = std::cos(q[3]), s4 = std::sin(q[3]);
	const double c5 = std::cos(q[4]), s5 = std::sin(q[4]);
	const double wrist = q[5] - g.coupling_56 * q[4];
	const double c6 = std::cos(wrist), s6 = std::sin(wrist);
	const double L = g.wrist_offset_m;

	Eigen::Isometry3d m = Eigen::Isometry3d::Identity();
	m.linear() << s4 * s5 * c6 + c4 * s6, -s4 * s5 * s6 + c4 * c6, -s4 * c5, -c4 * s5 * c6 + s4 * s6,
		c4 * s5 * s6 + s4 * c6, c4 * c5,  //
		c5 * c6, -c5 * s6, s5;
	m.translation() << q[0] + L * c4, q[1] + L * s4, q[2];
	return m;
}

Eigen::Isometry3d fMc(const GantryGeometry& g, const Vector6d& q) { return fMe(g, q) * g.eMc; }

Matrix6d cameraJacobian(const GantryGeometry& g, const Vector6d& q, Eigen::Isometry3d* f_M_c_out)
{
	// Base-frame twist of the end effector, derived from the chain: q1..q3
	// translate the carriage; q4 turns about the vertical z; q5 about the
	// horizontal a5 = (c4, s4, 0); the wrist about the tool axis z_e at rate
	// qdot6 - gamma qdot5. The end-effector origin sits at L a5 from the
	// q4 axis, so only q4 moves it besides the slides.
	const double c4 = std::cos(q[3]), s4 = std::sin(q[3]);
	const double c5 = std::cos(q[4]), s5 = std::sin(q[4]);
	const double L = g.wrist_offset_m;
	const Eigen::Vector3d z(0, 0, 1);
	const Eigen::Vector3d a5(c4, s4, 0);
	const Eigen::Vector3d z_e(-s4 * c5, c4 * c5, s5);

	Eigen::Matrix<double, 3, 6> v_e = Eigen::Matrix<double, 3, 6>::Zero();
	v_e.leftCols<3>().setIdentity();
	v_e.col(3) = L * Eigen::Vector3d(-s4, c4, 0);

	Eigen::Matrix<double, 3, 6> w = Eigen::Matrix<double, 3, 6>::Zero();
	w.col(3) = z;
	w.col(4) = a5 - g.coupling_56 * z_e;
	w.col(5) = z_e;

	// Move the linear velocity to the camera origin, then express both in the
	// camera frame.
	const Eigen::Isometry3d f_M_e = fMe(g, q);
	const Eigen::Isometry3d f_M_c = f_M_e * g.eMc;
	const Eigen::Vector3d e_to_c = f_M_c.translation() - f_M_e.translation();
	if (f_M_c_out) *f_M_c_out = f_M_c;
	const Eigen::Matrix3d cRf = f_M_c.linear().transpose();

	Matrix6d J;
	for (int j = 0; j < J.cols(); ++j)
	{
		const Eigen::Vector3d wj = w.col(j);
		J.block<3, 1>(0, j) = cRf * (v_e.col(j) + wj.cross(e_to_c));
		J.block<3, 1>(3, j) = cRf * wj;
	}
	return J;
}

}  // namespace tfservo::robot::afma6
