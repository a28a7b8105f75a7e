#pragma once
/// A secondary cost of the user's own, written outside modules/control
/// (CONTRIBUTING.md, "Add a strategy"): set as
/// ControllerParams::secondary.user_cost (C++ only, no INI key), its value
/// is added to h_s of eq. (22), h_s = h_joint + K h_sing + h_user, and goes
/// through the same projection and law as the shipped costs.
///
/// With any cost of section 3.1 (secondary = none, position, velocity,
/// thresholds) and any projection or limits; refused with a velocity term
/// (secondary = marey), which takes no cost.

#include <Eigen/Core>

#include <string>

namespace tfservo::control
{
class UserCost
{
   public:
	virtual ~UserCost() = default;

	/// One word for the run's records: strategyName() appends
	/// " + user:<name>".
	virtual std::string name() const = 0;

	/// h at (q, t) for the joint limits [q_min, q_max] (any joint count N,
	/// every vector of size N); writes g = dh/dq and d(g)/dt at fixed q,
	/// which arrive zero. Called once per step: it must not allocate (the
	/// Refs bind to the controller's fixed-size vectors without a copy) nor
	/// throw (step() never throws). A non-finite result makes the step a
	/// numerical_failure with qdot = 0.
	virtual double evaluate(
		const Eigen::Ref<const Eigen::VectorXd>& q, double t, const Eigen::Ref<const Eigen::VectorXd>& q_min,
		const Eigen::Ref<const Eigen::VectorXd>& q_max, Eigen::Ref<Eigen::VectorXd> g,
		Eigen::Ref<Eigen::VectorXd> dg_dt) const noexcept = 0;
};

}  // namespace tfservo::control
