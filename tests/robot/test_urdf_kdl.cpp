/// UrdfArm against KDL, an independent model of the same files: the chain
/// is built here from urdfdom's model of the file (every joint, the fixed
/// ones as KDL segments of their own), not from loadUrdfChain's. fMc and the
/// camera Jacobian equal KDL's; the manipulability gradient equals the
/// central differences of KDL's manipulability, and is a finite ascent
/// direction at a singular q; det J's gradient (6 joints) equals the central
/// differences of KDL's det J. The frames of the bodies the visuals are
/// drawn on (bodyPoses) equal KDL's frames of the moving joints' segments,
/// and the last one leads to fMc.

#include <tfservo/robot/UrdfArm.h>
#include <tfservo/test/kdl_model.h>
#include <tfservo/test/urdf_joints.h>

#include <Eigen/LU>
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <random>

using namespace tfservo;

namespace
{
const std::string kRobots = TFSERVO_SOURCE_DIR "/share/tfservo/robots/";

/// Every arm of the tests: the four shipped ones, the made-up one with a
/// prismatic and a continuous joint, fixed joints between moving ones and
/// tilted axes, and the toy arm of CONTRIBUTING.md's "Add a robot" recipe
/// (added here as the recipe says).
const std::vector<std::string> kArms = {
	kRobots + "viper850.urdf",
	kRobots + "ur5e.urdf",
	kRobots + "panda.urdf",
	kRobots + "iiwa14.urdf",
	TFSERVO_SOURCE_DIR "/tests/data/urdf/mixed7.urdf",
	TFSERVO_SOURCE_DIR "/tests/data/urdf/toy_arm.urdf"};

/// A camera mounted as calibrated cameras are on an arm's flange: turned by
/// about -90 deg about z, a few mm off (docs/robots.md, Viper 850).
Eigen::Isometry3d cameraMount()
{
	Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
	T.linear() =
		(Eigen::AngleAxisd(-1.585, Eigen::Vector3d::UnitZ()) * Eigen::AngleAxisd(0.022, Eigen::Vector3d::UnitY()) *
		 Eigen::AngleAxisd(0.0026, Eigen::Vector3d::UnitX()))
			.toRotationMatrix();
	T.translation() << -0.0456, -0.0013, 0.001;
	return T;
}

/// An arm of the tests: its chain, our model with the camera mount and KDL's.
struct ArmAndKdl
{
	robot::UrdfChain chain;
	robot::UrdfArm arm;
	test::KdlModel kdl;

	explicit ArmAndKdl(const std::string& file)
		: chain(robot::loadUrdfChain(file, "base_link", "camera_link")),
		  arm(chain, cameraMount()),
		  kdl(file, "base_link", "camera_link", cameraMount())
	{}
};

/// Central differences of f at q, step h on each joint.
template <class F>
robot::ArmVector centralDifferences(F&& f, const robot::ArmVector& q, double h)
{
	robot::ArmVector g(q.size());
	for (int i = 0; i < q.size(); ++i)
	{
		robot::ArmVector a = q, b = q;
		a[i] += h;
		b[i] -= h;
		g[i] = (f(a) - f(b)) / (2 * h);
	}
	return g;
}

std::string name(const std::string& file) { return file.substr(file.find_last_of('/') + 1); }
}  // namespace

