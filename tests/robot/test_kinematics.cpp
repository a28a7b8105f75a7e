/// The Simbody gantry is the Afma6: its kinematic snapshot (forward
/// kinematics, camera Jacobian, det J, d(det J)/dq) equals the closed form of
/// docs/paper-corrections.md, the Jacobian is the derivative of the forward kinematics,
/// the determinant gradient is the derivative of the model's determinant
/// (for other geometries too), and the chain formula behind it holds on any
/// serial chain.

#include <tfservo/robot/Gantry.h>
#include <tfservo/robot/afma6_closed_form.h>
#include <tfservo/test/random_joints.h>

#include <gtest/gtest.h>

using namespace tfservo;

namespace
{
constexpr int kSamples = 1000;

/// Camera twist (v, omega) in the camera frame for a motion from pose a to
/// nearby pose b over unit time: v = cRf (tb - ta), [omega]x = cRf dR.
Eigen::Matrix<double, 6, 1> twistColumn(
	const Eigen::Isometry3d& plus, const Eigen::Isometry3d& minus, const Eigen::Isometry3d& at, double h)
{
	const Eigen::Matrix3d cRf = at.linear().transpose();
	const Eigen::Vector3d v = cRf * (plus.translation() - minus.translation()) / (2 * h);
	const Eigen::Matrix3d W = cRf * (plus.linear() - minus.linear()) / (2 * h);
	Eigen::Matrix<double, 6, 1> t;
	t << v, 0.5 * (W(2, 1) - W(1, 2)), 0.5 * (W(0, 2) - W(2, 0)), 0.5 * (W(1, 0) - W(0, 1));
	return t;
}

template <class Pose>
Matrix6d finiteDifferenceJacobian(const Pose& pose, const Vector6d& q, double h)
{
	Matrix6d J;
	const Eigen::Isometry3d at = pose(q);
	for (int j = 0; j < robot::kGantryJoints; ++j)
	{
		Vector6d qp = q, qm = q;
		qp[j] += h;
		qm[j] -= h;
		J.col(j) = twistColumn(pose(qp), pose(qm), at, h);
	}
	return J;
}

/// Another gantry of the same family: a longer wrist offset, a strong 5-6
/// coupling, another camera mount.
robot::GantryOptions otherGeometry()
{
	robot::GantryOptions o;
	o.wrist_offset_m = 0.21;
	o.coupling_56 = -0.35;
	o.camera_mount_rxyz_rad = {0.4, -1.1, 2.3};
	o.camera_mount_t_m = {-0.05, 0.12, 0.31};
	return o;
}

/// Every third sample on the wrist singularity, q5 = +90 or -90 deg exactly.
Vector6d sampleJoints(const robot::JointLimits& limits, std::mt19937& rng, int k)
{
	Vector6d q = test::randomJoints(limits, rng);
	if (k % 3 == 1) q[4] = M_PI / 2;
	if (k % 3 == 2) q[4] = -M_PI / 2;
	return q;
}

void expectSnapshotEqualsClosedForm(robot::GantryOptions options)
{
	// q5 over a whole turn, so that both singularities are reachable.
	options.limits.q_min[4] = -M_PI;
	options.limits.q_max[4] = M_PI;
	robot::Gantry gantry(options);
	const robot::GantryGeometry& g = gantry.geometry();
	std::mt19937 rng(1);
	double pose_err = 0, jac_err = 0, det_err = 0, grad_err = 0, accessor_err = 0;
	for (int k = 0; k < kSamples; ++k)
	{
		const Vector6d q = sampleJoints(options.limits, rng, k);
		gantry.setJointPositions(q);
		const robot::KinematicSnapshot kin = gantry.kinematics();
		pose_err = std::max(pose_err, (kin.fMc.matrix() - robot::afma6::fMc(g, q).matrix()).cwiseAbs().maxCoeff());
		jac_err = std::max(jac_err, (kin.J - robot::afma6::cameraJacobian(g, q)).cwiseAbs().maxCoeff());
		det_err = std::max(det_err, std::abs(kin.det_J - std::cos(q[4])));
		grad_err =
			std::max(grad_err, (kin.ddet_dq - robot::afma6::jacobianDeterminantGradient(q)).cwiseAbs().maxCoeff());
		// The single-purpose accessors too.
		accessor_err = std::max(
			accessor_err, (gantry.cameraPose().matrix() - robot::afma6::fMc(g, q).matrix()).cwiseAbs().maxCoeff());
		accessor_err = std::max(
			accessor_err, (gantry.cameraJacobian() - robot::afma6::cameraJacobian(g, q)).cwiseAbs().maxCoeff());
		// Without the gradient: the same pose, J and det J, bit for bit.
		const robot::KinematicSnapshot lean = gantry.kinematics(false);
		EXPECT_EQ(lean.fMc.matrix(), kin.fMc.matrix());
		EXPECT_EQ(lean.J, kin.J);
		EXPECT_EQ(lean.det_J, kin.det_J);
		EXPECT_EQ(lean.ddet_dq, Vector6d::Zero());
	}
	EXPECT_LE(pose_err, 1e-9);
	EXPECT_LE(jac_err, 1e-9);
	EXPECT_LE(det_err, 1e-9);
	EXPECT_LE(grad_err, 1e-9);
	EXPECT_LE(accessor_err, 1e-9);
}

/// Central differences of the model's det J (through setJointPositions)
/// against the snapshot's gradient, at random q and on the singularity.
void expectGradientIsTheDerivativeOfTheDeterminant(const robot::GantryOptions& options)
{
	robot::Gantry gantry(options);
	robot::JointLimits inner = options.limits;
	const double h = 1e-6;
	inner.q_min.array() += 2 * h;
	inner.q_max.array() -= 2 * h;
	std::mt19937 rng(4);
	double err = 0;
	for (int k = 0; k < 200; ++k)
	{
		Vector6d q = test::randomJoints(inner, rng);
		if (k % 3 == 1) q[4] = M_PI / 2;  // det J = 0 (q5 max is 141 deg)
		gantry.setJointPositions(q);
		const Vector6d grad = gantry.kinematics().ddet_dq;
		for (int i = 0; i < robot::kGantryJoints; ++i)
		{
			Vector6d qp = q, qm = q;
			qp[i] += h;
			qm[i] -= h;
			gantry.setJointPositions(qp);
			const double det_plus = gantry.kinematics().det_J;
			gantry.setJointPositions(qm);
			const double det_minus = gantry.kinematics().det_J;
			err = std::max(err, std::abs((det_plus - det_minus) / (2 * h) - grad[i]));
		}
	}
	EXPECT_LE(err, 1e-6);
}

/// exp(theta xi) for a unit-axis revolute twist (v, w) = (p x w, w), a
/// rotation about the line through p, or a prismatic one (v, 0).
Eigen::Isometry3d screwMotion(const Vector6d& xi, double theta)
{
	const Eigen::Vector3d v = xi.head<3>(), w = xi.tail<3>();
	Eigen::Isometry3d g = Eigen::Isometry3d::Identity();
	if (w.isZero())
	{
		g.translation() = theta * v;
		return g;
	}
	const Eigen::Vector3d p = w.cross(v);  // the point of the axis nearest 0
	g.linear() = Eigen::AngleAxisd(theta, w).toRotationMatrix();
	g.translation() = p - g.linear() * p;
	return g;
}

/// Ad_g: the twist (v, w) seen after the rigid motion g.
Vector6d adjoint(const Eigen::Isometry3d& g, const Vector6d& xi)
{
	const Eigen::Vector3d w = g.linear() * xi.tail<3>();
	Vector6d r;
	r << g.linear() * xi.head<3>() + g.translation().cross(w), w;
	return r;
}

/// The spatial Jacobian of the product of exponentials exp(xi_1 q_1) ...
/// exp(xi_6 q_6): column j is Ad of the motion of joints 1..j-1 on xi_j.
Matrix6d chainJacobian(const Matrix6d& xi0, const Vector6d& q)
{
	Matrix6d J;
	Eigen::Isometry3d g = Eigen::Isometry3d::Identity();
	for (int j = 0; j < robot::kGantryJoints; ++j)
	{
		J.col(j) = adjoint(g, xi0.col(j));
		g = g * screwMotion(xi0.col(j), q[j]);
	}
	return J;
}

/// Central differences of det of chainJacobian, per joint.
Vector6d chainDeterminantDifferences(const Matrix6d& xi0, const Vector6d& q, double h)
{
	Vector6d fd;
	for (int i = 0; i < robot::kGantryJoints; ++i)
	{
		Vector6d qp = q, qm = q;
		qp[i] += h;
		qm[i] -= h;
		fd[i] = (chainJacobian(xi0, qp).determinant() - chainJacobian(xi0, qm).determinant()) / (2 * h);
	}
	return fd;
}

Vector6d randomTwist(std::mt19937& rng, bool prismatic)
{
	std::normal_distribution<double> n(0.0, 1.0);
	const Eigen::Vector3d a = Eigen::Vector3d(n(rng), n(rng), n(rng)).normalized();
	Vector6d xi;
	if (prismatic)
		xi << a, Eigen::Vector3d::Zero();
	else
		xi << Eigen::Vector3d(n(rng), n(rng), n(rng)).cross(a), a;
	return xi;
}
}  // namespace

