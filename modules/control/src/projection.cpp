#include <tfservo/control/projection.h>

#include <cmath>

namespace tfservo::control
{
double largeProjectionSwitch(double norm_e, const LargeProjectionParams& p)
{
	if (norm_e < p.e0) return 0.0;
	if (norm_e > p.e1) return 1.0;
	return 1.0 / (1.0 + std::exp(-12.0 * (norm_e - p.e0) / (p.e1 - p.e0) + 6.0));
}

bool normProjector(const TaskMatrix& H, const TaskVector& e, Matrix6d& P)
{
	const Vector6d u = H.transpose() * e;
	const double uu = u.squaredNorm();
	// ViSP divides by e^T H H^T e unconditionally: NaN at e = 0.
	if (!(uu > 0.0) || !std::isfinite(uu)) return false;
	P.setIdentity();
	P.noalias() -= (u / uu) * u.transpose();
	return true;
}

double largeProjector(
	const TaskMatrix& H, const TaskVector& e, const Matrix6d& I_WpW,
	const LargeProjectionParams& p, Matrix6d& P)
{
	const double sigma = largeProjectionSwitch(e.norm(), p);
	if (sigma == 0.0 || !normProjector(H, e, P))
	{
		P = I_WpW;
		return 0.0;
	}
	P = sigma * P + (1.0 - sigma) * I_WpW;
	return sigma;
}

}  // namespace tfservo::control
