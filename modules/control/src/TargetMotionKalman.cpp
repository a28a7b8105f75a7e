#include "tfservo/control/TargetMotionKalman.h"

#include <cmath>

namespace tfservo::control
{
void TargetMotionKalman::discretise(const KalmanParams& p, double dt, Eigen::Matrix2d& Phi, Eigen::Matrix2d& Q)
{
	const double tau = p.markov_time_s;
	const double e1 = std::exp(-dt / tau), e2 = e1 * e1;
	// Phi = exp(F dt), F = [0 1; 0 -1/tau].
	Phi << 1, tau * (1 - e1), 0, e1;
	// Q = q int_0^dt Phi(s) G G^T Phi(s)^T ds with G = [0 1]^T, whose
	// integrands are tau^2 (1 - e^{-s/tau})^2, tau (1 - e^{-s/tau})
	// e^{-s/tau} and e^{-2s/tau}.
	const double i1 = tau * (1 - e1);  // int e^{-s/tau}
	const double i2 = 0.5 * tau * (1 - e2);	 // int e^{-2s/tau}
	const double q = p.process_noise;
	Q(0, 0) = q * tau * tau * (dt - 2 * i1 + i2);
	Q(0, 1) = Q(1, 0) = q * tau * (i1 - i2);
	Q(1, 1) = q * i2;
}

const TaskVector& TargetMotionKalman::update(const TaskVector& measurement, double dt)
{
	Eigen::Matrix2d Phi, Q;
	discretise(p_, dt, Phi, Q);
	const int m = static_cast<int>(measurement.size());
	const double r = p_.measurement_noise * p_.measurement_noise;
	if (m != rows_)
	{
		rows_ = m;
		for (int i = 0; i < m; ++i)
		{
			// The first measurement initialises v directly: there is
			// nothing better to predict it from.
			x_[i] << measurement[i], 0.0;
			P_[i] << r, 0, 0, p_.initial_acceleration_std * p_.initial_acceleration_std;
		}
	}
	else
	{
		for (int i = 0; i < m; ++i)
		{
			// Predict to this frame, then correct with H = [1 0].
			x_[i] = Phi * x_[i];
			P_[i] = Phi * P_[i] * Phi.transpose() + Q;
			const double s = P_[i](0, 0) + r;
			const Eigen::Vector2d K = P_[i].col(0) / s;
			x_[i] += K * (measurement[i] - x_[i][0]);
			P_[i] -= K * P_[i].row(0);
			P_[i] = 0.5 * (P_[i] + P_[i].transpose()).eval();
		}
	}
	estimate_.resize(m);
	for (int i = 0; i < m; ++i) estimate_[i] = Phi.row(0).dot(x_[i]);
	return estimate_;
}

void TargetMotionKalman::track(const Task& task, const TaskVector& error, double t, TaskVector& motion)
{
	const int m = task.rows();
	motion.setZero(m);
	if (has_previous_ && error_previous_.size() == m && t > t_previous_)
	{
		const double dt = t - t_previous_;
		measurement_ = error - error_previous_;
		for (int i = 0; i < task.size(); ++i)
			if (task[i].kind == FeatureKind::Line) measurement_[2 * i + 1] = wrapAngle(measurement_[2 * i + 1]);
		measurement_ /= dt;
		measurement_ -= robot_motion_;
		motion = update(measurement_, dt);
	}
	else if (estimate_.size() == m)
		motion = estimate_;
}

template <int N>
void TargetMotionKalman::remember(
	const TaskVector& error, const TaskJacobian<N>& H, const JointVector<N>& qdot, double t)
{
	has_previous_ = true;
	t_previous_ = t;
	error_previous_ = error;
	robot_motion_.noalias() = H * qdot;
}

// The gantry's 6 joints and a 7-joint arm (TaskFunctionControllerTpl).
template void TargetMotionKalman::remember(const TaskVector&, const TaskJacobian<6>&, const JointVector<6>&, double);
template void TargetMotionKalman::remember(const TaskVector&, const TaskJacobian<7>&, const JointVector<7>&, double);

}  // namespace tfservo::control
