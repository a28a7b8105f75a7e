#include "tfservo/control/features.h"

#include <cmath>
#include <stdexcept>
#include <string>

namespace tfservo::control
{
double wrapAngle(double a)
{
	// remainder() gives [-pi, pi]; the half-open interval needs -pi -> pi.
	const double w = std::remainder(a, 2.0 * M_PI);
	return w <= -M_PI ? w + 2.0 * M_PI : w;
}

Matrix26d pointInteraction(double x, double y, double Z)
{
	const double iz = 1.0 / Z;
	Matrix26d L;
	// Eq. (23).
	L << -iz, 0, x * iz, x * y, -(1 + x * x), y,  //
		0, -iz, y * iz, 1 + y * y, -x * y, -x;
	return L;
}

Matrix26d lineInteraction(double rho, double theta, const Eigen::Vector4d& plane)
{
	const double A = plane[0], B = plane[1], C = plane[2], D = plane[3];
	const double c = std::cos(theta), s = std::sin(theta);
	// 1/Z along the image line is affine in the abscissa u along the line:
	// 1/Z = -(A x + B y + C) / D with (x, y) = rho (c, s) + u (-s, c); its
	// constant part drives rho, its slope drives theta (ref. [5]).
	const double l_rho = (A * rho * c + B * rho * s + C) / D;
	const double l_theta = (A * s - B * c) / D;
	const double r2 = 1 + rho * rho;
	Matrix26d L;
	L << l_rho * c, l_rho * s, -l_rho * rho, r2 * s, -r2 * c, 0,  //
		l_theta * c, l_theta * s, -l_theta * rho, -rho * c, -rho * s, -1;
	return L;
}

Feature Feature::point(const Eigen::Vector2d& xy, const Eigen::Vector2d& xy_star, double Z, double Z_star)
{
	return {FeatureKind::Point, xy, xy_star, Z, Z_star};
}

Feature Feature::line(
	const Eigen::Vector2d& rho_theta, const Eigen::Vector2d& rho_theta_star, const Eigen::Vector4d& plane,
	const Eigen::Vector4d& plane_star)
{
	// A line has no depth: Z and Z_star keep their defaults.
	return {FeatureKind::Line, rho_theta, rho_theta_star, 1.0, 1.0, plane, plane_star};
}

Eigen::Vector2d Feature::error() const
{
	Eigen::Vector2d e = s - s_star;
	if (kind == FeatureKind::Line) e[1] = wrapAngle(e[1]);
	return e;
}

Task& Task::add(const Feature& f)
{
	if (count_ >= kMaxFeatures)
		throw std::length_error("tfservo::control::Task holds at most " + std::to_string(kMaxFeatures) + " features");
	features_[count_++] = f;
	return *this;
}

void taskError(const Task& task, TaskVector& error)
{
	error.resize(task.rows());
	for (int i = 0; i < task.size(); ++i) error.segment<2>(2 * i) = task[i].error();
}

}  // namespace tfservo::control
