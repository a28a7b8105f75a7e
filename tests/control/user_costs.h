#pragma once
/// Test-only user costs (CONTRIBUTING.md, "Add a strategy", a cost of the
/// user's own): written outside modules/control against user_strategy.h alone,
/// as a researcher would. Shared by test_user_cost.cpp and test_no_alloc.cpp.

#include <tfservo/control/user_strategy.h>

#include <cmath>
#include <limits>
#include <string>
#include <utility>

namespace tfservo::control::test
{
/// A static cost summed over the joints, h = sum h_i(q_i), g_i = dh_i/dq_i:
/// Term::kName and Term::at(beta, q_i, q_min_i, q_max_i) = {h_i, g_i}.
template <class Term>
class PerJointUserCost : public UserCost
{
   public:
	explicit PerJointUserCost(double beta) : beta_(beta) {}
	std::string name() const override { return Term::kName; }
	double evaluate(
		const Eigen::Ref<const Eigen::VectorXd>& q, double /*t*/, const Eigen::Ref<const Eigen::VectorXd>& q_min,
		const Eigen::Ref<const Eigen::VectorXd>& q_max, Eigen::Ref<Eigen::VectorXd> g,
		Eigen::Ref<Eigen::VectorXd> /*dg_dt*/) const noexcept override
	{
		double h = 0.0;
		for (Eigen::Index i = 0; i < q.size(); ++i)
		{
			const auto [h_i, g_i] = Term::at(beta_, q[i], q_min[i], q_max[i]);
			h += h_i;
			g[i] = g_i;
		}
		return h;
	}

   private:
	double beta_;
};

/// Eq. (7)-(9) re-derived: h_i = beta/2 (q_i - q_mid_i)^2 / (q_max_i -
/// q_min_i), g_i = beta (q_i - q_mid_i) / (q_max_i - q_min_i).
struct PositionTerm
{
	static constexpr const char* kName = "position_again";
	static std::pair<double, double> at(double beta, double q, double lo, double hi)
	{
		const double d = q - 0.5 * (lo + hi), r = hi - lo;
		return {0.5 * beta * d * d / r, beta * d / r};
	}
};
using PositionUserCost = PerJointUserCost<PositionTerm>;

/// No re-derivation: a log barrier, h_i = -beta [ln((q_i - q_min_i)/r_i) +
/// ln((q_max_i - q_i)/r_i)], unbounded at either limit, so that g_i =
/// beta (1/(q_max_i - q_i) - 1/(q_i - q_min_i)) grows without bound near
/// one. Not finite outside the limits.
struct BarrierTerm
{
	static constexpr const char* kName = "barrier";
	static std::pair<double, double> at(double beta, double q, double lo, double hi)
	{
		const double below = q - lo, above = hi - q, r = hi - lo;
		return {-beta * (std::log(below / r) + std::log(above / r)), beta * (1.0 / above - 1.0 / below)};
	}
};
using BarrierUserCost = PerJointUserCost<BarrierTerm>;

/// A broken cost: NaN in h, g or d(g)/dt (which = 0, 1, 2), or inf in
/// d(g)/dt (which = 3).
class BrokenUserCost : public UserCost
{
   public:
	explicit BrokenUserCost(int which) : which_(which) {}
	std::string name() const override { return "broken"; }
	double evaluate(
		const Eigen::Ref<const Eigen::VectorXd>& /*q*/, double /*t*/,
		const Eigen::Ref<const Eigen::VectorXd>& /*q_min*/, const Eigen::Ref<const Eigen::VectorXd>& /*q_max*/,
		Eigen::Ref<Eigen::VectorXd> g, Eigen::Ref<Eigen::VectorXd> dg_dt) const noexcept override
	{
		const double nan = std::numeric_limits<double>::quiet_NaN();
		if (which_ == 1) g[g.size() - 1] = nan;
		if (which_ == 2) dg_dt[0] = nan;
		if (which_ == 3) dg_dt[0] = std::numeric_limits<double>::infinity();
		return which_ == 0 ? nan : 0.0;
	}

   private:
	int which_;
};

}  // namespace tfservo::control::test
