#pragma once
/// Secondary cost functions h_s(q, t) of section 3, with their gradient
/// g_s = dh_s/dq and partial time derivative d(g_s)/dt at fixed q, as used
/// by eq. (5)-(6). SI units (m, rad, s) throughout.

#include <tfservo/control/default_joints.h>
#include <tfservo/control/user_strategy.h>
#include <tfservo/core/SingularityMeasure.h>
#include <tfservo/core/enum_names.h>
#include <tfservo/core/joints.h>

#include <memory>

namespace tfservo::control
{
/// h_s, g_s and d(g_s)/dt for a robot with N joints.
template <int N>
struct CostValueTpl
{
	double h = 0.0;
	JointVector<N> g = JointVector<N>::Zero();
	JointVector<N> dg_dt = JointVector<N>::Zero();

	CostValueTpl& operator+=(const CostValueTpl& o);
};
using CostValue = CostValueTpl<kDefaultJoints>;
template <int N>
CostValueTpl<N> operator*(double k, const CostValueTpl<N>& c);

/// Eq. (7)-(9), joint position specification:
/// h = beta/2 sum (q_i - q_end_i)^2 / (q_max_i - q_min_i).
template <int N>
CostValueTpl<N> positionCost(const JointLimitsTpl<N>& lim, double beta, const JointsOf<N>& q);

/// Eq. (10)-(14), joint velocity specification, corrected
/// (docs/paper-corrections.md C1-C2):
/// q*(t) = (q0 - q_end) exp(-alpha (t - t0) / (q_max - q_min)) + q_end,
/// h = beta/2 sum (q - q*(t))^2, g = beta (q - q*),
/// d(g)/dt = -beta dq*/dt = +alpha beta (q* - q_end) / (q_max - q_min).
template <int N>
CostValueTpl<N> velocityCost(
	const JointLimitsTpl<N>& lim, double alpha, double beta, const JointsOf<N>& q0, double t0, const JointsOf<N>& q,
	double t);

/// q*(t) of the corrected eq. (11).
template <int N>
JointVector<N> velocityReference(
	const JointLimitsTpl<N>& lim, double alpha, const JointsOf<N>& q0, double t0, double t);

/// Eq. (15)-(18), activation thresholds, 0 < rho < 1/2:
/// h = beta/2 sum s_i^2 / (q_max - q_min), s_i the overshoot past the
/// thresholds of eq. (15) (zero between them).
template <int N>
CostValueTpl<N> thresholdCost(const JointLimitsTpl<N>& lim, double beta, double rho, const JointsOf<N>& q);

/// Eq. (19)-(21), singularity avoidance, corrected
/// (docs/paper-corrections.md C3-C4):
/// h = 1 / |det_sat|, g = -sign(det) d(det)/dq / det_sat^2, with
/// det_sat = det if |det| >= epsilon, else sign(det) epsilon, and
/// sign(0) := +1 so that a robot exactly in the singularity gets a
/// deterministic push. Inside |det| < epsilon, h is flat but g keeps the
/// true derivative of det (over epsilon^2), so the robot is still driven out.
/// For a robot with N != 6 joints J is not square: det is then the measure
/// of the user's choice (e.g. sqrt(det(J J^T))) with its gradient.
template <int N>
CostValueTpl<N> singularityCost(double det, const JointVector<N>& ddet_dq, double epsilon);

/// The joint-limit cost of section 3.1 (Marey & Chaumette's avoidance is
/// no cost but a velocity term, velocity_terms.h).
enum class JointCost
{
	None,
	Position,  ///< eq. (7)-(9)
	Velocity,  ///< eq. (10)-(14)
	Thresholds	///< eq. (15)-(18)
};
constexpr EnumTable<JointCost, 4> enumNames(JointCost)
{
	return {
		{{JointCost::None, "none"},
		 {JointCost::Position, "position"},
		 {JointCost::Velocity, "velocity"},
		 {JointCost::Thresholds, "thresholds"}}};
}
using tfservo::toString;

struct SecondaryParams
{
	JointCost joint = JointCost::Thresholds;
	double beta = 0.4;
	double alpha = 1.0;
	double rho = 0.1;
	double singularity_K = 0.0;	 ///< eq. (22); 0 turns it off
	double singularity_epsilon = 0.1;
	/// What the robot reports as det in singularityCost(): det J, or the
	/// manipulability (any joint count).
	SingularityMeasure singularity_measure = SingularityMeasure::Det;
	/// A cost of the user's own added to h_s (user_strategy.h); none by default.
	std::shared_ptr<const UserCost> user_cost;
};

/// Eq. (22): h_s = h_joint + K h_sing, plus h_user when the user gave a
/// cost (user_strategy.h). Holds the start (q0, t0) that the
/// velocity specification needs.
template <int N>
class SecondaryTaskTpl
{
   public:
	using Vector = JointVector<N>;

	SecondaryTaskTpl() = default;
	SecondaryTaskTpl(const SecondaryParams& p, const JointLimitsTpl<N>& lim) : p_(p), lim_(lim) {}

	void reset(const Vector& q0, double t0)
	{
		q0_ = q0;
		t0_ = t0;
	}

	CostValueTpl<N> evaluate(const Vector& q, double t, double det, const Vector& ddet_dq) const;

	/// Whether evaluate() calls a user cost, whose result step() checks.
	bool hasUserCost() const { return p_.user_cost != nullptr; }
	const SecondaryParams& params() const { return p_; }
	const JointLimitsTpl<N>& limits() const { return lim_; }

   private:
	SecondaryParams p_;
	JointLimitsTpl<N> lim_;
	Vector q0_ = Vector::Zero();
	double t0_ = 0.0;
};
using SecondaryTask = SecondaryTaskTpl<kDefaultJoints>;

}  // namespace tfservo::control
