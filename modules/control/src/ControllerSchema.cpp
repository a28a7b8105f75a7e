#include "tfservo/control/ControllerSchema.h"

#include <tfservo/config/JointKeys.h>

namespace tfservo::control
{
namespace
{
using config::field;
using config::Range;
namespace units = config::units;
using P = ControllerOptions;
}  // namespace

const config::Schema<ControllerOptions>& controllerSchema()
{
	return config::schemaOnce<ControllerOptions>("controller", [](config::Schema<ControllerOptions>& s) {
		s.number("lambda", field(&P::lambda), "gain of eq. (6) when gain = constant", Range::positive(), units::per_s);
		s.choice("gain", field(&P::gain), "lambda, or ViSP's adaptive gain lambda(|W+ e1|)");
		s.number(
			"lambda_at_zero", field(&P::lambda_at_zero), "gain = adaptive: lambda(0)", Range::positive(), units::per_s);
		s.number(
			"lambda_at_infinity", field(&P::lambda_at_infinity), "gain = adaptive: lambda(inf)", Range::positive(),
			units::per_s);
		s.check("lambda_at_zero", [](const P& p) -> std::optional<std::string> {
			if (p.lambda_at_zero >= p.lambda_at_infinity) return std::nullopt;
			return Range{p.lambda_at_infinity, std::nullopt, false, false}.describe() + " (lambda_at_infinity)";
		});
		s.number(
			"lambda_slope_at_zero", field(&P::lambda_slope_at_zero), "gain = adaptive: -dlambda/dx at 0",
			Range::positive());
		s.choice("interaction", field(&P::interaction), "where the interaction matrix is evaluated");
		s.number(
			"depth_m", field(&P::depth_m), "depth Z the controller assumes (paper: 2 m, true about 1 m)",
			Range::positive(), units::m);
		s.choice("depth_source", field(&P::depth_source), "the depth_m above, or the scene's true depth");
		s.number(
			"depth_scale", field(&P::depth_scale),
			"depth_source = true: the scene's depths times this (a depth estimate off by a factor)",
			Range::closed(0.01, 100));
		s.check("depth_scale", [](const P& p) -> std::optional<std::string> {
			if (p.depth_scale == 1 || p.depth_source == DepthSource::True) return std::nullopt;
			return std::string("1 with depth_source = config (the assumed depth is depth_m itself)");
		});
		s.choice<JointLimitAvoidance>(
			"secondary", [](const P& p) { return p.jointLimitAvoidance(); },
			[](P& p, const JointLimitAvoidance& a) { p.setJointLimitAvoidance(a); },
			"joint-limit avoidance: a cost of section 3.1, or Marey & Chaumette's term (marey)");
		s.number(
			"beta", field(&P::secondary, &SecondaryParams::beta),
			"amplitude of the secondary task, eq. (8), (12), (16)", Range::nonNegative());
		s.number(
			"alpha", field(&P::secondary, &SecondaryParams::alpha),
			"decay of the joint-velocity specification, eq. (10)", Range::positive());
		s.number(
			"rho", field(&P::secondary, &SecondaryParams::rho), "activation thresholds, eq. (15)",
			Range::open(0.0, 0.5));
		s.number(
			"singularity_K", field(&P::secondary, &SecondaryParams::singularity_K),
			"weight of singularity avoidance, eq. (22); 0 = off", Range::nonNegative());
		s.number(
			"singularity_epsilon", field(&P::secondary, &SecondaryParams::singularity_epsilon),
			"saturation of det J, eq. (21)", Range::positive());
		s.choice(
			"singularity_measure", field(&P::secondary, &SecondaryParams::singularity_measure),
			"what eq. (19)-(21) read as det: det J (6 joints), or the manipulability sqrt(det(J J^T)) (any joint "
			"count; |det J| for 6)");
		s.choice("target_motion", field(&P::target_motion), "estimate of the target's own motion, section 4.2");
		s.number(
			"rank_threshold", field(&P::rank_threshold),
			"a singular value of H counts above this fraction of the largest", Range::open(0.0, 1.0));
		s.choice(
			"projection", field(&P::projection),
			"projector of the secondary terms: I - W+W, or Marey & Chaumette's large operator");
		s.number(
			"large_e0", field(&P::large, &LargeProjectionParams::e0),
			"projection = large: below this |s - s*|, I - W+W", Range::nonNegative());
		s.number(
			"large_e1", field(&P::large, &LargeProjectionParams::e1),
			"projection = large: above this |s - s*|, P_|e| alone", Range::positive());
		s.check("large_e1", [](const P& p) -> std::optional<std::string> {
			if (p.large.e1 > p.large.e0) return std::nullopt;
			return Range{p.large.e0, std::nullopt, true, false}.describe() + " (large_e0)";
		});
		s.choice(
			"marey_variant", field(&P::marey, &MareyParams::variant),
			"secondary = marey: continuous in q (the paper's guarantee), ViSP's since 2026, or ViSP 3.5's (its b >= 1 "
			"bypass)");
		s.number(
			"marey_rho", field(&P::marey, &MareyParams::rho),
			"secondary = marey: inner thresholds at this fraction of each range", Range::open(0.0, 0.5));
		s.number(
			"marey_rho1", field(&P::marey, &MareyParams::rho1),
			"secondary = marey: outer thresholds, rho1 rho beyond the inner ones", Range{0.0, 1.0, true, false});
		s.number(
			"marey_lambda_tune", field(&P::marey, &MareyParams::lambda_tune),
			"secondary = marey: how far the term outruns the primary motion", Range::closed(0.0, 1.0));
		s.choice(
			"limits", field(&P::limits),
			"joint limits through the secondary task only, hard bounds by SNS, or MoveIt Servo's slowing and halting");
		s.check("limits", [](const P& p) -> std::optional<std::string> {
			if (p.limits != LimitMode::Sns) return std::nullopt;
			if (p.projection != Projection::Classic)
				return std::string("soft when projection = large (sns keeps the task exact, P_|e| only its norm)");
			if (p.velocity_term != VelocityTerm::None)
				return std::string("soft when secondary = marey (sns takes the secondary motion of a cost)");
			return std::nullopt;
		});
		config::jointVector(
			s, "sns_ddq_max", field(&P::sns, &SnsParamsX::ddq_max),
			"limits = sns: acceleration bound per joint, braking included (1 m/s^2 per prismatic, 180 deg/s^2 per "
			"revolute joint by default)",
			config::kJointAcceleration, config::JointSign::Positive);
		s.number(
			"sns_margin", field(&P::sns, &SnsParamsX::margin),
			"limits = sns: fraction of each range kept free at both ends", Range{0.0, 0.5, false, true});
		s.number(
			"moveit_lower_singularity_threshold", field(&P::moveit, &MoveitServoParams::lower_singularity_threshold),
			"limits = moveit_servo: condition number of J where the slowing starts (MoveIt's default)",
			Range::positive());
		s.number(
			"moveit_hard_stop_singularity_threshold",
			field(&P::moveit, &MoveitServoParams::hard_stop_singularity_threshold),
			"limits = moveit_servo: condition number of J where the robot halts", Range::positive());
		s.check("moveit_hard_stop_singularity_threshold", [](const P& p) -> std::optional<std::string> {
			if (p.moveit.hard_stop_singularity_threshold > p.moveit.lower_singularity_threshold) return std::nullopt;
			return Range{p.moveit.lower_singularity_threshold, std::nullopt, true, false}.describe() +
				   " (moveit_lower_singularity_threshold)";
		});
		s.number(
			"moveit_leaving_singularity_threshold_multiplier",
			field(&P::moveit, &MoveitServoParams::leaving_singularity_threshold_multiplier),
			"limits = moveit_servo: the slowing band this many times wider when leaving the singularity",
			Range::positive());
		config::jointVector(
			s, "moveit_joint_limit_margins", field(&P::moveit_joint_limit_margins),
			"limits = moveit_servo: a joint heading into this margin of its bound is halted (MoveIt's 0.1 m or rad)",
			config::kJointPosition, config::JointSign::NonNegative);
		s.flag(
			"moveit_halt_all_joints", field(&P::moveit, &MoveitServoParams::halt_all_joints),
			"limits = moveit_servo: halt every joint when one is halted (MoveIt's default), or only that one");
	});
}

const config::Schema<KalmanParams>& kalmanSchema()
{
	return config::schemaOnce<KalmanParams>("kalman", [](config::Schema<KalmanParams>& s) {
		using K = KalmanParams;
		s.number(
			"markov_time_s", field(&K::markov_time_s), "tau of the colored (first-order Markov) acceleration",
			Range::positive(), units::s);
		s.number(
			"process_noise", field(&K::process_noise), "spectral density of the Markov input (1/s^5)",
			Range::nonNegative());
		s.number(
			"measurement_noise", field(&K::measurement_noise), "std dev of the measured feature velocity",
			Range::positive(), units::per_s);
		s.number(
			"initial_acceleration_std", field(&K::initial_acceleration_std),
			"prior std dev of the feature acceleration (1/s^2)", Range::nonNegative());
	});
}

}  // namespace tfservo::control
