#pragma once
/// Joint-limit avoidance of Marey & Chaumette, "New strategies for avoiding
/// robot joint limits: application to visual servoing using a large
/// projection operator", IROS 2010 (ViSP:
/// vpServo::secondaryTaskJointLimitAvoidance), in three variants.
///
/// Instead of a cost gradient, a velocity q2 added to the primary joint
/// velocity dq1, built joint by joint. With r_i = q_max - q_min:
///   inner thresholds  q_l0 = q_min + rho r,  q_max - rho r
///   outer thresholds  q_l1 = q_l0 -/+ rho rho1 r  (towards the limits)
/// A joint i beyond an inner threshold gets g_i = -+ e_i (the unit vector
/// away from its near limit) and
///   q2_i = -lambda_l(q_i) (1 + lambda_tune) b_i P g_i,
///   b_i  = |dq1_i| / |(P g_i)_i|,
/// so that the i-th component of q2_i is (1 + lambda_tune) lambda_l |dq1_i|
/// away from the limit: it cancels the primary motion of that joint
/// (lambda_tune = 0) or outruns it (IROS 2010, eq. 17). lambda_l rises
/// over the transition zone from q_l0 to q_l1 as the sigmoid of the large
/// projection operator and is 1 beyond q_l1. The variants differ in b and
/// lambda_l (docs/control.md derives them):
/// - visp_3.5: ViSP 3.5's code. A joint with b_i >= 1 (its own motion too
///   large for what P leaves it) is not activated at all, even beyond q_l1,
///   where the paper wants the strongest correction: the bug ViSP fixed in
///   2026 (lagadic/visp#1946). lambda_l jumps from 0 to 1/(1 + e^6) at q_l0
///   and from 1 - 1/(1 + e^6) to 1 at q_l1.
/// - visp_2026: ViSP's fix: b unbounded beyond q_l1, min(b, 1) in the
///   transition zone, b = 1 where |(P g_i)_i| < 10 eps; the term jumps by
///   the factor b at q_l1 when b > 1.
/// - continuous (the default): b unbounded beyond q_l1, b = 1 where
///   |(P g_i)_i| < 10 eps; in the transition zone lambda_l is the sigmoid
///   rescaled to run from 0 at q_l0 to 1 at q_l1, and b is blended from
///   min(b, 1) at q_l0 to b at q_l1 with the same weight, so that the term
///   is continuous in q and rises monotonically across the zone.
/// A joint with an infinite range is never corrected. P is the large
/// projection operator, so that q2 does not change |e| to first order; with
/// projection = classic tfservo uses I - W+W, which keeps q2 out of the
/// whole task (an extension). q2 = sum over the activated joints of q2_i.
/// q2 = 0 when every joint is within its inner thresholds (bounds included).

#include <tfservo/core/enum_names.h>
#include <tfservo/core/joints.h>

namespace tfservo::control
{
enum class MareyVariant
{
	Continuous,	 ///< the paper's guarantee, continuous in q
	Visp2026,  ///< ViSP since 2026 (commits 8cb03e3, ad2ff38)
	Visp35	///< ViSP 3.5, with its bypass for b >= 1
};
constexpr EnumTable<MareyVariant, 3> enumNames(MareyVariant)
{
	return {
		{{MareyVariant::Continuous, "continuous"},
		 {MareyVariant::Visp2026, "visp_2026"},
		 {MareyVariant::Visp35, "visp_3.5"}}};
}

struct MareyParams
{
	MareyVariant variant = MareyVariant::Continuous;
	double rho = 0.1;  ///< inner thresholds, in (0, 0.5)
	double rho1 = 0.3;	///< outer thresholds, in (0, 1]
	double lambda_tune = 0.7;  ///< in [0, 1]
};

/// q2 for joint positions q and primary joint velocity dq1, with the
/// projector P of the secondary terms.
template <int N>
JointVector<N> mareyJointLimitAvoidance(
	const JointLimitsTpl<N>& lim, const MareyParams& p, const JointMatrix<N>& P, const JointsOf<N>& q,
	const JointsOf<N>& dq1);

}  // namespace tfservo::control
