#include "tfservo/control/moveit_servo.h"

#include <Eigen/Core>

#include <cmath>
#include <limits>

namespace tfservo::control
{
namespace
{
/// det(T - x I) of the symmetric tridiagonal T (diagonal a, squared
/// off-diagonal b2) and its first two derivatives in x, by the three-term
/// recurrence of its leading minors.
struct CharacteristicPolynomial
{
	double p = 1, dp = 0, ddp = 0;
};

CharacteristicPolynomial characteristic(const Vector6d& a, const Eigen::Matrix<double, 5, 1>& b2, double x)
{
	CharacteristicPolynomial previous, current;
	current.p = a[0] - x;
	current.dp = -1;
	for (int k = 1; k < 6; ++k)
	{
		const double d = a[k] - x;
		const CharacteristicPolynomial next{
			d * current.p - b2[k - 1] * previous.p, d * current.dp - current.p - b2[k - 1] * previous.dp,
			d * current.ddp - 2 * current.dp - b2[k - 1] * previous.ddp};
		previous = current;
		current = next;
	}
	return current;
}

/// The tridiagonal form Q^T A Q of the symmetric A by Householder
/// reflections: its diagonal and squared off-diagonal. Written for 6 x 6
/// with fixed loops: half the time of Eigen::Tridiagonalization, which
/// keeps the reflections.
void tridiagonalize(Matrix6d A, Vector6d& diagonal, Eigen::Matrix<double, 5, 1>& off_diagonal_squared)
{
	for (int k = 0; k < 4; ++k)
	{
		// The reflection that maps A(k+1:6, k) onto its first axis.
		double norm2 = 0;
		for (int i = k + 1; i < 6; ++i) norm2 += A(i, k) * A(i, k);
		const double head = A(k + 1, k), rest2 = norm2 - head * head;
		off_diagonal_squared[k] = norm2;
		if (!(rest2 > 0)) continue;	 // the column is reduced already
		const double alpha = head > 0 ? -std::sqrt(norm2) : std::sqrt(norm2);
		Vector6d v = Vector6d::Zero();
		for (int i = k + 1; i < 6; ++i) v[i] = A(i, k);
		v[k + 1] -= alpha;
		const double beta = 2.0 / (rest2 + v[k + 1] * v[k + 1]);
		// A <- H A H on the trailing block, H = I - beta v v^T, as the
		// rank-2 update A - v w^T - w v^T with w = p - (beta/2)(v.p) v.
		Vector6d w = Vector6d::Zero();
		for (int i = k + 1; i < 6; ++i)
		{
			double sum = 0;
			for (int j = k + 1; j < 6; ++j) sum += A(i, j) * v[j];
			w[i] = beta * sum;
		}
		const double correction = 0.5 * beta * v.dot(w);
		w -= correction * v;
		for (int i = k + 1; i < 6; ++i)
			for (int j = k + 1; j < 6; ++j) A(i, j) -= v[i] * w[j] + w[i] * v[j];
	}
	off_diagonal_squared[4] = A(5, 4) * A(5, 4);
	diagonal = A.diagonal();
}

/// The root of T's characteristic polynomial nearest `x` from the side of
/// `x`, by Laguerre's method: for a polynomial whose roots are all real it
/// converges monotonically from outside them, cubically near a simple root.
double laguerreRoot(const Vector6d& a, const Eigen::Matrix<double, 5, 1>& b2, double x)
{
	constexpr double n = 6;
	for (int iteration = 0; iteration < 60; ++iteration)
	{
		const CharacteristicPolynomial c = characteristic(a, b2, x);
		if (c.p == 0) return x;
		const double inverse = 1.0 / c.p;
		const double G = c.dp * inverse, H = G * G - c.ddp * inverse;
		const double root = std::sqrt(std::max(0.0, (n - 1) * (n * H - G * G)));
		const double denominator = G >= 0 ? G + root : G - root;
		if (denominator == 0) return x;
		const double step = n / denominator;
		x -= step;
		// Cubic convergence: a step this small leaves ~1e-30 of x; a
		// tighter test can cycle on rounding.
		if (std::abs(step) <= 1e-10 * std::abs(x)) return x;
	}
	return x;
}
}  // namespace

template <int N>
double conditionNumber(const Eigen::Matrix<double, 6, N>& J)
{
	// kappa(J)^2 is the ratio of JJ^T's extreme eigenvalues. JJ^T is
	// symmetric positive semi-definite: its eigenvalues lie in [0, trace],
	// so Laguerre's method from 0 and from the trace finds exactly those two
	// on its tridiagonal form, without the other four (Eigen's full solver
	// took 1.5 us, this 0.4).
	const Matrix6d JJt = J * J.transpose();
	const double trace = JJt.trace();
	if (!(trace > 0) || !std::isfinite(trace)) return std::numeric_limits<double>::infinity();
	Vector6d a;
	Eigen::Matrix<double, 5, 1> b2;
	tridiagonalize(JJt * (1.0 / trace), a, b2);
	// Gershgorin's bound on lambda_max, closer than the trace: fewer
	// iterations.
	double gershgorin = 0;
	for (int i = 0; i < 6; ++i)
		gershgorin =
			std::max(gershgorin, a[i] + (i > 0 ? std::sqrt(b2[i - 1]) : 0.0) + (i < 5 ? std::sqrt(b2[i]) : 0.0));
	const double smallest = laguerreRoot(a, b2, 0.0), largest = laguerreRoot(a, b2, std::min(gershgorin, 1.0));
	// A rank-deficient J can round its zero slightly negative.
	if (!(smallest > 0)) return std::numeric_limits<double>::infinity();
	return std::sqrt(largest / smallest);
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
