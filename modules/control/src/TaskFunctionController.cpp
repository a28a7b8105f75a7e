#include <tfservo/control/TaskFunctionController.h>

#include <cmath>

namespace tfservo::control
{
double ControllerParams::gainFor(const Vector6d& primary) const
{
	if (gain == GainMode::Constant) return lambda;
	const double a = lambda_at_zero - lambda_at_infinity;
	if (a == 0.0) return lambda_at_infinity;
	const double b = lambda_slope_at_zero / a;
	return a * std::exp(-b * primary.lpNorm<Eigen::Infinity>()) +
		   lambda_at_infinity;
}

TaskFunctionController::TaskFunctionController(
	const ControllerParams& params, const JointLimits& limits,
	const KalmanParams& kalman)
	: p_(params), secondary_(params.secondary, limits), kalman_(kalman)
{
	reset(limits.middle(), 0.0);
}

void TaskFunctionController::reset(const Vector6d& q0, double t0)
{
	secondary_.reset(q0, t0);
	kalman_.reset();
	has_previous_ = false;
	qdot_prev_.setZero();
	r_ = StepReport{};
}

void TaskFunctionController::interaction(const Task& task, TaskMatrix& L) const
{
	L.resize(task.rows(), 6);
	const bool use_true = p_.depth_source == DepthSource::True;
	// A line at the configured depth: the fronto-parallel plane Z = depth_m.
	const Eigen::Vector4d config_plane(0, 0, 1, -p_.depth_m);
	for (int i = 0; i < task.size(); ++i)
	{
		const Feature& f = task[i];
		auto at = [&](const Eigen::Vector2d& s, bool desired) {
			if (f.kind == FeatureKind::Point)
				return pointInteraction(
					s[0], s[1],
					use_true ? (desired ? f.Z_star : f.Z) : p_.depth_m);
			return lineInteraction(
				s[0], s[1],
				use_true ? (desired ? f.plane_star : f.plane) : config_plane);
		};
		switch (p_.interaction)
		{
			case InteractionMode::Desired:
				L.middleRows<2>(2 * i) = at(f.s_star, true);
				break;
			case InteractionMode::Current:
				L.middleRows<2>(2 * i) = at(f.s, false);
				break;
			case InteractionMode::Mean:
				L.middleRows<2>(2 * i) =
					0.5 * (at(f.s, false) + at(f.s_star, true));
				break;
		}
	}
}

const StepReport& TaskFunctionController::step(
	const Task& task, const RobotState& robot, double t)
{
	const int m = task.rows();
	r_.rows = m;
	r_.error.resize(m);
	for (int i = 0; i < task.size(); ++i)
		r_.error.segment<2>(2 * i) = task[i].error();

	// Eq. (3).
	interaction(task, r_.L);
	r_.H.noalias() = r_.L * robot.J;

	// SVD of H; the full V also spans Ker H.
	svd_.compute(r_.H, Eigen::ComputeFullU | Eigen::ComputeFullV);
	const auto& sv = svd_.singularValues();
	int rank = 0;
	if (m > 0 && sv[0] > 0.0)
		while (rank < m && sv[rank] > p_.rank_threshold * sv[0]) ++rank;
	r_.rank = rank;

	// H+ = V_r S_r^-1 U_r^T.
	const auto& U = svd_.matrixU();
	const auto& V = svd_.matrixV();
	Hpinv_.setZero(6, m);
	for (int k = 0; k < rank; ++k)
		Hpinv_.noalias() += (V.col(k) / sv[k]) * U.col(k).transpose();

	// W = V_r^T, so W+ = V_r, W+W = V_r V_r^T; eq. (4): e1 = W H+ (P - Pd).
	r_.primary.noalias() = Hpinv_ * r_.error;
	r_.e1.resize(rank);
	r_.e1.noalias() = V.leftCols(rank).transpose() * r_.primary;
	if (rank == 6)
	{
		// Eq. (5) note: W = I, no secondary task at all.
		r_.WpW.setIdentity();
		r_.I_WpW.setZero();
	}
	else
	{
		r_.WpW.noalias() = V.leftCols(rank) * V.leftCols(rank).transpose();
		r_.I_WpW.noalias() =
			V.rightCols(6 - rank) * V.rightCols(6 - rank).transpose();
	}

	r_.cost = secondary_.evaluate(robot.q, t, robot.det_J, robot.ddet_dq);

	// Eq. (5).
	r_.e = r_.primary;
	r_.e.noalias() += r_.I_WpW * r_.cost.g;

	// Section 4.2: the feature motion the robot did not cause, i.e. beyond
	// the H qdot of eq. (2).
	r_.target_motion.setZero(m);
	if (p_.target_motion == TargetMotion::Kalman)
	{
		if (has_previous_ && error_prev_.size() == m && t > t_prev_)
		{
			const double dt = t - t_prev_;
			measurement_ = r_.error - error_prev_;
			// A theta crossing +-pi between frames is a small motion.
			for (int i = 0; i < task.size(); ++i)
				if (task[i].kind == FeatureKind::Line)
					measurement_[2 * i + 1] = wrapAngle(measurement_[2 * i + 1]);
			measurement_ /= dt;
			measurement_.noalias() -= H_prev_ * qdot_prev_;
			r_.target_motion = kalman_.update(measurement_, dt);
		}
		else if (kalman_.estimate().size() == m)
			// No new measurement (time did not advance): keep the estimate.
			r_.target_motion = kalman_.estimate();
	}

	// Eq. (6); W+ d(e1)/dt_hat = W+ W H+ d(P - Pd)/dt_hat = H+ d(P - Pd)/dt_hat.
	r_.lambda = p_.gainFor(r_.primary);
	r_.qdot = -r_.lambda * r_.e;
	r_.qdot.noalias() -= Hpinv_ * r_.target_motion;
	r_.qdot.noalias() -= r_.I_WpW * r_.cost.dg_dt;

	has_previous_ = true;
	t_prev_ = t;
	error_prev_ = r_.error;
	H_prev_ = r_.H;
	qdot_prev_ = r_.qdot;
	return r_;
}

const char* toString(InteractionMode m)
{
	switch (m)
	{
		case InteractionMode::Desired:
			return "desired";
		case InteractionMode::Current:
			return "current";
		case InteractionMode::Mean:
			return "mean";
	}
	return "?";
}
const char* toString(DepthSource d)
{
	return d == DepthSource::Config ? "config" : "true";
}
const char* toString(GainMode g)
{
	return g == GainMode::Constant ? "constant" : "adaptive";
}
const char* toString(TargetMotion t)
{
	return t == TargetMotion::None ? "none" : "kalman";
}

}  // namespace tfservo::control
