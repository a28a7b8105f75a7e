/// Robot model costs: one frame step of the gantry and of the Panda (ideal
/// and dynamic servo, side by side), the
/// camera Jacobian from Simbody and from the closed form (and ViSP's
/// vpAfma6); a URDF arm's parse (loadUrdfChain) and Simbody build (UrdfArm),
/// what a run pays once, and the parse of chains of 12,500 to 100,000 fixed
/// joints (linear in their count).

#include <tfservo/robot/Gantry.h>
#include <tfservo/robot/Robot.h>
#include <tfservo/robot/UrdfArm.h>
#include <tfservo/robot/afma6_closed_form.h>
#include <tfservo/test/urdf_files.h>

#include <benchmark/benchmark.h>
#include <unistd.h>

#include <cstdio>
#include <fstream>

#include "alloc_counter.h"

#ifdef TFSERVO_HAVE_VISP
#include <visp3/robot/vpAfma6.h>
#endif

using namespace tfservo;

namespace
{
/// A small command that keeps the robot well inside its limits for many
/// steps, reversed every 50 frames.
Vector6d wanderCommand(int k)
{
	Vector6d qdot;
	qdot << 0.01, -0.01, 0.01, 0.02, 0.02, -0.02;
	return ((k / 50) % 2 ? -1.0 : 1.0) * qdot;
}

void BM_GantryStep(benchmark::State& st, robot::ServoModel servo)
{
	robot::GantryOptions o;
	o.servo = servo;
	o.q_init.setZero();
	robot::Gantry gantry(o);
	int k = 0;
	bench::AllocationMeter allocs(st);
	allocs.start();
	for (auto _ : st)
	{
		auto report = gantry.step(wanderCommand(k++), 0.04);
		benchmark::DoNotOptimize(report);
	}
	allocs.stop();
}
BENCHMARK_CAPTURE(BM_GantryStep, ideal, robot::ServoModel::Ideal);
BENCHMARK_CAPTURE(BM_GantryStep, dynamic, robot::ServoModel::Dynamic);

std::string shippedArm(const char* arm) { return std::string(TFSERVO_SOURCE_DIR) + "/share/tfservo/robots/" + arm; }

void BM_ArmStep(benchmark::State& st, robot::ServoModel servo)
{
	robot::RobotOptions o;
	o.model = robot::RobotModel::Urdf;
	o.adoptChain(std::make_shared<const robot::UrdfChain>(
		robot::loadUrdfChain(shippedArm("panda.urdf"), "base_link", "camera_link")));
	o.servo = servo;
	const auto arm = robot::makeRobot(o);
	int k = 0;
	bench::AllocationMeter allocs(st);
	allocs.start();
	for (auto _ : st)
	{
		const Vector6d w = wanderCommand(k++);
		JointVectorX qdot(7);
		qdot << w, -w[0];
		auto report = arm->step(qdot, 0.04);
		benchmark::DoNotOptimize(report);
	}
	allocs.stop();
}
BENCHMARK_CAPTURE(BM_ArmStep, panda_ideal, robot::ServoModel::Ideal);
BENCHMARK_CAPTURE(BM_ArmStep, panda_dynamic, robot::ServoModel::Dynamic);

void BM_UrdfParse(benchmark::State& st, const char* arm)
{
	for (auto _ : st) benchmark::DoNotOptimize(robot::loadUrdfChain(shippedArm(arm), "base_link", "camera_link"));
}
BENCHMARK_CAPTURE(BM_UrdfParse, panda, "panda.urdf")->Unit(benchmark::kMillisecond);

/// A chain of st.range(0) fixed joints before 6 moving ones: the loader's
/// cost per joint, flat in the count (the chain search was quadratic: 1 s
/// for 12,500 joints, 4 s for 25,000, a minute for 100,000).
void BM_UrdfLongChain(benchmark::State& st)
{
	const std::string file =
		"/tmp/tfservo-bench-long-" + std::to_string(getpid()) + "-" + std::to_string(st.range(0)) + ".urdf";
	std::ofstream(file) << test::urdf_files::longChain(static_cast<int>(st.range(0)));
	for (auto _ : st) benchmark::DoNotOptimize(robot::loadUrdfChain(file, "base_link", "camera_link"));
	std::remove(file.c_str());
	st.SetComplexityN(st.range(0));
}
BENCHMARK(BM_UrdfLongChain)
	->RangeMultiplier(2)
	->Range(12500, 100000)
	->Complexity(benchmark::oN)
	->Unit(benchmark::kMillisecond);

void BM_UrdfArmBuild(benchmark::State& st, const char* arm)
{
	const robot::UrdfChain chain = robot::loadUrdfChain(shippedArm(arm), "base_link", "camera_link");
	for (auto _ : st) benchmark::DoNotOptimize(robot::UrdfArm(chain));
}
BENCHMARK_CAPTURE(BM_UrdfArmBuild, panda, "panda.urdf")->Unit(benchmark::kMillisecond);

void BM_JacobianSimbody(benchmark::State& st)
{
	robot::Gantry gantry(robot::GantryOptions{});
	for (auto _ : st)
	{
		Matrix6d J = gantry.cameraJacobian();
		benchmark::DoNotOptimize(J);
	}
}
BENCHMARK(BM_JacobianSimbody);

void BM_JacobianClosedForm(benchmark::State& st)
{
	const robot::GantryOptions o;
	const robot::GantryGeometry g = o.geometry();
	Vector6d q = o.q_init;
	for (auto _ : st)
	{
		benchmark::DoNotOptimize(q);
		Matrix6d J = robot::afma6::cameraJacobian(g, q);
		benchmark::DoNotOptimize(J);
	}
}
BENCHMARK(BM_JacobianClosedForm);

#ifdef TFSERVO_HAVE_VISP
void BM_JacobianViSP(benchmark::State& st)
{
	vpAfma6 afma6;
	afma6.init(vpAfma6::TOOL_CCMOP, vpCameraParameters::perspectiveProjWithoutDistortion);
	const robot::GantryOptions o;
	vpColVector q(6);
	for (int i = 0; i < 6; ++i) q[i] = o.q_init[i];
	vpVelocityTwistMatrix cVe;
	afma6.get_cVe(cVe);
	vpMatrix eJe;
	for (auto _ : st)
	{
		afma6.get_eJe(q, eJe);
		vpMatrix J = cVe * eJe;
		benchmark::DoNotOptimize(J);
	}
}
BENCHMARK(BM_JacobianViSP);
#endif

}  // namespace