TEST(UrdfArmKdl, PoseAndCameraJacobianEqualKdlsAtRandomJoints)
{
	for (const std::string& file : kArms)
	{
		SCOPED_TRACE(file);
		ArmAndKdl m(file);
		ASSERT_EQ(static_cast<int>(m.kdl.chain.getNrOfJoints()), m.arm.jointCount());
		std::mt19937 rng(7);
		double pose_err = 0, jac_err = 0;
		for (int k = 0; k < 1000; ++k)
		{
			const robot::ArmVector q = test::randomJoints(m.chain, rng);
			const robot::ArmKinematics ours = m.arm.kinematics(q, false);
			Eigen::Matrix4d fMc;
			Eigen::MatrixXd J;
			m.kdl.at(q, fMc, J);
			pose_err = std::max(pose_err, (ours.fMc.matrix() - fMc).cwiseAbs().maxCoeff());
			jac_err = std::max(jac_err, (ours.J - J).cwiseAbs().maxCoeff());
		}
		// Both are a few tens of products of doubles of size <= 1 m: rounding
		// is some 1e-16 per entry, so 1e-12 leaves margin and still catches a
		// wrong origin, axis or frame by many orders of magnitude.
		EXPECT_LE(pose_err, 1e-12);
		EXPECT_LE(jac_err, 1e-12);
		std::printf("%s vs KDL: max |fMc error| %.2g, max |J error| %.2g\n", name(file).c_str(), pose_err, jac_err);
	}
}

TEST(Manipulability, GradientEqualsCentralDifferencesOfKdlsManipulability)
{
	for (const std::string& file : kArms)
	{
		SCOPED_TRACE(file);
		ArmAndKdl m(file);
		std::mt19937 rng(8);
		double worst = 0, w_err = 0;
		int near_singular = 0;
		for (int k = 0; k < 1000; ++k)
		{
			const robot::ArmVector q = test::randomJoints(m.chain, rng);
			const robot::ArmKinematics ours = m.arm.kinematics(q);
			// Central differences straddle the kink of w where a singular value
			// crosses 0: such q (sigma_min within a few steps of 0) are skipped.
			const Eigen::JacobiSVD<Eigen::MatrixXd> svd(ours.J);
			if (svd.singularValues().minCoeff() < 1e-4 * svd.singularValues().maxCoeff())
			{
				++near_singular;
				continue;
			}
			const double w = m.kdl.manipulability(q);
			w_err = std::max(w_err, std::abs(ours.manipulability - w) / w);
			const robot::ArmVector fd =
				centralDifferences([&](const robot::ArmVector& x) { return m.kdl.manipulability(x); }, q, 1e-6);
			const double err = (ours.dmanipulability_dq - fd).cwiseAbs().maxCoeff() / fd.cwiseAbs().maxCoeff();
			worst = std::max(worst, err);
		}
		EXPECT_LE(near_singular, 10);
		EXPECT_LE(w_err, 1e-12);
		EXPECT_LE(worst, 1e-6);
		std::printf(
			"%s: manipulability vs KDL %.2g relative, gradient vs central differences %.2g relative\n",
			name(file).c_str(), w_err, worst);
	}
}

namespace
{
/// At a singular q: w = 0 (KDL), the gradient g is finite and not 0, and a
/// step h along g / |g| raises KDL's w by at least 0.9 h |g| (h |g| to first
/// order when w has one zero singular value).
void expectAscentAtSingularity(const std::string& file, const robot::ArmVector& q)
{
	ArmAndKdl m(file);
	const robot::ArmKinematics k = m.arm.kinematics(q);
	EXPECT_LE(m.kdl.manipulability(q), 1e-12);
	ASSERT_TRUE(k.dmanipulability_dq.allFinite());
	const double norm = k.dmanipulability_dq.norm();
	EXPECT_GT(norm, 1e-6);
	for (const double h : {1e-6, 1e-4})
	{
		const robot::ArmVector step = q + h * k.dmanipulability_dq / norm;
		EXPECT_GE(m.kdl.manipulability(step), 0.9 * h * norm) << "h = " << h;
	}
}
}  // namespace

