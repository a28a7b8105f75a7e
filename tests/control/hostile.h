#pragma once
/// Controller problems read from bytes, as a hostile caller would pose them
/// (NaN, Inf, 1e+-300, zero and denormal values among plausible ones, every
/// strategy, N = 6 and 7), and the check of step()'s contract on them
/// (docs/control.md, "What step() guarantees"). Shared by the libFuzzer
/// target (tests/fuzz/fuzz_controller.cpp) and the property test
/// (test_contract.cpp), so that both try the same space.

#include <tfservo/control/TaskFunctionController.h>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <optional>
#include <stdexcept>
#include <string>

namespace tfservo::control::test
{
/// Reads bytes in order; past the end, zeros.
class ByteSource
{
   public:
	ByteSource(const std::uint8_t* data, std::size_t size) : data_(data), size_(size) {}

	std::uint8_t byte() { return pos_ < size_ ? data_[pos_++] : 0; }

	/// A value in [lo, hi], or about one time in 16 one of the values that
	/// break arithmetic.
	double value(double lo, double hi)
	{
		const std::uint8_t kind = byte();
		if (kind >= 240) return hostile(kind - 240);
		const double u = (byte() * 256.0 + byte()) / 65535.0;
		return lo + u * (hi - lo);
	}

	/// One of the values that break arithmetic.
	static double hostile(int which)
	{
		constexpr double values[] = {
			std::numeric_limits<double>::quiet_NaN(),
			std::numeric_limits<double>::infinity(),
			-std::numeric_limits<double>::infinity(),
			1e300,
			-1e300,
			0.0,
			-0.0,
			1e-300,
			-1e-300,
			std::numeric_limits<double>::max(),
			std::numeric_limits<double>::denorm_min(),
			1e150,
			-1e150,
			1e-150,
			1e8,
			-1e8};
		return values[which % 16];
	}

