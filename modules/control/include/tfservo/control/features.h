#pragma once
/// Visual features, their error and interaction matrix L (eq. (1): Pdot = L Tc,
/// Tc = camera twist (v, omega) in the camera frame, v first).
///
/// Conventions (shared with the vision module, see docs/control.md):
/// - normalized image coordinates x = X/Z, y = Y/Z (camera frame);
/// - an image line is x cos(theta) + y sin(theta) = rho, so rho may be
///   negative; the feature is (rho, theta) in this order;
/// - the 3D line lies in the plane A X + B Y + C Z + D = 0 (camera frame,
///   D != 0, i.e. a plane not through the optical centre).

#include <tfservo/core/FeatureVector.h>

#include <Eigen/Core>

#include <array>

namespace tfservo::control
{
/// Up to 8 feature rows, 4 features (FeatureVector.h): the fixed bound
/// keeps every step on the stack.
constexpr int kMaxRows = kMaxFeatureRows;
constexpr int kMaxFeatures = 4;

using Matrix26d = Eigen::Matrix<double, 2, 6>;
/// m x 6 with m <= 8: fixed capacity, no heap allocation.
using TaskMatrix = Eigen::Matrix<double, Eigen::Dynamic, 6, 0, kMaxRows, 6>;
using TaskVector = FeatureVector;
/// H = L J, m x N for a robot with N joints (TaskMatrix when N = 6).
template <int N>
using TaskJacobian = Eigen::Matrix<double, Eigen::Dynamic, N, 0, kMaxRows, N>;

/// Wraps an angle to (-pi, pi].
double wrapAngle(double a);

/// Eq. (23): the point (x, y) at depth Z (m), Z > 0.
Matrix26d pointInteraction(double x, double y, double Z);

/// Espiau, Chaumette, Rives 1992 (the paper's ref. [5]): the line
/// (rho, theta) whose 3D line lies in plane = (A, B, C, D), D != 0.
///   lambda_rho   = (A rho cos(theta) + B rho sin(theta) + C) / D
///   lambda_theta = (A sin(theta) - B cos(theta)) / D
///   L_rho   = [l_r c, l_r s, -l_r rho, (1 + rho^2) s, -(1 + rho^2) c, 0]
///   L_theta = [l_t c, l_t s, -l_t rho, -rho c, -rho s, -1]
Matrix26d lineInteraction(double rho, double theta, const Eigen::Vector4d& plane);

enum class FeatureKind
{
	Point,	///< s = (x, y)
	Line  ///< s = (rho, theta)
};

/// One feature of a task: its current and desired values and the scene's
/// true depth information at the current and at the desired pose (used only
/// when the controller is told to use the true depth).
struct Feature
{
	FeatureKind kind = FeatureKind::Point;
	Eigen::Vector2d s = Eigen::Vector2d::Zero();
	Eigen::Vector2d s_star = Eigen::Vector2d::Zero();
	double Z = 1.0, Z_star = 1.0;  ///< point depth (m)
	Eigen::Vector4d plane{0, 0, 1, -1}, plane_star{0, 0, 1, -1};  ///< line

	static Feature point(const Eigen::Vector2d& xy, const Eigen::Vector2d& xy_star, double Z, double Z_star);
	static Feature line(
		const Eigen::Vector2d& rho_theta, const Eigen::Vector2d& rho_theta_star, const Eigen::Vector4d& plane,
		const Eigen::Vector4d& plane_star);

	/// s - s*, theta wrapped to (-pi, pi] for a line.
	Eigen::Vector2d error() const;
};

/// A visual task: up to kMaxFeatures features of 2 rows each, stacked in the
/// order they were added (e.g. a point and a line: 4 rows).
class Task
{
   public:
	/// Throws std::length_error beyond kMaxFeatures (set-up time only).
	Task& add(const Feature& f);
	void clear() { count_ = 0; }

	int size() const { return count_; }
	int rows() const { return 2 * count_; }
	const Feature& operator[](int i) const { return features_[i]; }
	Feature& operator[](int i) { return features_[i]; }

   private:
	std::array<Feature, kMaxFeatures> features_;
	int count_ = 0;
};

/// P - Pd of the task: each feature's error() (theta wrapped), stacked in
/// the task's order, rows() rows.
void taskError(const Task& task, TaskVector& error);

}  // namespace tfservo::control