TEST(Manipulability, FiniteAscentDirectionAtWristSingularities)
{
	std::mt19937 rng(9);
	for (int k = 0; k < 20; ++k)
	{
		// UR5e: q5 = 0 aligns wrist 1 and wrist 3 (docs/robots.md), one
		// singular value 0, w = |det J| has a kink.
		robot::ArmVector q = robot::ArmVector::Random(6) * 3;
		q[4] = 0;
		expectAscentAtSingularity(kRobots + "ur5e.urdf", q);
		// Viper 850: q5 = 0 aligns joints 4 and 6 (its spherical wrist).
		q = robot::ArmVector::Random(6) * 1.5;
		q[4] = 0;
		expectAscentAtSingularity(kRobots + "viper850.urdf", q);
		// iiwa 14: q2 = 0 aligns A1 and A3, q6 = 0 A5 and A7: rank 5 of 7
		// columns, a two-dimensional null space.
		q = test::randomWithin(robot::ArmVector::Constant(7, -1.5), robot::ArmVector::Constant(7, 1.5), rng);
		q[1] = 0;
		q[5] = 0;
		expectAscentAtSingularity(kRobots + "iiwa14.urdf", q);
	}
}

TEST(Manipulability, GradientIsZeroWhereTwoSingularValuesAreZero)
{
	// UR5e stretched (q3 = 0, the elbow singularity) with the wrist
	// singularity (q5 = 0): w vanishes to second order, so does its slope.
	robot::UrdfArm arm(robot::loadUrdfChain(kRobots + "ur5e.urdf", "base_link", "camera_link"));
	test::KdlModel kdl(kRobots + "ur5e.urdf", "base_link", "camera_link", cameraMount());
	robot::ArmVector q(6);
	q << 0.3, -1.1, 0, 0.7, 0, 0.4;
	const robot::ArmKinematics k = arm.kinematics(q);
	ASSERT_TRUE(k.dmanipulability_dq.allFinite());
	EXPECT_LE(k.dmanipulability_dq.cwiseAbs().maxCoeff(), 1e-12);
	// The reference: KDL's w grows like h^2 along every joint.
	for (int i = 0; i < 6; ++i)
	{
		robot::ArmVector step = q;
		step[i] += 1e-4;
		EXPECT_LE(kdl.manipulability(step), 1e-6) << "joint " << i;
	}
}

TEST(DetJ, GradientEqualsCentralDifferencesOfKdlsDeterminant)
{
	for (const std::string& file : kArms)
	{
		SCOPED_TRACE(file);
		ArmAndKdl m(file);
		// det J is a 6-joint arm's (square J); 7 joints have none (below).
		if (m.arm.jointCount() != 6) continue;
		std::mt19937 rng(10);
		double worst = 0, det_err = 0;
		for (int k = 0; k < 1000; ++k)
		{
			const robot::ArmVector q = test::randomJoints(m.chain, rng);
			const robot::ArmKinematics ours = m.arm.kinematics(q);
			const double det = m.kdl.determinant(q);
			det_err = std::max(det_err, std::abs(ours.det_J - det));
			const robot::ArmVector fd =
				centralDifferences([&](const robot::ArmVector& x) { return m.kdl.determinant(x); }, q, 1e-6);
			ASSERT_EQ(ours.ddet_dq.size(), 6);
			worst = std::max(worst, (ours.ddet_dq - fd).cwiseAbs().maxCoeff() / fd.cwiseAbs().maxCoeff());
		}
		EXPECT_LE(det_err, 1e-13);
		EXPECT_LE(worst, 1e-6);
		std::printf(
			"%s: det J vs KDL %.2g, its gradient vs central differences %.2g relative\n", name(file).c_str(), det_err,
			worst);
	}
}