TEST(Kinematics, SnapshotEqualsClosedForm) { expectSnapshotEqualsClosedForm(robot::GantryOptions{}); }

TEST(Kinematics, SnapshotEqualsClosedFormForAnotherGeometry) { expectSnapshotEqualsClosedForm(otherGeometry()); }

TEST(Kinematics, ClosedFormEndEffectorIsThePublishedAfma6Model)
{
	// The published model (docs/paper-corrections.md), entry by entry, at one generic q.
	const robot::GantryGeometry g;
	Vector6d q;
	q << 0.1, -0.2, 0.3, 0.7, 0.4, -0.9;
	const double c4 = std::cos(q[3]), s4 = std::sin(q[3]);
	const double c5 = std::cos(q[4]), s5 = std::sin(q[4]);
	const double c6 = std::cos(q[5] - g.coupling_56 * q[4]);
	const double s6 = std::sin(q[5] - g.coupling_56 * q[4]);
	Eigen::Matrix3d R;
	R << s4 * s5 * c6 + c4 * s6, -s4 * s5 * s6 + c4 * c6, -s4 * c5, -c4 * s5 * c6 + s4 * s6, c4 * s5 * s6 + s4 * c6,
		c4 * c5, c5 * c6, -c5 * s6, s5;
	const Eigen::Vector3d t(q[0] + g.wrist_offset_m * c4, q[1] + g.wrist_offset_m * s4, q[2]);
	const Eigen::Isometry3d fMe = robot::afma6::fMe(g, q);
	EXPECT_LE((fMe.linear() - R).cwiseAbs().maxCoeff(), 1e-15);
	EXPECT_LE((fMe.translation() - t).cwiseAbs().maxCoeff(), 1e-15);
}

