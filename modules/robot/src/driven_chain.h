#pragma once
/// The joints of a Simbody chain as a velocity-controlled robot drives them:
/// the joint state (q, qdot) and its Simbody state, and servo = dynamic, a
/// torque-limited velocity loop per joint integrated with Simbody's forward
/// dynamics between frames, with the hard stops. The gantry (its 5-6 wrist
/// coupling between joints and mobilizers) and the URDF arms (joints are
/// mobilizers) share it. Private: see simbody_frames.h.

#include <tfservo/core/units.h>
#include <tfservo/robot/joint_stepping.h>

#include <Simbody.h>

#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace tfservo::robot
{
/// Joints and mobilizers are the same coordinates: a URDF arm.
template <int N>
struct IdentityTransmission
{
	int joints = N;

	void toMobilizers(const JointVector<N>& q, SimTK::Vector& Q) const
	{
		for (int i = 0; i < joints; ++i) Q[i] = q[i];
	}
	JointVector<N> toJoints(const SimTK::Vector& Q) const
	{
		JointVector<N> q(joints);
		for (int i = 0; i < joints; ++i) q[i] = Q[i];
		return q;
	}
	JointVector<N> effortToJoints(const SimTK::Vector& f) const { return toJoints(f); }
	void effortToMobilizers(const JointVector<N>& tau, SimTK::Vector& f) const { toMobilizers(tau, f); }
};

/// `Transmission` maps joint coordinates to the mobilizers' (toMobilizers,
/// toJoints; rates map the same linear way) and generalized forces between
/// them (effortToJoints = A^T, effortToMobilizers its inverse). The system,
/// its matter and force subsystems and the state belong to the robot, which
/// outlives this object; the gravity and drive forces are added to them
/// here, before the robot realizes the topology.
template <int N, class Transmission>
class DrivenChain
{
   public:
	DrivenChain(
		SimTK::MultibodySystem& system, SimTK::SimbodyMatterSubsystem& matter, SimTK::GeneralForceSubsystem& forces,
		SimTK::State& state, const Eigen::Vector3d& gravity_mps2, Transmission transmission, int joints)
		: system_(system),
		  matter_(matter),
		  state_(state),
		  transmission_(transmission),
		  gravity_(forces, matter, SimTK::Vec3(gravity_mps2.x(), gravity_mps2.y(), gravity_mps2.z())),
		  drives_(forces, matter),
		  q_(JointVector<N>::Zero(joints)),
		  qdot_(JointVector<N>::Zero(joints)),
		  zero_forces_(joints, 0.0),
		  udot_(joints),
		  residual_(joints),
		  mobility_forces_(joints)
	{}

	const JointVector<N>& q() const { return q_; }
	const JointVector<N>& qdot() const { return qdot_; }
	const Transmission& transmission() const { return transmission_; }

	/// The joint state, into the Simbody state, realized through positions.
	void writeJoints(const JointVector<N>& q, const JointVector<N>& qdot)
	{
		q_ = q;
		qdot_ = qdot;
		transmission_.toMobilizers(q_, state_.updQ());
		transmission_.toMobilizers(qdot_, state_.updU());
		system_.realize(state_, SimTK::Stage::Position);
	}
	void clearDrives() { drives_.clearAllMobilityForces(state_); }

	/// servo = dynamic: qdot_cmd (already saturated) for dt seconds, in
	/// substeps of the drives' period, with the hard stops after each.
	void stepDynamic(
		const DriveSettings<N>& drive, const JointLimitsTpl<N>& limits, JointLimitPolicy policy, HardStops& stops,
		const JointVector<N>& qdot_cmd, double dt, StepReportTpl<N>& report)
	{
		// The schema keeps frame_period_s / dynamic_substep_s far below this;
		// a caller outside it gets an error, not an undefined conversion.
		const double n = std::ceil(dt / drive.substep_s - 1e-9);
		if (!(n <= std::numeric_limits<int>::max()))
			throw std::invalid_argument(
				"servo = dynamic: a step of " + formatDouble(dt) + " s in substeps of " +
				formatDouble(drive.substep_s) + " s is more than " + std::to_string(std::numeric_limits<int>::max()) +
				" substeps");
		const int substeps = std::max(1, static_cast<int>(n));
		const double h = dt / substeps;
		const double t_end = state_.getTime() + dt;
		for (int s = 0; s < substeps && !stops.halted; ++s)
		{
			transmission_.effortToMobilizers(driveEffort(drive, stops, qdot_cmd), mobility_forces_);
			drives_.setAllMobilityForces(state_, mobility_forces_);

			const JointVector<N> q_old = q_;
			integrateRK4(h);
			JointVector<N> q_new = transmission_.toJoints(state_.getQ());
			JointVector<N> qdot_new = transmission_.toJoints(state_.getU());
			// A model at the edge of double precision (bodies of 1e-300 kg
			// among ones of tons) can diverge: an error, never a NaN joint.
			if (!q_new.allFinite() || !qdot_new.allFinite())
			{
				writeJoints(q_old, JointVector<N>::Zero(q_old.size()));
				throw std::runtime_error(
					"servo = dynamic: the simulation diverged (non-finite joint state); the model's masses and "
					"inertias are too far apart for double precision");
			}
			stops.apply(limits, policy, q_old, q_new, qdot_new, qdot_cmd, s * h, h, report);
			for (int i = 0; i < q_new.size(); ++i)
				if (stops.held[i] != 0) qdot_new[i] = 0;
			writeJoints(q_new, qdot_new);
		}
		state_.setTime(t_end);
		system_.realize(state_, SimTK::Stage::Position);
	}

   private:
	/// Computed-torque velocity loop: the drive asks for the joint
	/// acceleration that closes the velocity error at the loop bandwidth,
	/// Simbody's inverse dynamics (inertia, Coriolis, gravity) turns it into
	/// an effort, and the drive saturates that effort per joint.
	JointVector<N> driveEffort(const DriveSettings<N>& drive, const HardStops& stops, const JointVector<N>& qdot_cmd)
	{
		system_.realize(state_, SimTK::Stage::Velocity);
		JointVector<N> qddot = (2 * M_PI * drive.bandwidth_hz.array() * (qdot_cmd - qdot_).array()).matrix();
		for (int i = 0; i < qddot.size(); ++i)
			if (stops.held[i] != 0) qddot[i] = 0;

		transmission_.toMobilizers(qddot, udot_);
		matter_.calcResidualForceIgnoringConstraints(
			state_, zero_forces_, gravity_.getBodyForces(state_), udot_, residual_);
		const JointVector<N> effort = transmission_.effortToJoints(residual_);
		return effort.cwiseMax(-drive.effort_max).cwiseMin(drive.effort_max);
	}

	/// Classic RK4 on (Q, U) with the drive efforts held for the substep, as
	/// a digital drive holds its output over one control period.
	void integrateRK4(double h)
	{
		Q0_ = state_.getQ();
		U0_ = state_.getU();
		const double t0 = state_.getTime();
		const double weights[4] = {0.0, 0.5, 0.5, 1.0};
		for (int k = 0; k < 4; ++k)
		{
			if (k > 0)
			{
				state_.setTime(t0 + weights[k] * h);
				state_.updQ() = Q0_ + weights[k] * h * kq_[k - 1];
				state_.updU() = U0_ + weights[k] * h * ku_[k - 1];
			}
			system_.realize(state_, SimTK::Stage::Acceleration);
			kq_[k] = state_.getQDot();
			ku_[k] = state_.getUDot();
		}
		state_.setTime(t0 + h);
		state_.updQ() = Q0_ + (h / 6) * (kq_[0] + 2 * kq_[1] + 2 * kq_[2] + kq_[3]);
		state_.updU() = U0_ + (h / 6) * (ku_[0] + 2 * ku_[1] + 2 * ku_[2] + ku_[3]);
	}

	SimTK::MultibodySystem& system_;
	SimTK::SimbodyMatterSubsystem& matter_;
	SimTK::State& state_;
	Transmission transmission_;
	SimTK::Force::Gravity gravity_;
	SimTK::Force::DiscreteForces drives_;
	// The joint state, as of the last write (refreshed whenever Q changes).
	JointVector<N> q_, qdot_;
	// Working storage of the dynamic step, sized once.
	SimTK::Vector zero_forces_, udot_, residual_, mobility_forces_, Q0_, U0_;
	SimTK::Vector kq_[4], ku_[4];
};

}  // namespace tfservo::robot