TEST(UrdfArm, SevenJointsHaveNoDeterminantAndWrongSizesThrow)
{
	robot::UrdfArm arm(robot::loadUrdfChain(kRobots + "panda.urdf", "base_link", "camera_link"));
	const robot::ArmKinematics k = arm.kinematics(robot::ArmVector::Zero(7));
	EXPECT_TRUE(std::isnan(k.det_J));
	EXPECT_EQ(k.ddet_dq.size(), 0);
	EXPECT_EQ(k.J.cols(), 7);
	EXPECT_THROW(arm.kinematics(robot::ArmVector::Zero(6)), std::invalid_argument);
	robot::ArmVector q = robot::ArmVector::Zero(7);
	q[2] = NAN;
	EXPECT_THROW(arm.kinematics(q), std::invalid_argument);
	robot::UrdfChain five = arm.chain();
	five.joints.pop_back();
	five.joints.pop_back();
	EXPECT_THROW(robot::UrdfArm{five}, std::invalid_argument);
}

TEST(UrdfArmBodyPoses, EqualKdlsFramesOfTheMovingJointsSegments)
{
	for (const std::string& file : kArms)
	{
		SCOPED_TRACE(file);
		ArmAndKdl m(file);
		// KDL numbers frames by segment, fixed joints included: the body of
		// moving joint j is the tip of its segment, (segment index + 1) segments in.
		std::vector<int> segments_to_body;
		for (unsigned s = 0; s < m.kdl.chain.getNrOfSegments(); ++s)
			if (m.kdl.chain.getSegment(s).getJoint().getType() != KDL::Joint::Fixed)
				segments_to_body.push_back(static_cast<int>(s) + 1);
		ASSERT_EQ(static_cast<int>(segments_to_body.size()), m.arm.jointCount());
		std::mt19937 rng(11);
		double err = 0;
		for (int k = 0; k < 200; ++k)
		{
			const robot::ArmVector q = test::randomJoints(m.chain, rng);
			const std::vector<Eigen::Isometry3d> poses = m.arm.bodyPoses(q);
			ASSERT_EQ(static_cast<int>(poses.size()), m.arm.jointCount() + 1);
			EXPECT_TRUE(poses[0].matrix() == Eigen::Matrix4d::Identity());
			KDL::JntArray jq(m.kdl.chain.getNrOfJoints());
			for (int i = 0; i < q.size(); ++i) jq(i) = q[i];
			for (int j = 1; j <= m.arm.jointCount(); ++j)
			{
				KDL::Frame F;
				ASSERT_GE(m.kdl.fk.JntToCart(jq, F, segments_to_body[static_cast<std::size_t>(j - 1)]), 0);
				err = std::max(
					err, (poses[static_cast<std::size_t>(j)].matrix() - test::toEigen(F)).cwiseAbs().maxCoeff());
			}
		}
		// As fMc against KDL's (above): rounding only.
		EXPECT_LE(err, 1e-12);
	}
}

TEST(UrdfArmBodyPoses, LastBodyThenCameraLinkAndMountIsFMc)
{
	for (const std::string& file : kArms)
	{
		SCOPED_TRACE(file);
		ArmAndKdl m(file);
		std::mt19937 rng(12);
		for (int k = 0; k < 200; ++k)
		{
			const robot::ArmVector q = test::randomJoints(m.chain, rng);
			const Eigen::Isometry3d last = m.arm.bodyPoses(q).back();
			const Eigen::Isometry3d fMc = m.arm.kinematics(q, false).fMc;
			// The same three frames, multiplied in another order: rounding only.
			const Eigen::Isometry3d composed = last * m.chain.tip_to_camera * cameraMount();
			EXPECT_LE((composed.matrix() - fMc.matrix()).cwiseAbs().maxCoeff(), 1e-14) << "q = " << q.transpose();
		}
	}
}

TEST(UrdfArmBodyPoses, WrongSizesThrow)
{
	robot::UrdfArm arm(robot::loadUrdfChain(kRobots + "panda.urdf", "base_link", "camera_link"));
	EXPECT_THROW(arm.bodyPoses(robot::ArmVector::Zero(6)), std::invalid_argument);
	robot::ArmVector q = robot::ArmVector::Zero(7);
	q[0] = INFINITY;
	EXPECT_THROW(arm.bodyPoses(q), std::invalid_argument);
}
