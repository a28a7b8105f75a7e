/// A controller step allocates nothing: the global allocation functions are
/// replaced in this binary and counted around each step.

#include <gtest/gtest.h>
#include <tfservo/control/TaskFunctionController.h>
#include <tfservo/robot/GantryOptions.h>
#include <tfservo/robot/afma6_closed_form.h>

#include <atomic>
#include <cstdlib>
#include <new>

#include "helpers.h"

namespace
{
std::atomic<long> g_allocations{0};

void* countedAlloc(std::size_t n, std::size_t align = 0)
{
	++g_allocations;
	void* p = align ? std::aligned_alloc(align, (n + align - 1) / align * align)
					: std::malloc(n ? n : 1);
	if (!p) throw std::bad_alloc();
	return p;
}
}  // namespace

void* operator new(std::size_t n) { return countedAlloc(n); }
void* operator new[](std::size_t n) { return countedAlloc(n); }
void* operator new(std::size_t n, std::align_val_t a)
{
	return countedAlloc(n, static_cast<std::size_t>(a));
}
void* operator new[](std::size_t n, std::align_val_t a)
{
	return countedAlloc(n, static_cast<std::size_t>(a));
}
void operator delete(void* p) noexcept { std::free(p); }
void operator delete[](void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t) noexcept { std::free(p); }
void operator delete(void* p, std::align_val_t) noexcept { std::free(p); }
void operator delete[](void* p, std::align_val_t) noexcept { std::free(p); }
void operator delete(void* p, std::size_t, std::align_val_t) noexcept
{
	std::free(p);
}
void operator delete[](void* p, std::size_t, std::align_val_t) noexcept
{
	std::free(p);
}

using namespace tfservo;
using namespace tfservo::control;

namespace
{
void expectNoAllocation(const Task& task, InteractionMode mode)
{
	const robot::GantryOptions ro;
	const robot::GantryGeometry geo = ro.geometry();
	ControllerParams p;
	p.interaction = mode;
	p.secondary.joint = JointCost::Thresholds;
	p.secondary.singularity_K = 0.0005;
	p.target_motion = TargetMotion::Kalman;
	TaskFunctionController c(p, test::paperLimits());
	RobotState robot;
	robot.q = ro.q_init;
	c.reset(robot.q, 0.0);
	Task t = task;
	for (int k = 0; k < 20; ++k)
	{
		robot.J = robot::afma6::cameraJacobian(geo, robot.q);
		robot.det_J = robot::afma6::jacobianDeterminant(robot.q);
		robot.ddet_dq = Vector6d::Unit(4) * -std::sin(robot.q[4]);
		const long before = g_allocations.load();
		const StepReport& r = c.step(t, robot, 0.04 * k);
		const long after = g_allocations.load();
		EXPECT_EQ(after - before, 0) << "step " << k;
		robot.q += 0.04 * r.qdot;
		t[0].s *= 0.98;
	}
}
}  // namespace

TEST(NoAllocation, CountingWorks)
{
	const long before = g_allocations.load();
	// Direct calls: a new-expression may legally be elided.
	void* p = ::operator new(64);
	::operator delete(p);
	EXPECT_EQ(g_allocations.load() - before, 1);
}

TEST(NoAllocation, PointTaskStep)
{
	Task t;
	t.add(Feature::point({0.2, -0.1}, {0, 0}, 1.0, 1.0));
	expectNoAllocation(t, InteractionMode::Desired);
	expectNoAllocation(t, InteractionMode::Current);
}

TEST(NoAllocation, PointAndLineTaskStep)
{
	Task t;
	t.add(Feature::point({0.2, -0.1}, {0, 0}, 1.0, 1.0));
	t.add(Feature::line({0.1, 0.3}, {0, M_PI / 2}, {0, 0.2, 1, -1}, {0, 0, 1, -1}));
	expectNoAllocation(t, InteractionMode::Mean);
}

TEST(NoAllocation, FullRankThreePointTaskStep)
{
	Task t;
	t.add(Feature::point({0.2, -0.1}, {0, 0}, 1.0, 1.0));
	t.add(Feature::point({-0.2, 0.1}, {-0.1, 0}, 1.2, 1.0));
	t.add(Feature::point({0.1, 0.25}, {0, 0.1}, 0.9, 1.0));
	expectNoAllocation(t, InteractionMode::Current);
}
