#include "tfservo/robot/Gantry.h"

#include <tfservo/core/units.h>

#include <Simbody.h>

#include <cmath>
#include <limits>
#include <stdexcept>

#include "simbody_frames.h"

namespace tfservo::robot
{
namespace
{
/// Joint coordinates q (motor side) vs Simbody mobilizer coordinates Q: the
/// wrist mobilizer turns Q6 = q6 - gamma q5 (the 5-6 coupling), all else is
/// the identity. The same linear map A takes qdot to the mobilities u.
struct Transmission
{
	double gamma = 0;

	void toMobilizers(const Vector6d& q, SimTK::Vector& Q) const
	{
		for (int i = 0; i < kJoints; ++i) Q[i] = q[i];
		Q[5] = q[5] - gamma * q[4];
	}
	Vector6d toJoints(const SimTK::Vector& Q) const
	{
		Vector6d q;
		for (int i = 0; i < kJoints; ++i) q[i] = Q[i];
		q[5] = Q[5] + gamma * Q[4];
		return q;
	}
	/// Generalized forces: tau_q = A^T f_Q and its inverse. Any covector on
	/// Q maps the same way (f: SimTK::Vector or Vector6d).
	template <class Covector>
	Vector6d effortToJoints(const Covector& f) const
	{
		Vector6d tau;
		for (int i = 0; i < kJoints; ++i) tau[i] = f[i];
		tau[4] = f[4] - gamma * f[5];
		return tau;
	}
	void effortToMobilizers(const Vector6d& tau, SimTK::Vector& f) const
	{
		for (int i = 0; i < kJoints; ++i) f[i] = tau[i];
		f[4] = tau[4] + gamma * tau[5];
	}
};

}  // namespace

struct Gantry::Impl
{
	GantryOptions options;
	GantryGeometry geometry;
	Transmission transmission;

	SimTK::MultibodySystem system;
	SimTK::SimbodyMatterSubsystem matter{system};
	SimTK::GeneralForceSubsystem forces{system};
	SimTK::Force::Gravity gravity;
	SimTK::Force::DiscreteForces drives{forces, matter};
	std::array<SimTK::MobilizedBody, kJoints> axes;
	SimTK::State state;

	// Cached views of the state, refreshed whenever Q changes.
	Vector6d q = Vector6d::Zero();
	Vector6d qdot = Vector6d::Zero();
	HardStops stops;

	explicit Impl(const GantryOptions& o)
		: options(o),
		  geometry(o.geometry()),
		  transmission{o.coupling_56},
		  gravity(forces, matter, toSimTK(o.dynamic_gravity_mps2))
	{
		buildMultibody();
		system.realizeTopology();
		state = system.getDefaultState();
		reset();
	}

	SimTK::Body::Rigid body(int i) const
	{
		const double m = options.dynamic_masses_kg[i];
		const double r = options.dynamic_body_radius_m;
		return SimTK::Body::Rigid(SimTK::MassProperties(m, SimTK::Vec3(0), SimTK::UnitInertia::sphere(r)));
	}

	/// The chain of docs/paper-corrections.md, "The robot": slides along base x, y, z; q4 about the vertical
	/// z; q5 about the q4-rotated x axis at the wrist offset L; the wrist
	/// about the tool z axis. The fixed frame offsets make the end-effector
	/// frame coincide with the Afma6 fMe (checked against the closed form).
	void buildMultibody()
	{
		using SimTK::Pi;
		using SimTK::Rotation;
		using SimTK::Transform;
		using SimTK::XAxis;
		using SimTK::YAxis;
		using SimTK::ZAxis;
		const Rotation slide_y(Pi / 2, ZAxis);	// Slider moves along F's x
		const Rotation slide_z(-Pi / 2, YAxis);
		const Rotation pin_about_x(Pi / 2, YAxis);	// Pin turns about F's z

		axes[0] = SimTK::MobilizedBody::Slider(matter.Ground(), Transform(), body(0), Transform());
		axes[1] = SimTK::MobilizedBody::Slider(axes[0], Transform(slide_y), body(1), Transform(slide_y));
		axes[2] = SimTK::MobilizedBody::Slider(axes[1], Transform(slide_z), body(2), Transform(slide_z));
		axes[3] = SimTK::MobilizedBody::Pin(axes[2], Transform(), body(3), Transform());
		// Body 5 frame = Rx(q5 - pi/2) at (L, 0, 0) of body 4.
		axes[4] = SimTK::MobilizedBody::Pin(
			axes[3], Transform(pin_about_x, SimTK::Vec3(geometry.wrist_offset_m, 0, 0)), body(4),
			Transform(Rotation(Pi / 2, XAxis) * pin_about_x));
		// End-effector frame = Rz(Q6 - pi/2) of body 5.
		axes[5] = SimTK::MobilizedBody::Pin(axes[4], Transform(), body(5), Transform(Rotation(Pi / 2, ZAxis)));
	}

	void writeJoints(const Vector6d& q_new, const Vector6d& qdot_new)
	{
		q = q_new;
		qdot = qdot_new;
		transmission.toMobilizers(q, state.updQ());
		transmission.toMobilizers(qdot, state.updU());
		system.realize(state, SimTK::Stage::Position);
	}