TEST(Kinematics, JacobianIsTheDerivativeOfTheForwardKinematics)
{
	const robot::GantryOptions options;
	robot::Gantry gantry(options);
	const robot::GantryGeometry& g = gantry.geometry();
	auto simbody_pose = [&](const Vector6d& q) {
		gantry.setJointPositions(q);
		return gantry.kinematics().fMc;
	};
	auto closed_form_pose = [&](const Vector6d& q) { return robot::afma6::fMc(g, q); };
	// Stay h inside the limits so that every probe is a valid position.
	robot::JointLimits inner = options.limits;
	const double h = 1e-6;
	inner.q_min.array() += 2 * h;
	inner.q_max.array() -= 2 * h;
	std::mt19937 rng(2);
	double simbody_err = 0, closed_form_err = 0;
	for (int k = 0; k < kSamples; ++k)
	{
		const Vector6d q = test::randomJoints(inner, rng);
		const Matrix6d fd_simbody = finiteDifferenceJacobian(simbody_pose, q, h);
		gantry.setJointPositions(q);
		simbody_err = std::max(simbody_err, (gantry.kinematics().J - fd_simbody).cwiseAbs().maxCoeff());
		const Matrix6d fd_closed = finiteDifferenceJacobian(closed_form_pose, q, h);
		closed_form_err =
			std::max(closed_form_err, (robot::afma6::cameraJacobian(g, q) - fd_closed).cwiseAbs().maxCoeff());
	}
	EXPECT_LE(simbody_err, 1e-6);
	EXPECT_LE(closed_form_err, 1e-6);
}

TEST(Kinematics, DeterminantGradientIsTheDerivativeOfTheModelsDeterminant)
{
	expectGradientIsTheDerivativeOfTheDeterminant(robot::GantryOptions{});
}

TEST(Kinematics, DeterminantGradientIsTheDerivativeForAnotherGeometry)
{
	expectGradientIsTheDerivativeOfTheDeterminant(otherGeometry());
}

