#include "tfservo/robot/Gantry.h"

#include <tfservo/robot/afma6_closed_form.h>

#include <Simbody.h>

#include <stdexcept>

#include "driven_chain.h"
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
		for (int i = 0; i < kGantryJoints; ++i) Q[i] = q[i];
		Q[5] = q[5] - gamma * q[4];
	}
	Vector6d toJoints(const SimTK::Vector& Q) const
	{
		Vector6d q;
		for (int i = 0; i < kGantryJoints; ++i) q[i] = Q[i];
		q[5] = Q[5] + gamma * Q[4];
		return q;
	}
	/// Generalized forces: tau_q = A^T f_Q and its inverse. Any covector on
	/// Q maps the same way (f: SimTK::Vector or Vector6d).
	template <class Covector>
	Vector6d effortToJoints(const Covector& f) const
	{
		Vector6d tau;
		for (int i = 0; i < kGantryJoints; ++i) tau[i] = f[i];
		tau[4] = f[4] - gamma * f[5];
		return tau;
	}
	void effortToMobilizers(const Vector6d& tau, SimTK::Vector& f) const
	{
		for (int i = 0; i < kGantryJoints; ++i) f[i] = tau[i];
		f[4] = tau[4] + gamma * tau[5];
	}
};

}  // namespace

struct Gantry::Impl
{
	GantryOptions options;
	GantryGeometry geometry;
	DriveSettings<kGantryJoints> drive;

	SimTK::MultibodySystem system;
	SimTK::SimbodyMatterSubsystem matter{system};
	SimTK::GeneralForceSubsystem forces{system};
	SimTK::State state;
	DrivenChain<kGantryJoints, Transmission> joints;
	std::array<SimTK::MobilizedBody, kGantryJoints> axes;
	HardStops stops;

	explicit Impl(const GantryOptions& o)
		: options(o),
		  geometry(o.geometry()),
		  drive{o.dynamic_bandwidth_hz, o.dynamic_effort_max, o.dynamic_substep_s},
		  joints(system, matter, forces, state, o.dynamic_gravity_mps2, Transmission{o.coupling_56}, kGantryJoints)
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

	void reset()
	{
		state.setTime(0);
		stops.clear();
		joints.clearDrives();
		joints.writeJoints(options.q_init, Vector6d::Zero());
	}

	/// fMc of the realized state.
	Eigen::Isometry3d cameraPose() const;
	/// The camera Jacobian per mobility u (Simbody's speeds), given fMc.
	Matrix6d mobilityJacobian(const Eigen::Isometry3d& f_M_c) const;
	/// The camera Jacobian per joint rate: J_q = J_u A.
	Matrix6d jointJacobian(const Matrix6d& J_u) const;

	StepReport step(const Vector6d& qdot_cmd, double dt);
};

StepReport Gantry::Impl::step(const Vector6d& qdot_cmd, double dt)
{
	StepReport report;
	if (!beginStep<kGantryJoints>("Gantry", qdot_cmd, dt, options.dq_max, stops, report))
	{
		state.setTime(state.getTime() + dt);
		return report;
	}
	if (options.servo == ServoModel::Ideal)
	{
		Vector6d q_new, qdot_new;
		idealStep<kGantryJoints>(
			options.limits, options.on_joint_limit, stops, joints.q(), report.qdot_applied, dt, q_new, qdot_new,
			report);
		state.setTime(state.getTime() + dt);
		joints.writeJoints(q_new, qdot_new);
	}
	else
		joints.stepDynamic(drive, options.limits, options.on_joint_limit, stops, report.qdot_applied, dt, report);
	report.halted = stops.halted;
	return report;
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
	impl_->joints.writeJoints(q, Vector6d::Zero());
}

const Vector6d& Gantry::jointPositions() const { return impl_->joints.q(); }
Vector6d Gantry::jointVelocities() const { return impl_->joints.qdot(); }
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
	for (int j = 0; j < kGantryJoints; ++j)
		J_u.col(j) = mobilizerTwist(axes[j], state, kGantryUnits.isPrismatic(j), camera_origin, cRf);
	return J_u;
}

Matrix6d Gantry::Impl::jointJacobian(const Matrix6d& J_u) const
{
	// u = A qdot: only u6 = qdot6 - gamma qdot5 differs from qdot.
	Matrix6d J = J_u;
	J.col(4) -= joints.transmission().gamma * J_u.col(5);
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
	k.ddet_dq = m.joints.transmission().effortToJoints(chainDeterminantGradient(J_u));
	return k;
}

KinematicSnapshot Gantry::kinematicsAt(const Vector6d& q, bool determinant_gradient) const
{
	const GantryGeometry& g = impl_->geometry;
	KinematicSnapshot k;
	k.J = afma6::cameraJacobian(g, q, &k.fMc);
	k.det_J = afma6::jacobianDeterminant(q);
	if (determinant_gradient) k.ddet_dq = afma6::jacobianDeterminantGradient(q);
	return k;
}

Eigen::Isometry3d Gantry::cameraPose() const { return impl_->cameraPose(); }

Matrix6d Gantry::cameraJacobian() const { return impl_->jointJacobian(impl_->mobilityJacobian(impl_->cameraPose())); }

StepReport Gantry::step(const Vector6d& qdot_cmd, double dt) { return impl_->step(qdot_cmd, dt); }

}  // namespace tfservo::robot
