/// A controller step allocates nothing: the global allocation functions are
/// replaced in this binary and counted around each step.

#include <tfservo/control/TaskFunctionController.h>
#include <tfservo/robot/GantryOptions.h>
#include <tfservo/robot/afma6_closed_form.h>

#include <gtest/gtest.h>

#include <atomic>
#include <cstdlib>
#include <memory>
#include <new>

#include "helpers.h"
#include "seven_joints.h"
#include "user_costs.h"
#include "user_strategies.h"

namespace
{
std::atomic<long> g_allocations{0};

void* countedAlloc(std::size_t n, std::size_t align = 0)
{
	++g_allocations;
	void* p = align ? std::aligned_alloc(align, (n + align - 1) / align * align) : std::malloc(n ? n : 1);
	if (!p) throw std::bad_alloc();
	return p;
}
}  // namespace

void* operator new(std::size_t n) { return countedAlloc(n); }
void* operator new[](std::size_t n) { return countedAlloc(n); }
void* operator new(std::size_t n, std::align_val_t a) { return countedAlloc(n, static_cast<std::size_t>(a)); }
void* operator new[](std::size_t n, std::align_val_t a) { return countedAlloc(n, static_cast<std::size_t>(a)); }
void operator delete(void* p) noexcept { std::free(p); }
void operator delete[](void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t) noexcept { std::free(p); }
void operator delete(void* p, std::align_val_t) noexcept { std::free(p); }
void operator delete[](void* p, std::align_val_t) noexcept { std::free(p); }
void operator delete(void* p, std::size_t, std::align_val_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t, std::align_val_t) noexcept { std::free(p); }

using namespace tfservo;
using namespace tfservo::control;

