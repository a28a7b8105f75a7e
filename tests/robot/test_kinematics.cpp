/// The Simbody gantry is the Afma6: forward kinematics and camera Jacobian
/// equal the closed form of PAPER-NOTES, the Jacobian is the derivative of
/// the forward kinematics, and det J = cos q5.

#include <gtest/gtest.h>
#include <tfservo/robot/Gantry.h>
#include <tfservo/robot/afma6_closed_form.h>

#include "random_joints.h"

using namespace tfservo;

namespace
{
constexpr int kSamples = 1000;

/// Camera twist (v, omega) in the camera frame for a motion from pose a to
/// nearby pose b over unit time: v = cRf (tb - ta), [omega]x = cRf dR.
Eigen::Matrix<double, 6, 1> twistColumn(
	const Eigen::Isometry3d& plus, const Eigen::Isometry3d& minus,
	const Eigen::Isometry3d& at, double h)
{
	const Eigen::Matrix3d cRf = at.linear().transpose();
	const Eigen::Vector3d v =
		cRf * (plus.translation() - minus.translation()) / (2 * h);
	const Eigen::Matrix3d W = cRf * (plus.linear() - minus.linear()) / (2 * h);
	Eigen::Matrix<double, 6, 1> t;
	t << v, 0.5 * (W(2, 1) - W(1, 2)), 0.5 * (W(0, 2) - W(2, 0)),
		0.5 * (W(1, 0) - W(0, 1));
	return t;
}

template <class Pose>
Matrix6d finiteDifferenceJacobian(const Pose& pose, const Vector6d& q, double h)
{
	Matrix6d J;
	const Eigen::Isometry3d at = pose(q);
	for (int j = 0; j < kJoints; ++j)
	{
		Vector6d qp = q, qm = q;
		qp[j] += h;
		qm[j] -= h;
		J.col(j) = twistColumn(pose(qp), pose(qm), at, h);
	}
	return J;
}
}  // namespace

TEST(Kinematics, SimbodyPoseAndJacobianEqualClosedForm)
{
	const robot::GantryOptions options;
	robot::Gantry gantry(options);
	const robot::GantryGeometry& g = gantry.geometry();
	std::mt19937 rng(1);
	double pose_err = 0, jac_err = 0;
	for (int k = 0; k < kSamples; ++k)
	{
		const Vector6d q = test::randomJoints(options.limits, rng);
		gantry.setJointPositions(q);
		pose_err = std::max(
			pose_err, (gantry.cameraPose().matrix() - robot::afma6::fMc(g, q).matrix())
						  .cwiseAbs()
						  .maxCoeff());
		jac_err = std::max(
			jac_err, (gantry.cameraJacobian() - robot::afma6::cameraJacobian(g, q))
						 .cwiseAbs()
						 .maxCoeff());
	}
	EXPECT_LE(pose_err, 1e-9);
	EXPECT_LE(jac_err, 1e-9);
}

TEST(Kinematics, ClosedFormEndEffectorIsThePublishedAfma6Model)
{
	// The printed model of PAPER-NOTES, entry by entry, at one generic q.
	const robot::GantryGeometry g;
	Vector6d q;
	q << 0.1, -0.2, 0.3, 0.7, 0.4, -0.9;
	const double c4 = std::cos(q[3]), s4 = std::sin(q[3]);
	const double c5 = std::cos(q[4]), s5 = std::sin(q[4]);
	const double c6 = std::cos(q[5] - g.coupling_56 * q[4]);
	const double s6 = std::sin(q[5] - g.coupling_56 * q[4]);
	Eigen::Matrix3d R;
	R << s4 * s5 * c6 + c4 * s6, -s4 * s5 * s6 + c4 * c6, -s4 * c5,
		-c4 * s5 * c6 + s4 * s6, c4 * s5 * s6 + s4 * c6, c4 * c5, c5 * c6,
		-c5 * s6, s5;
	const Eigen::Vector3d t(
		q[0] + g.wrist_offset_m * c4, q[1] + g.wrist_offset_m * s4, q[2]);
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
		return gantry.cameraPose();
	};
	auto closed_form_pose = [&](const Vector6d& q) {
		return robot::afma6::fMc(g, q);
	};
	// Stay h inside the limits so that every probe is a valid position.
	JointLimits inner = options.limits;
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
		simbody_err = std::max(
			simbody_err, (gantry.cameraJacobian() - fd_simbody).cwiseAbs().maxCoeff());
		const Matrix6d fd_closed = finiteDifferenceJacobian(closed_form_pose, q, h);
		closed_form_err = std::max(
			closed_form_err,
			(robot::afma6::cameraJacobian(g, q) - fd_closed).cwiseAbs().maxCoeff());
	}
	EXPECT_LE(simbody_err, 1e-6);
	EXPECT_LE(closed_form_err, 1e-6);
}

