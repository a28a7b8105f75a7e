#pragma once
/// Test-only velocity terms and limit policies of the user's own
/// (CONTRIBUTING.md, "Add a strategy"): written outside modules/control
/// against user_strategy.h alone, as a
/// researcher would. Shared by test_user_strategies.cpp and test_no_alloc.cpp.

#include <tfservo/control/user_strategy.h>

#include <algorithm>
#include <limits>
#include <string>

namespace tfservo::control::test
{
/// A projected pull to mid-range, q2 = -k P (q - q_mid), q_mid = (q_min +
/// q_max) / 2: in Ker H when P is I - W+W, so that the task does not see it.
class MidRangePullTerm : public UserVelocityTerm
{
   public:
	explicit MidRangePullTerm(double k) : k_(k) {}
	std::string name() const override { return "mid_pull"; }
	void add(
		const Eigen::Ref<const Eigen::VectorXd>& q, double /*t*/, const Eigen::Ref<const Eigen::VectorXd>& q_min,
		const Eigen::Ref<const Eigen::VectorXd>& q_max, const Eigen::Ref<const Eigen::MatrixXd>& P,
		const Eigen::Ref<const Eigen::VectorXd>& /*qdot*/, Eigen::Ref<Eigen::VectorXd> q2) const noexcept override
	{
		// By the element: a product with a dynamic-size expression would
		// allocate its temporary.
		for (Eigen::Index j = 0; j < q.size(); ++j)
		{
			const double d = q[j] - 0.5 * (q_min[j] + q_max[j]);
			for (Eigen::Index i = 0; i < q.size(); ++i) q2[i] -= k_ * P(i, j) * d;
		}
	}

   private:
	double k_;
};

/// Each joint's rate clipped so that q + qdot period_s stays within
/// [q_min + margin, q_max - margin] (back toward it from outside).
class MarginClipPolicy : public UserLimitPolicy
{
   public:
	explicit MarginClipPolicy(double margin) : margin_(margin) {}
	std::string name() const override { return "margin_clip"; }
	void limit(
		const Eigen::Ref<const Eigen::VectorXd>& q, const Eigen::Ref<const Eigen::VectorXd>& q_min,
		const Eigen::Ref<const Eigen::VectorXd>& q_max, const Eigen::Ref<const Eigen::VectorXd>& /*dq_max*/,
		double period_s, Eigen::Ref<Eigen::VectorXd> qdot) const noexcept override
	{
		for (Eigen::Index i = 0; i < q.size(); ++i)
			qdot[i] =
				std::clamp(qdot[i], (q_min[i] + margin_ - q[i]) / period_s, (q_max[i] - margin_ - q[i]) / period_s);
	}

   private:
	double margin_;
};

/// A broken term and policy, which write brokenValue(which) on joint 0:
/// NaN (which = 0), inf (1) or 1e300 (2).
class BrokenUserParts : public UserVelocityTerm, public UserLimitPolicy
{
   public:
	explicit BrokenUserParts(int which) : which_(which) {}
	std::string name() const override { return "broken"; }
	void add(
		const Eigen::Ref<const Eigen::VectorXd>&, double, const Eigen::Ref<const Eigen::VectorXd>&,
		const Eigen::Ref<const Eigen::VectorXd>&, const Eigen::Ref<const Eigen::MatrixXd>&,
		const Eigen::Ref<const Eigen::VectorXd>&, Eigen::Ref<Eigen::VectorXd> q2) const noexcept override
	{
		q2[0] = value();
	}
	void limit(
		const Eigen::Ref<const Eigen::VectorXd>&, const Eigen::Ref<const Eigen::VectorXd>&,
		const Eigen::Ref<const Eigen::VectorXd>&, const Eigen::Ref<const Eigen::VectorXd>&, double,
		Eigen::Ref<Eigen::VectorXd> qdot) const noexcept override
	{
		qdot[0] = value();
	}

   private:
	double value() const
	{
		const double values[] = {
			std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::infinity(), 1e300};
		return values[which_];
	}
	int which_;
};

}  // namespace tfservo::control::test
