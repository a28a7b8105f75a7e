#pragma once
/// Estimation of the target's own motion for tracking (section 4.2): a
/// Kalman filter with a constant-acceleration state model driven by colored
/// noise, as in the paper's ref. [1] (Bensch & Chaumette 1995).
///
/// One independent filter per feature row. Its measurement is the feature
/// velocity not caused by the robot over the last frame,
///   m(k) = (e(k) - e(k-1)) / dt - H qdot(k-1),
/// and its state x = [v, a]: the target-induced feature velocity v and its
/// rate a, a first-order Markov process (the colored noise):
///   dv/dt = a,  da/dt = -a / tau + w,  w white with spectral density q.
/// The feature position itself is left out of the state: it cannot be
/// observed from a velocity measurement and does not enter the output.
/// Discretised exactly (transition and process covariance of the
/// continuous model over dt). The output is the one-step prediction of v,
/// the velocity expected over the coming frame: the d(e1)/dt estimate of
/// eq. (6). The first measurement initialises v (variance: the measurement
/// noise), a starts at zero with initial_acceleration_std.
///
/// In the controller's step: track() forms m(k) from the step remember()
/// kept (its error, t and the feature velocity H qdot its command causes,
/// eq. (2)) and updates the filter; a failed step is forgotten.

#include <tfservo/control/features.h>
#include <tfservo/core/joints.h>

#include <Eigen/Core>

#include <array>

namespace tfservo::control
{
struct KalmanParams
{
	double markov_time_s = 1.0;	 ///< tau: correlation time of the acceleration
	double process_noise = 0.05;  ///< q: spectral density of w, (1/s^3)^2 s
	double measurement_noise = 0.005;  ///< std dev of m(k), 1/s
	double initial_acceleration_std = 0.1;	///< 1/s^2
};

class TargetMotionKalman
{
   public:
	explicit TargetMotionKalman(const KalmanParams& p = {}) : p_(p) {}

	/// Forgets every row and the last step; the next update starts from the
	/// prior.
	void reset()
	{
		rows_ = 0;
		estimate_.resize(0);
		forgetStep();
	}

	/// This step's d(P - Pd)/dt_hat for its error P - Pd (theta wrapped) at
	/// time t: the filter updated with m(k), the feature velocity since the
	/// remembered step not caused by the robot (a line's theta change
	/// wrapped, so that crossing +-pi is a small motion); without a new
	/// measurement (no remembered step of the same rows, or t not after
	/// its), the current estimate if it has these rows, else zero.
	void track(const Task& task, const TaskVector& error, double t, TaskVector& motion);

	/// A step's outcome, which the next step's measurement starts from: its
	/// error, H and command qdot, at time t.
	template <int N>
	void remember(const TaskVector& error, const TaskJacobian<N>& H, const JointVector<N>& qdot, double t);

	/// No remembered step (a failed step, a new run): the next step
	/// measures nothing.
	void forgetStep() { has_previous_ = false; }

	/// One measurement of `rows` feature rows over a frame of dt seconds;
	/// returns the predicted target-induced feature velocity. A change in
	/// the number of rows restarts the filter.
	const TaskVector& update(const TaskVector& measurement, double dt);

	/// The current estimate (zero before any update).
	const TaskVector& estimate() const { return estimate_; }

	/// Transition and process noise of the exact discretisation over dt.
	static void discretise(const KalmanParams& p, double dt, Eigen::Matrix2d& Phi, Eigen::Matrix2d& Q);

	const KalmanParams& params() const { return p_; }

   private:
	KalmanParams p_;
	int rows_ = 0;
	std::array<Eigen::Vector2d, kMaxRows> x_;
	std::array<Eigen::Matrix2d, kMaxRows> P_;
	TaskVector estimate_;

	// The remembered step: error, time and H qdot.
	bool has_previous_ = false;
	double t_previous_ = 0.0;
	TaskVector error_previous_;
	TaskVector robot_motion_;
	TaskVector measurement_;
};

}  // namespace tfservo::control