TEST(Kinematics, DeterminantIsCosQ5)
{
	const robot::GantryOptions options;
	robot::Gantry gantry(options);
	std::mt19937 rng(3);
	double err = 0;
	for (int k = 0; k < kSamples; ++k)
	{
		const Vector6d q = test::randomJoints(options.limits, rng);
		gantry.setJointPositions(q);
		err = std::max(err, std::abs(gantry.jacobianDeterminant() - std::cos(q[4])));
	}
	EXPECT_LE(err, 1e-9);
}

TEST(Kinematics, DeterminantGradientIsTheDerivativeOfSimbodysDeterminant)
{
	const robot::GantryOptions options;
	robot::Gantry gantry(options);
	JointLimits inner = options.limits;
	const double h = 1e-6;
	inner.q_min.array() += 2 * h;
	inner.q_max.array() -= 2 * h;
	std::mt19937 rng(4);
	double err = 0;
	for (int k = 0; k < 200; ++k)
	{
		const Vector6d q = test::randomJoints(inner, rng);
		for (int i = 0; i < kJoints; ++i)
		{
			Vector6d qp = q, qm = q;
			qp[i] += h;
			qm[i] -= h;
			gantry.setJointPositions(qp);
			const double det_plus = gantry.jacobianDeterminant();
			gantry.setJointPositions(qm);
			const double det_minus = gantry.jacobianDeterminant();
			err = std::max(
				err, std::abs(
						 (det_plus - det_minus) / (2 * h) -
						 robot::afma6::jacobianDeterminantGradient(q)[i]));
		}
	}
	EXPECT_LE(err, 1e-7);
}

TEST(Kinematics, WristSingularityAtQ5NinetyDegrees)
{
	robot::Gantry gantry(robot::GantryOptions{});
	Vector6d q = gantry.options().q_init;
	q[4] = M_PI / 2;
	gantry.setJointPositions(q);
	EXPECT_NEAR(gantry.jacobianDeterminant(), 0.0, 1e-12);
	Eigen::JacobiSVD<Matrix6d> svd(gantry.cameraJacobian());
	EXPECT_NEAR(svd.singularValues()[5], 0.0, 1e-12);
	EXPECT_GT(svd.singularValues()[4], 1e-3);  // one degree of freedom lost
}

TEST(Kinematics, ActivationThresholdsOfTable1)
{
	// Eq. (15) with rho = 0.1 on the Table 1 limits, in mm / deg.
	const JointLimits limits = robot::GantryOptions{}.limits;
	const Vector6d max_display = toDisplayUnits(limits.activationMax(0.1));
	const Vector6d min_display = toDisplayUnits(limits.activationMin(0.1));
	const double exact_max[6] = {601, 501, 400.4, 128.7, 126.4, 72};
	const double exact_min[6] = {-591, -611, -396.4, -137.7, 9.6, -72};
	// The paper prints them as integers. All are rounded to the nearest but
	// q5 min, printed 9 for 9.6 (truncated): we keep the exact value.
	const int printed_max[6] = {601, 501, 400, 129, 126, 72};
	const int printed_min[6] = {-591, -611, -396, -138, 9, -72};
	for (int i = 0; i < kJoints; ++i)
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
