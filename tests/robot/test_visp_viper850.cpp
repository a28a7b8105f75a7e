/// The Viper 850 of share/tfservo/robots/viper850.urdf against ViSP's model
/// of the same robot (vpViper850): the flange is ViSP's end-effector frame
/// e, so the base -> flange pose of UrdfArm equals get_fMe and its Jacobian
/// in the flange frame equals get_eJe.

#include <tfservo/robot/UrdfArm.h>
#include <tfservo/test/random_joints.h>

#include <gtest/gtest.h>
#include <visp3/robot/vpViper850.h>

#include <cstdio>

using namespace tfservo;

TEST(ViSPViper850, FlangePoseAndJacobianEqualViSPs)
{
	const robot::UrdfChain chain =
		robot::loadUrdfChain(TFSERVO_SOURCE_DIR "/share/tfservo/robots/viper850.urdf", "base_link", "flange");
	robot::UrdfArm arm(chain);
	ASSERT_EQ(arm.jointCount(), 6);
	const vpViper850 viper;
	robot::ArmVector lower(6), upper(6);
	for (int i = 0; i < 6; ++i)
	{
		lower[i] = chain.joints[i].lower;
		upper[i] = chain.joints[i].upper;
	}
	std::mt19937 rng(12);
	double pose_err = 0, jac_err = 0;
	for (int k = 0; k < 1000; ++k)
	{
		const robot::ArmVector q = test::randomWithin(lower, upper, rng);
		vpColVector vq(6);
		for (int i = 0; i < 6; ++i) vq[i] = q[i];
		vpHomogeneousMatrix fMe;
		viper.get_fMe(vq, fMe);
		vpMatrix eJe;
		viper.get_eJe(vq, eJe);
		const robot::ArmKinematics ours = arm.kinematics(q, false);
		for (int r = 0; r < 6; ++r)
			for (int c = 0; c < 6; ++c)
			{
				if (r < 4 && c < 4) pose_err = std::max(pose_err, std::abs(fMe[r][c] - ours.fMc.matrix()(r, c)));
				jac_err = std::max(jac_err, std::abs(eJe[r][c] - ours.J(r, c)));
			}
	}
	EXPECT_LE(pose_err, 1e-9);
	EXPECT_LE(jac_err, 1e-9);
	std::printf("viper850 vs ViSP vpViper850: max |fMe error| %.2g, max |eJe error| %.2g\n", pose_err, jac_err);
}
