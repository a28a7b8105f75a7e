#include "tfservo/control/secondary.h"

#include <cmath>

namespace tfservo::control
{
template <int N>
CostValueTpl<N>& CostValueTpl<N>::operator+=(const CostValueTpl& o)
{
	h += o.h;
	g += o.g;
	dg_dt += o.dg_dt;
	return *this;
}

template <int N>
CostValueTpl<N> operator*(double k, const CostValueTpl<N>& c)
{
	CostValueTpl<N> r;
	r.h = k * c.h;
	r.g = k * c.g;
	r.dg_dt = k * c.dg_dt;
	return r;
}

template <int N>
CostValueTpl<N> positionCost(const JointLimitsTpl<N>& lim, double beta, const JointsOf<N>& q)
{
	const JointVector<N> d = q - lim.middle();	// q_end of eq. (7)
	const JointVector<N> r = lim.range();
	CostValueTpl<N> c;
	// Eq. (8).
	c.h = 0.5 * beta * (d.array().square() / r.array()).sum();
	// Eq. (9): g in [-beta/2, beta/2] inside the limits, static.
	c.g = beta * (d.array() / r.array()).matrix();
	return c;
}

template <int N>
JointVector<N> velocityReference(const JointLimitsTpl<N>& lim, double alpha, const JointsOf<N>& q0, double t0, double t)
{
	const JointVector<N> q_end = lim.middle();
	// Eq. (11) as corrected (docs/paper-corrections.md C1): the printed exponent carries a
	// stray "+ q_end" in its denominator.
	const Eigen::Array<double, N, 1> decay = (-alpha * (t - t0) / lim.range().array()).exp();
	return ((q0 - q_end).array() * decay).matrix() + q_end;
}

template <int N>
CostValueTpl<N> velocityCost(
	const JointLimitsTpl<N>& lim, double alpha, double beta, const JointsOf<N>& q0, double t0, const JointsOf<N>& q,
	double t)
{
	const JointVector<N> q_star = velocityReference(lim, alpha, q0, t0, t);
	const JointVector<N> d = q - q_star;
	CostValueTpl<N> c;
	c.h = 0.5 * beta * d.squaredNorm();	 // eq. (12)
	c.g = beta * d;	 // eq. (13)
	// Eq. (14) corrected (docs/paper-corrections.md C2): d(g)/dt = -beta dq*/dt and, by
	// eq. (10), dq*/dt = -alpha (q* - q_end) / (q_max - q_min).
	c.dg_dt = (alpha * beta * (q_star - lim.middle()).array() / lim.range().array()).matrix();
	return c;
}

template <int N>
CostValueTpl<N> thresholdCost(const JointLimitsTpl<N>& lim, double beta, double rho, const JointsOf<N>& q)
{
	// Eq. (15).
	const JointVector<N> lo = lim.activationMin(rho), hi = lim.activationMax(rho);
	const JointVector<N> r = lim.range();
	CostValueTpl<N> c;
	for (int i = 0; i < N; ++i)
	{
		// Eq. (17).
		const double s = q[i] > hi[i] ? q[i] - hi[i] : q[i] < lo[i] ? q[i] - lo[i] : 0.0;
		c.h += 0.5 * beta * s * s / r[i];  // eq. (16)
		c.g[i] = beta * s / r[i];  // eq. (18), continuous at the thresholds
	}
	return c;
}

template <int N>
CostValueTpl<N> singularityCost(double det, const JointVector<N>& ddet_dq, double epsilon)
{
	// Eq. (21) with a deterministic sign at det = 0 (docs/paper-corrections.md C4).
	const double sign = det < 0 ? -1.0 : 1.0;
	const double det_sat = std::abs(det) >= epsilon ? det : sign * epsilon;
	CostValueTpl<N> c;
	// Eq. (19) on |det_sat| (docs/paper-corrections.md C3): 1/det is unbounded below for
	// det < 0 and would attract the robot into the singularity.
	c.h = 1.0 / std::abs(det_sat);
	// Eq. (20) with the true derivative of |det| (C4): the
	// saturated determinant is flat inside the band, its own gradient zero.
	c.g = (-sign / (det_sat * det_sat)) * ddet_dq;
	return c;
}

template <int N>
CostValueTpl<N> SecondaryTaskTpl<N>::evaluate(const Vector& q, double t, double det, const Vector& ddet_dq) const
{
	CostValueTpl<N> c;
	switch (p_.joint)
	{
		case JointCost::None: break;
		case JointCost::Position: c = positionCost(lim_, p_.beta, q); break;
		case JointCost::Velocity: c = velocityCost(lim_, p_.alpha, p_.beta, q0_, t0_, q, t); break;
		case JointCost::Thresholds: c = thresholdCost(lim_, p_.beta, p_.rho, q); break;
	}
	// Eq. (22).
	if (p_.singularity_K != 0.0) c += p_.singularity_K * singularityCost<N>(det, ddet_dq, p_.singularity_epsilon);
	if (p_.user_cost)
	{
		// The Refs view these fixed-size vectors: no copy, no allocation.
		CostValueTpl<N> u;
		u.h = p_.user_cost->evaluate(q, t, lim_.q_min, lim_.q_max, u.g, u.dg_dt);
		c += u;
	}
	return c;
}

// The gantry's 6 joints and a 7-joint arm (TaskFunctionControllerTpl).
#define TFSERVO_INSTANTIATE_SECONDARY(N)                                                                             \
	template struct CostValueTpl<N>;                                                                                 \
	template CostValueTpl<N> operator*(double, const CostValueTpl<N>&);                                              \
	template CostValueTpl<N> positionCost(const JointLimitsTpl<N>&, double, const JointsOf<N>&);                     \
	template CostValueTpl<N> velocityCost(                                                                           \
		const JointLimitsTpl<N>&, double, double, const JointsOf<N>&, double, const JointsOf<N>&, double);           \
	template JointVector<N> velocityReference(const JointLimitsTpl<N>&, double, const JointsOf<N>&, double, double); \
	template CostValueTpl<N> thresholdCost(const JointLimitsTpl<N>&, double, double, const JointsOf<N>&);            \
	template CostValueTpl<N> singularityCost(double, const JointVector<N>&, double);                                 \
	template class SecondaryTaskTpl<N>;
TFSERVO_INSTANTIATE_SECONDARY(6)
TFSERVO_INSTANTIATE_SECONDARY(7)
#undef TFSERVO_INSTANTIATE_SECONDARY

}  // namespace tfservo::control
