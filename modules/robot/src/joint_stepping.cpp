#include "tfservo/robot/joint_stepping.h"

#include <algorithm>
#include <cmath>

namespace tfservo::robot
{
template <int N>
double saturateVelocity(const JointVector<N>& qdot, const JointVector<N>& dq_max, JointVector<N>& saturated)
{
	double scale = 1.0;
	for (int i = 0; i < qdot.size(); ++i)
	{
		const double a = std::abs(qdot[i]);
		if (a > dq_max[i]) scale = std::min(scale, dq_max[i] / a);
	}
	saturated = scale * qdot;
	return scale;
}

template <int N>
double HardStops::apply(
	const JointLimitsTpl<N>& lim, JointLimitPolicy policy, const JointVector<N>& q_old, JointVector<N>& q_new,
	JointVector<N>& qdot_new, const JointVector<N>& qdot_cmd, double t0, double h, StepReportTpl<N>& report)
{
	const int n = static_cast<int>(q_old.size());
	// Fraction of the interval at which each joint meets its stop.
	std::array<double, kMaxJoints> fraction;
	fraction.fill(2.0);
	double first = 2.0;
	for (int i = 0; i < n; ++i)
	{
		const bool over = q_new[i] > lim.q_max[i] || (q_old[i] >= lim.q_max[i] && qdot_cmd[i] > 0);
		const bool under = q_new[i] < lim.q_min[i] || (q_old[i] <= lim.q_min[i] && qdot_cmd[i] < 0);
		if (!over && !under) continue;
		const double limit = over ? lim.q_max[i] : lim.q_min[i];
		const double travel = q_new[i] - q_old[i];
		fraction[i] = travel != 0 ? std::clamp((limit - q_old[i]) / travel, 0.0, 1.0) : 0.0;
		first = std::min(first, fraction[i]);
	}
	if (first > 1.0) return 1.0;

	auto recordHit = [&](int i) {
		report.hit_mask |= static_cast<std::uint8_t>(1u << i);
		report.hit_time_s[i] = t0 + fraction[i] * h;
	};

	if (policy == JointLimitPolicy::Stop)
	{
		// The controller halts at the first contact: every joint stops where
		// it was then, and the joints that touched sit exactly on their stop.
		const JointVector<N> travel = q_new - q_old;
		q_new = q_old + first * travel;
		for (int i = 0; i < n; ++i)
		{
			if (fraction[i] != first) continue;
			recordHit(i);
			q_new[i] = q_new[i] > lim.middle()[i] ? lim.q_max[i] : lim.q_min[i];
		}
		qdot_new.setZero();
		halted = true;
		return first;
	}
	for (int i = 0; i < n; ++i)
	{
		if (fraction[i] > 1.0) continue;
		recordHit(i);
		const bool at_max = q_new[i] > lim.middle()[i];
		q_new[i] = at_max ? lim.q_max[i] : lim.q_min[i];
		qdot_new[i] = 0;
		held[i] = at_max ? 1 : -1;
	}
	return 1.0;
}

template double saturateVelocity<kGantryJoints>(
	const JointVector<kGantryJoints>&, const JointVector<kGantryJoints>&, JointVector<kGantryJoints>&);
template double HardStops::apply<kGantryJoints>(
	const JointLimitsTpl<kGantryJoints>&, JointLimitPolicy, const JointVector<kGantryJoints>&,
	JointVector<kGantryJoints>&, JointVector<kGantryJoints>&, const JointVector<kGantryJoints>&, double, double,
	StepReportTpl<kGantryJoints>&);
template double saturateVelocity<Eigen::Dynamic>(
	const JointVector<Eigen::Dynamic>&, const JointVector<Eigen::Dynamic>&, JointVector<Eigen::Dynamic>&);
template double HardStops::apply<Eigen::Dynamic>(
	const JointLimitsTpl<Eigen::Dynamic>&, JointLimitPolicy, const JointVector<Eigen::Dynamic>&,
	JointVector<Eigen::Dynamic>&, JointVector<Eigen::Dynamic>&, const JointVector<Eigen::Dynamic>&, double, double,
	StepReportTpl<Eigen::Dynamic>&);

}  // namespace tfservo::robot
