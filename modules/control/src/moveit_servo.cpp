#include "tfservo/control/moveit_servo.h"

#include <Eigen/Eigenvalues>

#include <cmath>
#include <limits>

namespace tfservo::control
{
template <int N>
double conditionNumber(const Eigen::Matrix<double, 6, N>& J)
{
	const Matrix6d JJt = J * J.transpose();
	const Vector6d eigenvalues = Eigen::SelfAdjointEigenSolver<Matrix6d>(JJt, Eigen::EigenvaluesOnly).eigenvalues();
	// Ascending; a rank-deficient J can round its zero slightly negative.
	if (!(eigenvalues[0] > 0)) return std::numeric_limits<double>::infinity();
	return std::sqrt(eigenvalues[5] / eigenvalues[0]);
}

double singularityVelocityScale(const MoveitServoParams& p, double kappa, bool leaving)
{
	const double lower = p.lower_singularity_threshold, hard = p.hard_stop_singularity_threshold;
	if (!(kappa < hard)) return 0.0;  // NaN included: halt
	if (kappa <= lower) return 1.0;
	const double upper = leaving ? lower + p.leaving_singularity_threshold_multiplier * (hard - lower) : hard;
	return 1.0 - (kappa - lower) / (upper - lower);
}

template <int N>
std::uint8_t jointsToHalt(
	const JointLimitsTpl<N>& limits, const JointVector<N>& margins, const JointVector<N>& q, const JointVector<N>& qdot,
	double period_s)
{
	std::uint8_t halt = 0;
	for (int i = 0; i < N; ++i)
	{
		const double next = q[i] + period_s * qdot[i];
		const bool toward_min = qdot[i] < 0 && next < limits.q_min[i] + margins[i];
		const bool toward_max = qdot[i] > 0 && next > limits.q_max[i] - margins[i];
		if (toward_min || toward_max) halt |= static_cast<std::uint8_t>(1u << i);
	}
	return halt;
}

template double conditionNumber<6>(const Eigen::Matrix<double, 6, 6>&);
template double conditionNumber<7>(const Eigen::Matrix<double, 6, 7>&);
template std::uint8_t jointsToHalt<6>(
	const JointLimitsTpl<6>&, const JointVector<6>&, const JointVector<6>&, const JointVector<6>&, double);
template std::uint8_t jointsToHalt<7>(
	const JointLimitsTpl<7>&, const JointVector<7>&, const JointVector<7>&, const JointVector<7>&, double);

}  // namespace tfservo::control
