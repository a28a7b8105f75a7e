#pragma once
/// The strategies of the user's own, written outside modules/control
/// (CONTRIBUTING.md, "Add a strategy"), one per kind, each set in the
/// controller's parameters (C++ only, no INI key; null by default, which
/// leaves every result as it was) and named in the records by
/// strategyName(). Each is called once per step: it must not allocate (the
/// Refs bind to the controller's fixed-size vectors without a copy) nor
/// throw (step() never throws); a non-finite result makes the step a
/// numerical_failure with qdot = 0. Any joint count N, every vector of
/// size N.
///
/// - UserCost, ControllerParams::secondary.user_cost: its value is added to
///   h_s of eq. (22), h_s = h_joint + K h_sing + h_user, and goes through
///   the same projection and law as the shipped costs. With any cost of
///   section 3.1 (secondary = none, position, velocity, thresholds) and any
///   projection or limits; refused with a velocity term (secondary =
///   marey), which takes no cost.
/// - UserVelocityTerm, ControllerParams::user_term: its q2 is added to the
///   law's command after eq. (6), as Marey & Chaumette's is
///   (velocity_terms.h), and reported as StepReport::q2. With any cost and
///   projection, limits = soft, moveit_servo or a user policy; refused with
///   secondary = marey (one velocity term) and limits = sns (no term).
/// - UserLimitPolicy, ControllerParams::user_limits: it rewrites the
///   command, the law with its velocity term, in place of limits = soft
///   (limit_policies.h); the rate bound dq_max still follows it, so that
///   the controller never commands beyond the robot's rates. With any
///   secondary word, user cost or term and projection; refused with limits
///   = sns or moveit_servo (one policy).

#include <Eigen/Core>

#include <string>

namespace tfservo::control
{
/// What every user strategy has.
class UserStrategy
{
   public:
	virtual ~UserStrategy() = default;

	/// One word for the run's records: strategyName() appends " + user:",
	/// " + user_term:" or " + user_limits:" and it.
	virtual std::string name() const = 0;
};

class UserCost : public UserStrategy
{
   public:
	/// h at (q, t) for the joint limits [q_min, q_max]; writes g = dh/dq and
	/// d(g)/dt at fixed q, which arrive zero.
	virtual double evaluate(
		const Eigen::Ref<const Eigen::VectorXd>& q, double t, const Eigen::Ref<const Eigen::VectorXd>& q_min,
		const Eigen::Ref<const Eigen::VectorXd>& q_max, Eigen::Ref<Eigen::VectorXd> g,
		Eigen::Ref<Eigen::VectorXd> dg_dt) const noexcept = 0;
};

class UserVelocityTerm : public UserStrategy
{
   public:
	/// Writes the term q2, which arrives zero, at (q, t) for the joint limits
	/// [q_min, q_max], from the projector P (N x N) of the secondary terms
	/// (I - W+W or the large operator) and the law's command qdot of eq. (6).
	virtual void add(
		const Eigen::Ref<const Eigen::VectorXd>& q, double t, const Eigen::Ref<const Eigen::VectorXd>& q_min,
		const Eigen::Ref<const Eigen::VectorXd>& q_max, const Eigen::Ref<const Eigen::MatrixXd>& P,
		const Eigen::Ref<const Eigen::VectorXd>& qdot, Eigen::Ref<Eigen::VectorXd> q2) const noexcept = 0;
};

class UserLimitPolicy : public UserStrategy
{
   public:
	/// Rewrites the command qdot (e.g. scales or clips it) at q for the joint
	/// limits [q_min, q_max], the rate limits dq_max (infinite: none) and the
	/// control period period_s.
	virtual void limit(
		const Eigen::Ref<const Eigen::VectorXd>& q, const Eigen::Ref<const Eigen::VectorXd>& q_min,
		const Eigen::Ref<const Eigen::VectorXd>& q_max, const Eigen::Ref<const Eigen::VectorXd>& dq_max,
		double period_s, Eigen::Ref<Eigen::VectorXd> qdot) const noexcept = 0;
};

}  // namespace tfservo::control