namespace
{
/// A step with these strategies (the paper's by default), Kalman on.
struct Strategy
{
	JointLimitAvoidance avoidance = {JointCost::Thresholds};
	Projection projection = Projection::Classic;
	LimitMode limits = LimitMode::Soft;
	std::shared_ptr<const UserCost> user_cost = nullptr;  ///< made before the counting
	std::shared_ptr<const UserVelocityTerm> user_term = nullptr;
	std::shared_ptr<const UserLimitPolicy> user_limits = nullptr;
};

/// Returns how many steps SNS had to limit (saturate or scale).
template <int N = kDefaultJoints>
int expectNoAllocation(const Task& task, InteractionMode mode, Strategy s = {})
{
	const robot::GantryOptions ro;
	ControllerParamsTpl<N> p;
	p.interaction = mode;
	p.setJointLimitAvoidance(s.avoidance);
	p.secondary.singularity_K = 0.0005;
	p.target_motion = TargetMotion::Kalman;
	p.projection = s.projection;
	p.limits = s.limits;
	p.secondary.user_cost = s.user_cost;
	p.user_term = s.user_term;
	p.user_limits = s.user_limits;
	// Tight speed limits: SNS saturates and scales.
	MotionBoundsTpl<N> bounds;
	bounds.dq_max.setConstant(0.02);
	TaskFunctionControllerTpl<N> c(p, test::limitsOf<N>(), {}, bounds);
	int limited = 0;
	RobotStateTpl<N> robot;
	robot.q.template head<6>() = ro.q_init;
	c.reset(robot.q, 0.0);
	Task t = task;
	for (int k = 0; k < 20; ++k)
	{
		robot.J = test::cameraJacobian<N>(robot.q);
		robot.det_J = robot::afma6::jacobianDeterminant(robot.q.template head<6>());
		robot.ddet_dq = JointVector<N>::Unit(4) * -std::sin(robot.q[4]);
		const long before = g_allocations.load();
		const auto& r = c.step(t, robot, 0.04 * k);
		const long after = g_allocations.load();
		EXPECT_EQ(after - before, 0) << "step " << k;
		limited += r.saturated != 0 || r.task_scale < 1;
		robot.q += 0.04 * r.qdot;
		robot.qdot = r.qdot;
		t[0].s *= 0.98;
	}
	return limited;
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

TEST(NoAllocation, CornersTaskStep)
{
	Task t;
	const double h = 0.04;
	const Eigen::Vector2d corners[4] = {{-h, h}, {h, h}, {h, -h}, {-h, -h}};
	for (const auto& k : corners) t.add(Feature::point(k + Eigen::Vector2d(0.2, -0.1), k, 1.0, 0.8));
	expectNoAllocation(t, InteractionMode::Desired);
	expectNoAllocation(t, InteractionMode::Desired, {test::kMarey, Projection::Large});
	expectNoAllocation(t, InteractionMode::Current, {{JointCost::Thresholds}, Projection::Classic, LimitMode::Sns});
}

TEST(NoAllocation, EveryStrategyStep)
{
	Task point, point_line;
	point.add(Feature::point({0.2, -0.1}, {0, 0}, 1.0, 1.0));
	point_line.add(Feature::point({0.2, -0.1}, {0, 0}, 1.0, 1.0));
	point_line.add(Feature::line({0.1, 0.3}, {0, M_PI / 2}, {0, 0.2, 1, -1}, {0, 0, 1, -1}));
	for (const Task* t : {&point, &point_line})
	{
		for (const JointLimitAvoidance& a : {JointLimitAvoidance{JointCost::Thresholds}, test::kMarey})
			expectNoAllocation(*t, InteractionMode::Current, {a, Projection::Large});
		expectNoAllocation(*t, InteractionMode::Current, {test::kMarey, Projection::Classic});
		for (JointCost joint : {JointCost::None, JointCost::Thresholds, JointCost::Velocity})
			EXPECT_GT(
				expectNoAllocation(*t, InteractionMode::Current, {{joint}, Projection::Classic, LimitMode::Sns}), 5);
	}
}

TEST(NoAllocation, SevenJointStepsOfEveryStrategy)
{
	Task point, point_line, corners;
	point.add(Feature::point({0.2, -0.1}, {0, 0}, 1.0, 1.0));
	point_line.add(Feature::point({0.2, -0.1}, {0, 0}, 1.0, 1.0));
	point_line.add(Feature::line({0.1, 0.3}, {0, M_PI / 2}, {0, 0.2, 1, -1}, {0, 0, 1, -1}));
	const double h = 0.04;
	const Eigen::Vector2d square[4] = {{-h, h}, {h, h}, {h, -h}, {-h, -h}};
	for (const auto& k : square) corners.add(Feature::point(k + Eigen::Vector2d(0.2, -0.1), k, 1.0, 0.8));
	for (const Task* t : {&point, &point_line, &corners})
	{
		expectNoAllocation<7>(*t, InteractionMode::Desired);
		expectNoAllocation<7>(*t, InteractionMode::Current, {test::kMarey, Projection::Large});
		expectNoAllocation<7>(*t, InteractionMode::Mean, {{JointCost::Velocity}, Projection::Classic});
		EXPECT_GT(
			expectNoAllocation<7>(
				*t, InteractionMode::Current, {{JointCost::Thresholds}, Projection::Classic, LimitMode::Sns}),
			5);
	}
}

TEST(NoAllocation, StepsWithAUserCost)
{
	Task point_line;
	point_line.add(Feature::point({0.2, -0.1}, {0, 0}, 1.0, 1.0));
	point_line.add(Feature::line({0.1, 0.3}, {0, M_PI / 2}, {0, 0.2, 1, -1}, {0, 0, 1, -1}));
	const std::shared_ptr<const UserCost> barrier = std::make_shared<test::BarrierUserCost>(0.01);
	for (JointCost joint : {JointCost::None, JointCost::Thresholds})
	{
		expectNoAllocation(
			point_line, InteractionMode::Current, {{joint}, Projection::Classic, LimitMode::Soft, barrier});
		expectNoAllocation(
			point_line, InteractionMode::Current, {{joint}, Projection::Large, LimitMode::Soft, barrier});
		EXPECT_GT(
			expectNoAllocation(
				point_line, InteractionMode::Current, {{joint}, Projection::Classic, LimitMode::Sns, barrier}),
			5);
		expectNoAllocation<7>(
			point_line, InteractionMode::Mean, {{joint}, Projection::Classic, LimitMode::Soft, barrier});
	}
}

TEST(NoAllocation, StepsWithAUserTermOrPolicy)
{
	Task point_line;
	point_line.add(Feature::point({0.2, -0.1}, {0, 0}, 1.0, 1.0));
	point_line.add(Feature::line({0.1, 0.3}, {0, M_PI / 2}, {0, 0.2, 1, -1}, {0, 0, 1, -1}));
	const std::shared_ptr<const UserVelocityTerm> pull = std::make_shared<test::MidRangePullTerm>(0.5);
	const std::shared_ptr<const UserLimitPolicy> clip = std::make_shared<test::MarginClipPolicy>(0.01);
	for (JointCost joint : {JointCost::None, JointCost::Thresholds})
	{
		const JointLimitAvoidance a{joint};
		expectNoAllocation(point_line, InteractionMode::Current, {a, Projection::Classic, LimitMode::Soft, {}, pull});
		expectNoAllocation(point_line, InteractionMode::Current, {a, Projection::Large, LimitMode::Soft, {}, pull});
		expectNoAllocation(
			point_line, InteractionMode::Current, {a, Projection::Classic, LimitMode::MoveitServo, {}, pull});
		expectNoAllocation(
			point_line, InteractionMode::Current, {a, Projection::Classic, LimitMode::Soft, {}, nullptr, clip});
		expectNoAllocation(
			point_line, InteractionMode::Current, {a, Projection::Large, LimitMode::Soft, {}, pull, clip});
		expectNoAllocation<7>(
			point_line, InteractionMode::Mean, {a, Projection::Classic, LimitMode::Soft, {}, pull, clip});
	}
	expectNoAllocation(
		point_line, InteractionMode::Current, {test::kMarey, Projection::Classic, LimitMode::Soft, {}, {}, clip});
}
