#include "tfservo/control/marey.h"

#include <cmath>
#include <limits>

namespace tfservo::control
{
namespace
{
/// The large projection operator's sigmoid over the transition zone, d = 0
/// at q_l0 and 1 at q_l1.
double sigmoid(double d) { return 1.0 / (1.0 + std::exp(-12.0 * d + 6.0)); }

/// lambda_l and the ratio b the term of a joint `depth` past q_l0 (in
/// units of the transition zone's width) is scaled by, given its b; a
/// lambda_l of 0 for a joint the variant does not activate.
struct MareyGain
{
	double lambda_l = 0, b = 0;
};

MareyGain mareyGain(MareyVariant variant, double depth, double b)
{
	switch (variant)
	{
		case MareyVariant::Visp35:
			// NaN or infinite b (P_ii = 0) is not < 1: not activated either.
			if (!(b < 1.0)) return {};
			return {depth > 1.0 ? 1.0 : sigmoid(depth), b};
		case MareyVariant::Visp2026:
			return depth > 1.0 ? MareyGain{1.0, b} : MareyGain{sigmoid(depth), std::min(b, 1.0)};
		case MareyVariant::Continuous: break;
	}
	if (depth >= 1.0) return {1.0, b};
	// The sigmoid rescaled to go from 0 at q_l0 to 1 at q_l1, and b blended
	// from min(b, 1) to b with the same weight: both rise monotonically, so
	// their product does, from 0 to b, whatever b.
	const double weight = (sigmoid(depth) - sigmoid(0.0)) / (sigmoid(1.0) - sigmoid(0.0));
	const double bounded = std::min(b, 1.0);
	return {weight, bounded + weight * (b - bounded)};
}
}  // namespace

template <int N>
JointVector<N> mareyJointLimitAvoidance(
	const JointLimitsTpl<N>& lim, const MareyParams& p, const JointMatrix<N>& P, const JointsOf<N>& q,
	const JointsOf<N>& dq1)
{
	JointVector<N> q2 = JointVector<N>::Zero();
	for (int i = 0; i < N; ++i)
	{
		const double r = lim.q_max[i] - lim.q_min[i];
		// A joint without limits has nothing to avoid.
		if (!std::isfinite(r)) continue;
		const double l0_min = lim.q_min[i] + p.rho * r;
		const double l0_max = lim.q_max[i] - p.rho * r;
		const double width = p.rho * p.rho1 * r;  // from q_l0 to q_l1
		double sign, depth;	 // g_i = sign e_i; depth past q_l0 over width
		if (q[i] > l0_max)
		{
			sign = 1.0;
			depth = (q[i] - l0_max) / width;
		}
		else if (q[i] < l0_min)
		{
			sign = -1.0;
			depth = (l0_min - q[i]) / width;
		}
		else
			continue;
		// (P g_i)_i = sign P_ii. Where it vanishes b is 1 (ViSP since 2026),
		// not the NaN or infinity of the division (ViSP 3.5).
		const double Pii = std::abs(P(i, i));
		const bool degenerate =
			p.variant != MareyVariant::Visp35 && !(Pii >= 10 * std::numeric_limits<double>::epsilon());
		const double b = degenerate ? 1.0 : std::abs(dq1[i]) / Pii;
		const MareyGain g = mareyGain(p.variant, depth, b);
		if (g.lambda_l == 0.0) continue;
		q2 -= (g.lambda_l * (1.0 + p.lambda_tune) * g.b * sign) * P.col(i);
	}
	return q2;
}

// The gantry's 6 joints and a 7-joint arm (TaskFunctionControllerTpl).
template JointVector<6> mareyJointLimitAvoidance(
	const JointLimitsTpl<6>&, const MareyParams&, const JointMatrix<6>&, const JointVector<6>&, const JointVector<6>&);
template JointVector<7> mareyJointLimitAvoidance(
	const JointLimitsTpl<7>&, const MareyParams&, const JointMatrix<7>&, const JointVector<7>&, const JointVector<7>&);

}  // namespace tfservo::control
