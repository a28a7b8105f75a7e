/// The per-frame robot path (ideal step, kinematic snapshot, camera pose,
/// camera Jacobian; a URDF arm's kinematics) makes no heap allocation:
/// counted by replacing the global operator new.

#include <tfservo/robot/Gantry.h>
#include <tfservo/robot/UrdfArm.h>

#include <gtest/gtest.h>

#include <atomic>
#include <cstdlib>
#include <new>

namespace
{
std::atomic<long> g_allocations{0};
}

void* operator new(std::size_t n)
{
	++g_allocations;
	if (void* p = std::malloc(n ? n : 1)) return p;
	throw std::bad_alloc();
}
void operator delete(void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }

using namespace tfservo;

TEST(Allocations, IdealStepKinematicsPoseAndJacobianAllocateNothing)
{
	robot::GantryOptions o;
	o.q_init.setZero();
	robot::Gantry gantry(o);
	Vector6d qdot;
	qdot << 0.01, -0.01, 0.01, 0.02, 0.02, -0.02;
	gantry.step(qdot, 0.04);  // warm-up: lazily sized caches

	const long before = g_allocations.load();
	double sink = 0;
	for (int k = 0; k < 100; ++k)
	{
		const auto report = gantry.step(qdot, 0.04);
		sink += report.saturation_scale;
		sink += gantry.cameraPose().translation().x();
		sink += gantry.cameraJacobian()(0, 0);
		const robot::KinematicSnapshot kin = gantry.kinematics();
		sink += kin.fMc.translation().x() + kin.J(0, 0) + kin.det_J + kin.ddet_dq[4];
	}
	EXPECT_EQ(g_allocations.load() - before, 0);
	EXPECT_TRUE(std::isfinite(sink));
	// The counter works: an allocation is seen.
	const long probe = g_allocations.load();
	auto* p = new robot::StepReport;
	EXPECT_EQ(g_allocations.load() - probe, 1);
	delete p;
}

TEST(Allocations, UrdfArmKinematicsAllocateNothing)
{
	for (const char* name : {"viper850", "panda"})
	{
		SCOPED_TRACE(name);
		robot::UrdfArm arm(robot::loadUrdfChain(
			std::string(TFSERVO_SOURCE_DIR "/share/tfservo/robots/") + name + ".urdf", "base_link", "camera_link"));
		robot::ArmVector q = robot::ArmVector::Constant(arm.jointCount(), 0.3);
		double sink = arm.kinematics(q).manipulability;	 // warm-up: lazily sized caches

		const long before = g_allocations.load();
		for (int k = 0; k < 100; ++k)
		{
			q[k % q.size()] += 0.01;
			const robot::ArmKinematics kin = arm.kinematics(q);
			sink += kin.fMc.translation().x() + kin.J(0, 0) + kin.manipulability + kin.dmanipulability_dq[0];
			if (kin.ddet_dq.size() > 0) sink += kin.det_J + kin.ddet_dq[4];
			sink += arm.kinematics(q, false).J(1, 1);
		}
		EXPECT_EQ(g_allocations.load() - before, 0);
		EXPECT_TRUE(std::isfinite(sink));
	}
}
