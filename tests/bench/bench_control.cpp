/// One controller step (eq. 2-6 with thresholds + singularity avoidance) for
/// a point task (2 x 6) and a point + line task (4 x 6), and ViSP's vpServo
/// on identical inputs; the same step with the strategies after the paper
/// (large projection operator, Marey's joint-limit avoidance, SNS) next to
/// ViSP's calls for the first two, and for a 7-joint robot
/// (tests/control/seven_joints.h: J 6 x 7, TaskFunctionControllerTpl<7>);
/// the input check that begins every step, alone.

#include <tfservo/control/TaskFunctionController.h>
#include <tfservo/robot/GantryOptions.h>
#include <tfservo/robot/afma6_closed_form.h>

#include <benchmark/benchmark.h>

#include "../control/seven_joints.h"
#include "alloc_counter.h"

#ifdef TFSERVO_HAVE_VISP
#include "../control/visp_peer.h"
#endif

using namespace tfservo;
using namespace tfservo::control;

namespace
{
template <int N = kDefaultJoints>
struct Inputs
{
	Task task;
	RobotStateTpl<N> robot;
	ControllerParamsTpl<N> params;
	JointLimitsTpl<N> limits;
};

/// The strategies after the paper: projection, joint-limit avoidance (a
/// cost or a velocity term), limits.
struct Strategy
{
	Projection projection = Projection::Classic;
	JointLimitAvoidance avoidance = {JointCost::Thresholds};
	LimitMode limits = LimitMode::Soft;
};
using control::test::kMarey;

/// The gantry at its start, or the 7-joint robot there with its 7th joint
/// at 0.3 rad.
template <int N = kDefaultJoints>
Inputs<N> makeInputs(bool with_line, bool kalman, Strategy s = {})
{
	Inputs<N> in;
	const robot::GantryOptions ro;
	if constexpr (N == kDefaultJoints)
		in.limits = ro.limits;
	else
		in.limits = control::test::limitsOf<N>();
	in.robot.q.setConstant(0.3);
	in.robot.q.template head<6>() = ro.q_init;
	in.robot.J = control::test::cameraJacobian<N>(in.robot.q);
	in.robot.det_J = robot::afma6::jacobianDeterminant(in.robot.q.template head<6>());
	in.robot.ddet_dq = JointVector<N>::Unit(4) * -std::sin(in.robot.q[4]);
	in.task.add(Feature::point({0.2, -0.1}, {0, 0}, 1.0, 1.0));
	if (with_line) in.task.add(Feature::line({0.1, 0.3}, {0, M_PI / 2}, {0, 0.2, 1, -1}, {0, 0, 1, -1}));
	in.params.interaction = InteractionMode::Current;
	in.params.depth_source = DepthSource::True;
	in.params.secondary.singularity_K = 0.0005;
	in.params.target_motion = kalman ? TargetMotion::Kalman : TargetMotion::None;
	in.params.projection = s.projection;
	in.params.setJointLimitAvoidance(s.avoidance);
	in.params.limits = s.limits;
	return in;
}

/// Times c.step on the same inputs, counting its allocations; returns the
/// last step's report.
template <int N>
const StepReportTpl<N>& timeSteps(benchmark::State& st, TaskFunctionControllerTpl<N>& c, Inputs<N>& in)
{
	c.reset(in.robot.q, 0.0);
	double t = 0;
	bench::AllocationMeter allocs(st);
	allocs.start();
	for (auto _ : st)
	{
		benchmark::DoNotOptimize(in.robot);
		const auto& r = c.step(in.task, in.robot, t += 0.04);
		benchmark::DoNotOptimize(r.qdot);
	}
	allocs.stop();
	return c.report();
}

void BM_ControllerStep(benchmark::State& st, bool with_line, bool kalman)
{
	Inputs<> in = makeInputs(with_line, kalman);
	TaskFunctionController c(in.params, in.limits);
	timeSteps(st, c, in);
}
BENCHMARK_CAPTURE(BM_ControllerStep, point, false, false);
BENCHMARK_CAPTURE(BM_ControllerStep, point_line, true, false);
BENCHMARK_CAPTURE(BM_ControllerStep, point_kalman, false, true);
BENCHMARK_CAPTURE(BM_ControllerStep, point_line_kalman, true, true);

/// The input check that every step above begins with (docs/control.md,
/// "What step() guarantees"): its share of BM_ControllerStep.
void BM_StepInputCheck(benchmark::State& st, bool with_line)
{
	Inputs<> in = makeInputs(with_line, false);
	const TaskFunctionController c(in.params, in.limits);
	for (auto _ : st)
	{
		benchmark::DoNotOptimize(in.robot);
		benchmark::DoNotOptimize(c.invalidInput(in.task, in.robot, 0.04));
	}
}
BENCHMARK_CAPTURE(BM_StepInputCheck, point, false);
BENCHMARK_CAPTURE(BM_StepInputCheck, point_line, true);

/// The step with a strategy after the paper; for limits = sns, `dq_max`
/// bounds every axis (tiny: SNS saturates joints until A W loses rank and
/// scales the task, its worst case). Counters: sigma of the large
/// operator, SNS's task scale and the saturated joints of its answer.
template <int N = kDefaultJoints>
void BM_StrategyStep(benchmark::State& st, bool with_line, Strategy s, double dq_max)
{
	Inputs<N> in = makeInputs<N>(with_line, false, s);
	MotionBoundsTpl<N> bounds;
	bounds.dq_max.setConstant(dq_max);
	TaskFunctionControllerTpl<N> c(in.params, in.limits, {}, bounds);
	const auto& r = timeSteps(st, c, in);
	st.counters["sigma"] = r.sigma;
	st.counters["task_scale"] = r.task_scale;
	int saturated = 0;
	for (int i = 0; i < N; ++i) saturated += (r.saturated >> i) & 1;
	st.counters["saturated"] = saturated;
	// SNS stops early only when a saturation set makes the task exact: a
	// scale below 1 means it saturated joints until A W lost rank.
	if (s.limits == LimitMode::Sns && !(r.task_scale < 1)) st.SkipWithError("SNS did not scale the task");
	if (s.avoidance == kMarey && r.q2.isZero()) st.SkipWithError("Marey's q2 is zero");
}
constexpr double kFree = std::numeric_limits<double>::infinity();
BENCHMARK_CAPTURE(BM_StrategyStep, point_large, false, Strategy{Projection::Large}, kFree);
BENCHMARK_CAPTURE(BM_StrategyStep, point_line_large, true, Strategy{Projection::Large}, kFree);
BENCHMARK_CAPTURE(BM_StrategyStep, point_marey, false, Strategy{Projection::Large, kMarey}, kFree);
BENCHMARK_CAPTURE(BM_StrategyStep, point_line_marey, true, Strategy{Projection::Large, kMarey}, kFree);
// MoveIt Servo's rules beside the paper's step (BM_ControllerStep).
BENCHMARK_CAPTURE(
	BM_StrategyStep, point_moveit_servo, false,
	Strategy{Projection::Classic, {JointCost::None}, LimitMode::MoveitServo}, kFree);
BENCHMARK_CAPTURE(
	BM_StrategyStep, point_line_moveit_servo, true,
	Strategy{Projection::Classic, {JointCost::None}, LimitMode::MoveitServo}, kFree);
BENCHMARK_CAPTURE(
	BM_StrategyStep, point_sns_saturate_all, false,
	Strategy{Projection::Classic, {JointCost::Thresholds}, LimitMode::Sns}, 1e-4);
BENCHMARK_CAPTURE(
	BM_StrategyStep, point_line_sns_saturate_all, true,
	Strategy{Projection::Classic, {JointCost::Thresholds}, LimitMode::Sns}, 1e-4);
// 7 joints: the paper's law, then the strategies.
void BM_SevenJointStep(benchmark::State& st, bool with_line, Strategy s, double dq_max)
{
	BM_StrategyStep<7>(st, with_line, s, dq_max);
}
BENCHMARK_CAPTURE(BM_SevenJointStep, point, false, Strategy{}, kFree);
BENCHMARK_CAPTURE(BM_SevenJointStep, point_line, true, Strategy{}, kFree);
BENCHMARK_CAPTURE(BM_SevenJointStep, point_line_marey, true, Strategy{Projection::Large, kMarey}, kFree);
BENCHMARK_CAPTURE(
	BM_SevenJointStep, point_line_sns_saturate_all, true,
	Strategy{Projection::Classic, {JointCost::Thresholds}, LimitMode::Sns}, 1e-4);

#ifdef TFSERVO_HAVE_VISP
/// vpServo with the same H (cVe = I, eJe = J), the same L (current, true
/// depth) and our secondary cost fed as e2, de2dt: the ViSP way of writing
/// the same step. The cost function is evaluated outside ViSP, as the
/// caller would have to.
void BM_ViSPServoStep(benchmark::State& st, bool with_line)
{
	Inputs<> in = makeInputs(with_line, false);
	const SecondaryTask sec(in.params.secondary, in.limits);
	const vpMatrix eJe = control::test::toVisp(in.robot.J);
	control::test::ViSPServo peer(in.task, in.params, in.robot.J);
	vpServo& servo = peer.servo;
	vpColVector e2(6), de2dt(6);
	bench::AllocationMeter allocs(st);
	allocs.start();
	for (auto _ : st)
	{
		servo.set_eJe(eJe);
		const CostValue c = sec.evaluate(in.robot.q, 0.0, in.robot.det_J, in.robot.ddet_dq);
		for (int i = 0; i < 6; ++i)
		{
			e2[i] = c.g[i];
			de2dt[i] = -c.dg_dt[i];
		}
		vpColVector v = servo.computeControlLaw();
		v += servo.secondaryTask(e2, de2dt);
		benchmark::DoNotOptimize(v.data);
	}
	allocs.stop();
}
BENCHMARK_CAPTURE(BM_ViSPServoStep, point, false);
BENCHMARK_CAPTURE(BM_ViSPServoStep, point_line, true);

/// ViSP's calls for the same strategies: the large operator
/// (computeControlLaw() + secondaryTask(e2, de2dt, true), our cost as e2,
/// de2dt), and Marey's avoidance (computeControlLaw(), then
/// secondaryTaskJointLimitAvoidance(q, dq, qmin, qmax, rho, rho1,
/// lambda_tune) with dq the primary velocity, as ViSP's examples).
void BM_ViSPStrategyStep(benchmark::State& st, bool with_line, JointLimitAvoidance avoidance)
{
	Inputs<> in = makeInputs(with_line, false, {Projection::Large, avoidance});
	const SecondaryTask sec(in.params.secondary, in.limits);
	const vpMatrix eJe = control::test::toVisp(in.robot.J);
	control::test::ViSPServo peer(in.task, in.params, in.robot.J);
	vpServo& servo = peer.servo;
	const vpColVector q = control::test::toVisp(in.robot.q);
	const vpColVector qmin = control::test::toVisp(in.limits.q_min), qmax = control::test::toVisp(in.limits.q_max);
	vpColVector e2(6), de2dt(6);
	const MareyParams& m = in.params.marey;
	bench::AllocationMeter allocs(st);
	allocs.start();
	for (auto _ : st)
	{
		servo.set_eJe(eJe);
		vpColVector v = servo.computeControlLaw();
		if (avoidance == kMarey)
			v += servo.secondaryTaskJointLimitAvoidance(q, v, qmin, qmax, m.rho, m.rho1, m.lambda_tune);
		else
		{
			const CostValue c = sec.evaluate(in.robot.q, 0.0, in.robot.det_J, in.robot.ddet_dq);
			for (int i = 0; i < 6; ++i)
			{
				e2[i] = c.g[i];
				de2dt[i] = -c.dg_dt[i];
			}
			v += servo.secondaryTask(e2, de2dt, true);
		}
		benchmark::DoNotOptimize(v.data);
	}
	allocs.stop();
}
BENCHMARK_CAPTURE(BM_ViSPStrategyStep, point_large, false, JointLimitAvoidance{JointCost::Thresholds});
BENCHMARK_CAPTURE(BM_ViSPStrategyStep, point_line_large, true, JointLimitAvoidance{JointCost::Thresholds});
BENCHMARK_CAPTURE(BM_ViSPStrategyStep, point_marey, false, kMarey);
BENCHMARK_CAPTURE(BM_ViSPStrategyStep, point_line_marey, true, kMarey);
#endif

}  // namespace