TEST(Kinematics, ChainDeterminantGradientOnRandomSerialChains)
{
	// Chains unlike the Afma6 (random axes, one or two slides anywhere),
	// where det J is no closed form: the gradient against central
	// differences of det of the product-of-exponentials Jacobian, in the
	// base frame and after a random change of frame.
	std::mt19937 rng(5);
	std::uniform_real_distribution<double> angle(-M_PI, M_PI);
	const double h = 1e-6;
	double err = 0, frame_err = 0, scale = 0;
	for (int k = 0; k < 200; ++k)
	{
		Matrix6d xi0;
		for (int j = 0; j < robot::kGantryJoints; ++j)
			xi0.col(j) = randomTwist(rng, j == k % 6 || (k % 3 == 0 && j == (k + 2) % 6));
		Vector6d q;
		for (int j = 0; j < robot::kGantryJoints; ++j) q[j] = angle(rng);
		const Matrix6d J = chainJacobian(xi0, q);
		const Vector6d grad = robot::chainDeterminantGradient(J);
		const Vector6d fd = chainDeterminantDifferences(xi0, q, h);
		err = std::max(err, (fd - grad).cwiseAbs().maxCoeff());
		scale = std::max(scale, fd.cwiseAbs().maxCoeff());
		Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
		T.linear() = Eigen::AngleAxisd(angle(rng), randomTwist(rng, true).head<3>()).toRotationMatrix();
		T.translation() = randomTwist(rng, false).head<3>();
		Matrix6d J_T;
		for (int j = 0; j < robot::kGantryJoints; ++j) J_T.col(j) = adjoint(T, J.col(j));
		frame_err = std::max(frame_err, (robot::chainDeterminantGradient(J_T) - grad).cwiseAbs().maxCoeff());
	}
	EXPECT_GT(scale, 1.0);	// the gradients are not trivially small
	EXPECT_LE(err, 1e-6);
	EXPECT_LE(frame_err, 1e-9);
}

TEST(Kinematics, ChainDeterminantGradientAtASingularity)
{
	// Joint 6 on the axis of joint 4: with q5 = 0 the two columns coincide,
	// det J = 0, and q5 turns joint 6 away at a rate the central difference
	// sees.
	std::mt19937 rng(6);
	Matrix6d xi0;
	for (int j = 0; j < robot::kGantryJoints; ++j) xi0.col(j) = randomTwist(rng, j < 2);
	xi0.col(5) = xi0.col(3);
	Vector6d q;
	q << 0.3, -0.2, 0.7, -1.1, 0.0, 0.4;
	const double h = 1e-6;
	EXPECT_NEAR(chainJacobian(xi0, q).determinant(), 0.0, 1e-12);
	const Vector6d grad = robot::chainDeterminantGradient(chainJacobian(xi0, q));
	const Vector6d fd = chainDeterminantDifferences(xi0, q, h);
	for (int i = 0; i < robot::kGantryJoints; ++i) EXPECT_NEAR(grad[i], fd[i], 1e-6) << "joint " << i + 1;
	EXPECT_GT(std::abs(grad[4]), 1e-2);
}

TEST(Kinematics, WristSingularityAtQ5NinetyDegrees)
{
	robot::Gantry gantry(robot::GantryOptions{});
	Vector6d q = gantry.options().q_init;
	q[4] = M_PI / 2;
	gantry.setJointPositions(q);
	const robot::KinematicSnapshot kin = gantry.kinematics();
	EXPECT_NEAR(kin.det_J, 0.0, 1e-12);
	EXPECT_NEAR(kin.ddet_dq[4], -1.0, 1e-12);
	Eigen::JacobiSVD<Matrix6d> svd(kin.J);
	EXPECT_NEAR(svd.singularValues()[5], 0.0, 1e-12);
	EXPECT_GT(svd.singularValues()[4], 1e-3);  // one degree of freedom lost
}

TEST(Kinematics, ActivationThresholdsOfTable1)
{
	// Eq. (15) with rho = 0.1 on the Table 1 limits, in mm / deg.
	const robot::JointLimits limits = robot::GantryOptions{}.limits;
	const Vector6d max_display = robot::kGantryUnits.toDisplay(limits.activationMax(0.1));
	const Vector6d min_display = robot::kGantryUnits.toDisplay(limits.activationMin(0.1));
	const double exact_max[6] = {601, 501, 400.4, 128.7, 126.4, 72};
	const double exact_min[6] = {-591, -611, -396.4, -137.7, 9.6, -72};
	// The paper prints them as integers. All are rounded to the nearest but
	// q5 min, printed 9 for 9.6 (truncated): we keep the exact value.
	const int printed_max[6] = {601, 501, 400, 129, 126, 72};
	const int printed_min[6] = {-591, -611, -396, -138, 9, -72};
	for (int i = 0; i < robot::kGantryJoints; ++i)
	{
		SCOPED_TRACE("axis " + std::to_string(i + 1));
		EXPECT_NEAR(max_display[i], exact_max[i], 1e-9);
		EXPECT_NEAR(min_display[i], exact_min[i], 1e-9);
		EXPECT_EQ(std::lround(max_display[i]), printed_max[i]);
		if (i == 4)
			EXPECT_EQ(static_cast<int>(min_display[i]), printed_min[i]);
		else
			EXPECT_EQ(std::lround(min_display[i]), printed_min[i]);
	}
}
