#pragma once
/// The velocity terms: joint velocities added to the law of eq. (6) as they
/// are, not through a cost's gradient (secondary.h), each a component the
/// controller chooses once from its options: Marey & Chaumette's
/// joint-limit avoidance (marey.h), `[controller] secondary = marey`, or a
/// term of the user's own (user_strategy.h, C++ only).
///
/// A term is a type with
///   void add(const JointVector<N>& q, double t, const TaskFactorizationTpl<N>& f, StepReportTpl<N>& r) const;
/// which adds it to r.qdot (and reports it) from this step's report so far
/// (its projector P, gain, primary task and target motion).

#include <tfservo/control/StepReport.h>
#include <tfservo/control/TaskFactorization.h>
#include <tfservo/control/marey.h>
#include <tfservo/control/user_strategy.h>
#include <tfservo/core/enum_names.h>

#include <memory>
#include <utility>
#include <variant>

namespace tfservo::control
{
enum class VelocityTerm
{
	None,
	Marey  ///< Marey & Chaumette, IROS 2010 (marey.h)
};
constexpr EnumTable<VelocityTerm, 2> enumNames(VelocityTerm)
{
	return {{{VelocityTerm::None, "none"}, {VelocityTerm::Marey, "marey"}}};
}
using tfservo::toString;

/// No term: qdot as the law gave it.
template <int N>
struct NoVelocityTermTpl
{
	void add(const JointVector<N>&, double, const TaskFactorizationTpl<N>&, StepReportTpl<N>&) const {}
};

/// Marey & Chaumette's q2 (marey.h), reported as r.q2, from the primary
/// joint velocity of this step dq1 = -lambda H+ (P - Pd) - H+ d(P - Pd)/dt_hat
/// and the projector P of the secondary terms.
template <int N>
class MareyTermTpl
{
   public:
	MareyTermTpl(const JointLimitsTpl<N>& limits, const MareyParams& p) : limits_(limits), p_(p) {}

	void add(const JointVector<N>& q, double, const TaskFactorizationTpl<N>& f, StepReportTpl<N>& r) const
	{
		const JointVector<N> dq1 = f.primaryJointVelocity(r.lambda, r.primary, r.target_motion);
		r.q2 = mareyJointLimitAvoidance<N>(limits_, p_, r.P, q, dq1);
		r.qdot += r.q2;
	}

   private:
	JointLimitsTpl<N> limits_;
	MareyParams p_;
};

/// A term of the user's own (user_strategy.h), reported as r.q2, from
/// q, t, the limits, the projector r.P and the law's command r.qdot.
template <int N>
class UserTermTpl
{
   public:
	UserTermTpl(std::shared_ptr<const UserVelocityTerm> term, const JointLimitsTpl<N>& limits)
		: term_(std::move(term)), limits_(limits)
	{}

	void add(const JointVector<N>& q, double t, const TaskFactorizationTpl<N>&, StepReportTpl<N>& r) const
	{
		r.q2.setZero();
		term_->add(q, t, limits_.q_min, limits_.q_max, r.P, r.qdot, r.q2);
		// A non-finite q2 reaches the rate bound, which fails the step.
		r.qdot += r.q2;
	}

   private:
	std::shared_ptr<const UserVelocityTerm> term_;
	JointLimitsTpl<N> limits_;
};

/// One of the terms, in VelocityTerm's order, then the user's.
template <int N>
using AnyVelocityTermTpl = std::variant<NoVelocityTermTpl<N>, MareyTermTpl<N>, UserTermTpl<N>>;

}  // namespace tfservo::control