	void reset()
	{
		state.setTime(0);
		stops.clear();
		drives.clearAllMobilityForces(state);
		writeJoints(options.q_init, Vector6d::Zero());
	}

	/// fMc of the realized state.
	Eigen::Isometry3d cameraPose() const;
	/// The camera Jacobian per mobility u (Simbody's speeds), given fMc.
	Matrix6d mobilityJacobian(const Eigen::Isometry3d& f_M_c) const;
	/// The camera Jacobian per joint rate: J_q = J_u A.
	Matrix6d jointJacobian(const Matrix6d& J_u) const;

	StepReport step(const Vector6d& qdot_cmd, double dt);
	void stepIdeal(const Vector6d& qdot_cmd, double dt, StepReport& report);
	void stepDynamic(const Vector6d& qdot_cmd, double dt, StepReport& report);
	void integrateRK4(double h);
	Vector6d driveEffort(const Vector6d& qdot_cmd);
};

StepReport Gantry::Impl::step(const Vector6d& qdot_cmd, double dt)
{
	if (!qdot_cmd.allFinite()) throw std::invalid_argument("Gantry::step: non-finite joint velocity");
	if (!(dt > 0)) throw std::invalid_argument("Gantry::step: dt must be > 0");

	StepReport report;
	report.saturation_scale = saturateVelocity(qdot_cmd, options.dq_max, report.qdot_applied);
	if (stops.halted)
	{
		report.halted = true;
		report.qdot_applied.setZero();
		state.setTime(state.getTime() + dt);
		return report;
	}
	stops.release(report.qdot_applied);

	if (options.servo == ServoModel::Ideal)
		stepIdeal(report.qdot_applied, dt, report);
	else
		stepDynamic(report.qdot_applied, dt, report);
	report.halted = stops.halted;
	return report;
}

void Gantry::Impl::stepIdeal(const Vector6d& qdot_cmd, double dt, StepReport& report)
{
	const Vector6d q_old = q;
	Vector6d q_new = q + dt * qdot_cmd;
	Vector6d qdot_new = qdot_cmd;
	stops.apply(options.limits, options.on_joint_limit, q_old, q_new, qdot_new, qdot_cmd, 0.0, dt, report);
	state.setTime(state.getTime() + dt);
	writeJoints(q_new, qdot_new);
}

Vector6d Gantry::Impl::driveEffort(const Vector6d& qdot_cmd)
{
	// Computed-torque velocity loop: the drive asks for the joint
	// acceleration that closes the velocity error at the loop bandwidth,
	// Simbody's inverse dynamics (inertia, Coriolis, gravity) turns it into
	// an effort, and the drive saturates that effort per axis.
	system.realize(state, SimTK::Stage::Velocity);
	Vector6d qddot = (2 * M_PI * options.dynamic_bandwidth_hz.array() * (qdot_cmd - qdot).array()).matrix();
	for (int i = 0; i < kJoints; ++i)
		if (stops.held[i] != 0) qddot[i] = 0;

	SimTK::Vector udot(kJoints), residual(kJoints);
	transmission.toMobilizers(qddot, udot);
	matter.calcResidualForceIgnoringConstraints(
		state, SimTK::Vector(kJoints, 0.0), gravity.getBodyForces(state), udot, residual);
	Vector6d effort = transmission.effortToJoints(residual);
	return effort.cwiseMax(-options.dynamic_effort_max).cwiseMin(options.dynamic_effort_max);
}

void Gantry::Impl::integrateRK4(double h)
{
	// Classic RK4 on (Q, U) with the drive efforts held for the substep, as a
	// digital drive holds its output over one control period.
	const SimTK::Vector Q0 = state.getQ(), U0 = state.getU();
	const double t0 = state.getTime();
	SimTK::Vector kq[4], ku[4];
	const double weights[4] = {0.0, 0.5, 0.5, 1.0};
	for (int k = 0; k < 4; ++k)
	{
		if (k > 0)
		{
			state.setTime(t0 + weights[k] * h);
			state.updQ() = Q0 + weights[k] * h * kq[k - 1];
			state.updU() = U0 + weights[k] * h * ku[k - 1];
		}
		system.realize(state, SimTK::Stage::Acceleration);
		kq[k] = state.getQDot();
		ku[k] = state.getUDot();
	}
	state.setTime(t0 + h);
	state.updQ() = Q0 + (h / 6) * (kq[0] + 2 * kq[1] + 2 * kq[2] + kq[3]);
	state.updU() = U0 + (h / 6) * (ku[0] + 2 * ku[1] + 2 * ku[2] + ku[3]);
}

void Gantry::Impl::stepDynamic(const Vector6d& qdot_cmd, double dt, StepReport& report)
{
	// The schema keeps frame_period_s / dynamic_substep_s far below this;
	// a caller outside it gets an error, not an undefined conversion.
	const double n = std::ceil(dt / options.dynamic_substep_s - 1e-9);
	if (!(n <= std::numeric_limits<int>::max()))
		throw std::invalid_argument(
			"Gantry: a step of " + formatDouble(dt) + " s in substeps of " + formatDouble(options.dynamic_substep_s) +
			" s is more than " + std::to_string(std::numeric_limits<int>::max()) + " substeps");
	const int substeps = std::max(1, static_cast<int>(n));
	const double h = dt / substeps;
	const double t_end = state.getTime() + dt;
	SimTK::Vector f(kJoints);
	for (int s = 0; s < substeps && !stops.halted; ++s)
	{
		transmission.effortToMobilizers(driveEffort(qdot_cmd), f);
		drives.setAllMobilityForces(state, f);

		const Vector6d q_old = q;
		integrateRK4(h);
		Vector6d q_new = transmission.toJoints(state.getQ());
		Vector6d qdot_new = transmission.toJoints(state.getU());
		// toJoints maps coordinates; rates map the same linear way.
		stops.apply(options.limits, options.on_joint_limit, q_old, q_new, qdot_new, qdot_cmd, s * h, h, report);
		for (int i = 0; i < kJoints; ++i)
			if (stops.held[i] != 0) qdot_new[i] = 0;
		writeJoints(q_new, qdot_new);
	}
	state.setTime(t_end);
	system.realize(state, SimTK::Stage::Position);
}

Gantry::Gantry(const GantryOptions& options) : impl_(std::make_unique<Impl>(options)) {}
Gantry::~Gantry() = default;
Gantry::Gantry(Gantry&&) noexcept = default;
Gantry& Gantry::operator=(Gantry&&) noexcept = default;

const GantryOptions& Gantry::options() const { return impl_->options; }
const GantryGeometry& Gantry::geometry() const { return impl_->geometry; }
void Gantry::reset() { impl_->reset(); }

void Gantry::setJointPositions(const Vector6d& q)
{
	if (!q.allFinite() || !impl_->options.limits.contains(q))
		throw std::invalid_argument("Gantry::setJointPositions: q outside the joint limits");
	// A robot placed anew starts afresh: not halted, no axis held.
	impl_->stops.clear();
	impl_->writeJoints(q, Vector6d::Zero());
}

const Vector6d& Gantry::jointPositions() const { return impl_->q; }
Vector6d Gantry::jointVelocities() const { return impl_->qdot; }
double Gantry::time() const { return impl_->state.getTime(); }
bool Gantry::halted() const { return impl_->stops.halted; }

Eigen::Isometry3d Gantry::Impl::cameraPose() const { return toEigen(axes[5].getBodyTransform(state)) * geometry.eMc; }

Matrix6d Gantry::Impl::mobilityJacobian(const Eigen::Isometry3d& f_M_c) const
{
	// Column j is the camera twist per unit mobility u_j, built from the
	// mobilizer frames M of the state Simbody has realized: a Slider moves
	// along M's x axis, a Pin turns about M's z axis through M's origin.
	// This is what SimbodyMatterSubsystem::calcFrameJacobian computes (the
	// tests check it against the closed form and ViSP), without its ~30 heap
	// allocations per call, so the per-frame control path stays
	// allocation-free.
	const Eigen::Vector3d camera_origin = f_M_c.translation();
	const Eigen::Matrix3d cRf = f_M_c.linear().transpose();

	Matrix6d J_u;
	for (int j = 0; j < kJoints; ++j)
		J_u.col(j) = mobilizerTwist(axes[j], state, kGantryUnits.isPrismatic(j), camera_origin, cRf);
	return J_u;
}

Matrix6d Gantry::Impl::jointJacobian(const Matrix6d& J_u) const
{
	// u = A qdot: only u6 = qdot6 - gamma qdot5 differs from qdot.
	Matrix6d J = J_u;
	J.col(4) -= transmission.gamma * J_u.col(5);
	return J;
}

KinematicSnapshot Gantry::kinematics(bool determinant_gradient) const
{
	const Impl& m = *impl_;
	KinematicSnapshot k;
	k.fMc = m.cameraPose();
	const Matrix6d J_u = m.mobilityJacobian(k.fMc);
	k.J = m.jointJacobian(J_u);
	k.det_J = k.J.determinant();
	if (!determinant_gradient) return k;
	// The chain formula wants the chain's own twists, the columns of J_u
	// (mobilizer j's twist does not move with Q_j: a Pin keeps its axis, a
	// Slider its direction); J's q5 column, xi_5 - gamma xi_6, is not one.
	// J = J_u A with det A = 1, so det J = det J_u as a function of the
	// Simbody coordinates Q = A q, and its gradient, a covector, maps to the
	// joints as an effort does: A^T.
	k.ddet_dq = m.transmission.effortToJoints(chainDeterminantGradient(J_u));
	return k;
}

Eigen::Isometry3d Gantry::cameraPose() const { return impl_->cameraPose(); }

Matrix6d Gantry::cameraJacobian() const { return impl_->jointJacobian(impl_->mobilityJacobian(impl_->cameraPose())); }

StepReport Gantry::step(const Vector6d& qdot_cmd, double dt) { return impl_->step(qdot_cmd, dt); }

}  // namespace tfservo::robot