   private:
	const std::uint8_t* data_;
	std::size_t size_;
	std::size_t pos_ = 0;
};

template <int N>
struct HostileCase
{
	ControllerParamsTpl<N> params;
	JointLimitsTpl<N> limits;
	KalmanParams kalman;
	MotionBoundsTpl<N> bounds;
	Task task;
	RobotStateTpl<N> robot;
	double t = 0.0;
};

/// The parameter unless the byte says to replace it.
inline double maybe(ByteSource& in, double v, double lo, double hi) { return in.byte() < 224 ? v : in.value(lo, hi); }

template <int N>
HostileCase<N> hostileCase(ByteSource& in)
{
	HostileCase<N> c;
	auto& p = c.params;
	p.setJointLimitAvoidance(enumNames(JointLimitAvoidance{})[in.byte() % 5].value);
	p.projection = in.byte() % 2 ? Projection::Large : Projection::Classic;
	p.limits = static_cast<LimitMode>(in.byte() % 3);
	p.marey.variant = static_cast<MareyVariant>(in.byte() % 3);
	p.moveit.lower_singularity_threshold = maybe(in, p.moveit.lower_singularity_threshold, -1, 40);
	p.moveit.halt_all_joints = in.byte() % 2 == 0;
	p.gain = in.byte() % 2 ? GainMode::Adaptive : GainMode::Constant;
	p.interaction = static_cast<InteractionMode>(in.byte() % 3);
	p.depth_source = in.byte() % 2 ? DepthSource::True : DepthSource::Config;
	p.target_motion = in.byte() % 2 ? TargetMotion::Kalman : TargetMotion::None;
	p.lambda = maybe(in, p.lambda, -1, 10);
	p.depth_m = maybe(in, p.depth_m, -1, 5);
	p.secondary.beta = maybe(in, p.secondary.beta, -1, 10);
	p.secondary.rho = maybe(in, p.secondary.rho, -0.1, 0.6);
	p.secondary.singularity_K = in.byte() % 2 ? in.value(0, 1) : 0.0;
	p.secondary.singularity_epsilon = maybe(in, p.secondary.singularity_epsilon, -0.1, 1);
	p.rank_threshold = maybe(in, p.rank_threshold, -0.1, 1.1);
	for (int i = 0; i < N; ++i)
	{
		p.sns.ddq_max[i] = maybe(in, p.sns.ddq_max[i], -1, 10);
		c.limits.q_min[i] = in.value(-3, 0);
		c.limits.q_max[i] = c.limits.q_min[i] + in.value(-0.1, 3);
		c.bounds.dq_max[i] = in.byte() % 4 ? in.value(0.01, 2) : std::numeric_limits<double>::infinity();
	}
	c.bounds.period_s = maybe(in, c.bounds.period_s, -0.1, 0.1);

	const int features = 1 + in.byte() % kMaxFeatures;
	for (int k = 0; k < features; ++k)
	{
		const Eigen::Vector2d s(in.value(-1, 1), in.value(-1, 1)), s_star(in.value(-1, 1), in.value(-1, 1));
		if (in.byte() % 2)
			c.task.add(Feature::point(s, s_star, in.value(-0.5, 3), in.value(-0.5, 3)));
		else
		{
			const Eigen::Vector4d plane(in.value(-1, 1), in.value(-1, 1), in.value(-1, 1), in.value(-3, 0.5));
			c.task.add(Feature::line(s, s_star, plane, plane));
		}
	}
	for (int i = 0; i < N; ++i)
	{
		const double range = c.limits.q_max[i] - c.limits.q_min[i];
		c.robot.q[i] = in.value(c.limits.q_min[i] - range, c.limits.q_max[i] + range);
		c.robot.qdot[i] = in.value(-1, 1);
		c.robot.ddet_dq[i] = in.value(-1, 1);
		for (int r = 0; r < 6; ++r) c.robot.J(r, i) = in.value(-2, 2);
	}
	c.robot.det_J = in.value(-1, 1);
	c.t = in.value(0, 10);
	return c;
}

/// Runs `steps` steps of the case (time advancing by the period, q by
/// qdot T) and returns how the contract was broken, or nothing. A parameter
/// out of range must throw std::invalid_argument at construction, nothing
/// else; every step must return finite rates within dq_max (or, with no
/// limit, kMaxJointRate) with status ok, or zero rates with another status
/// and a reason.
template <int N>
std::optional<std::string> contractViolation(HostileCase<N> c, int steps, int* ok_steps = nullptr)
{
	std::optional<TaskFunctionControllerTpl<N>> controller;
	try
	{
		controller.emplace(c.params, c.limits, c.kalman, c.bounds);
	}
	catch (const std::invalid_argument&)
	{
		return std::nullopt;
	}
	for (int k = 0; k < steps; ++k)
	{
		const StepReportTpl<N>& r = controller->step(c.task, c.robot, c.t);
		if (r.status == StepStatus::Ok)
		{
			if (!r.qdot.allFinite()) return "status ok with a non-finite qdot";
			for (int i = 0; i < N; ++i)
			{
				const double bound = std::isinf(c.bounds.dq_max[i]) ? kMaxJointRate : c.bounds.dq_max[i];
				if (std::abs(r.qdot[i]) > bound * (1 + 1e-12))
					return "status ok with |qdot[" + std::to_string(i) + "]| = " + std::to_string(r.qdot[i]) +
						   " beyond " + std::to_string(bound);
			}
			if (ok_steps) ++*ok_steps;
		}
		else
		{
			if (!(r.qdot.array() == 0.0).all()) return std::string("a failed step with non-zero rates");
			if (std::strlen(r.failure) == 0) return std::string("a failed step without a reason");
		}
		c.robot.qdot = r.qdot;
		c.robot.q += r.qdot * c.bounds.period_s;
		c.t += c.bounds.period_s;
	}
	return std::nullopt;
}

}  // namespace tfservo::control::test
