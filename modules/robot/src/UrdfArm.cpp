#include "tfservo/robot/UrdfArm.h"

#include <Simbody.h>

#include <limits>
#include <stdexcept>
#include <vector>

#include "driven_chain.h"
#include "simbody_frames.h"

namespace tfservo::robot
{
namespace
{
SimTK::MassProperties massProperties(const UrdfInertial& in)
{
	// Simbody wants the inertia about the body origin, and shifts it back to
	// the centre of mass itself: for a (nearly) point mass that round trip can
	// round a zero principal moment below zero, which it refuses. A floor of a
	// few roundings of m |c|^2 on every moment keeps the body a body's (the
	// triangle inequality holds for equal additions) and changes nothing else.
	const Eigen::Vector3d c = in.com;
	const double floor = 64 * std::numeric_limits<double>::epsilon() * in.mass * c.squaredNorm();
	const Eigen::Matrix3d I = in.inertia + floor * Eigen::Matrix3d::Identity() +
							  in.mass * (c.squaredNorm() * Eigen::Matrix3d::Identity() - c * c.transpose());
	return SimTK::MassProperties(
		in.mass, toSimTK(c), SimTK::Inertia(I(0, 0), I(1, 1), I(2, 2), I(0, 1), I(0, 2), I(1, 2)));
}
}  // namespace

struct UrdfArm::Impl
{
	UrdfChain chain;
	Eigen::Isometry3d camera_mount;
	/// The camera in the last body's frame: camera_link's pose there, then the mount.
	Eigen::Isometry3d tip_to_camera;
	SimTK::MultibodySystem system;
	SimTK::SimbodyMatterSubsystem matter{system};
	SimTK::GeneralForceSubsystem forces{system};
	SimTK::State state;
	DrivenChain<Eigen::Dynamic, IdentityTransmission<Eigen::Dynamic>> joints;
	std::vector<SimTK::MobilizedBody> bodies;

	Impl(UrdfChain c, const Eigen::Isometry3d& mount, const Eigen::Vector3d& gravity_mps2)
		: chain(std::move(c)),
		  camera_mount(mount),
		  tip_to_camera(chain.tip_to_camera * mount),
		  joints(
			  system, matter, forces, state, gravity_mps2, IdentityTransmission<Eigen::Dynamic>{chain.jointCount()},
			  chain.jointCount())
	{
		const int n = chain.jointCount();
		if (n < kMinUrdfJoints || n > kMaxUrdfJoints)
			throw std::invalid_argument(
				"UrdfArm: the chain of " + chain.file + " has " + std::to_string(n) +
				" moving joints; the controller supports 6 and 7");
		bodies.reserve(chain.joints.size());
		for (const UrdfJoint& joint : chain.joints)
		{
			// A Pin turns about the common z axis of its inboard frame F and
			// outboard frame M, a Slider moves along their x: both frames are
			// the joint frame turned so that that axis is the URDF axis. At
			// q = 0, F = M and the child frame is parent * origin.
			const bool prismatic = joint.type == UrdfJointType::Prismatic;
			const SimTK::Rotation R_JA(SimTK::UnitVec3(toSimTK(joint.axis)), SimTK::CoordinateAxis(prismatic ? 0 : 2));
			const SimTK::Transform X_PF = toSimTK(joint.origin) * SimTK::Transform(R_JA);
			const SimTK::Transform X_BM(R_JA);
			SimTK::MobilizedBody& parent =
				bodies.empty() ? static_cast<SimTK::MobilizedBody&>(matter.Ground()) : bodies.back();
			const SimTK::Body::Rigid body(massProperties(joint.inertial));
			if (prismatic)
				bodies.push_back(SimTK::MobilizedBody::Slider(parent, X_PF, body, X_BM));
			else
				bodies.push_back(SimTK::MobilizedBody::Pin(parent, X_PF, body, X_BM));
		}
		system.realizeTopology();
		state = system.getDefaultState();
		system.realize(state, SimTK::Stage::Position);
	}

	/// Sets the state to q and realizes its positions: what every query at q starts with.
	void realizeAt(const ArmVector& q, const char* caller)
	{
		const int n = chain.jointCount();
		if (q.size() != n || !q.allFinite())
			throw std::invalid_argument(std::string(caller) + ": q must hold " + std::to_string(n) + " finite numbers");
		for (int j = 0; j < n; ++j) bodies[static_cast<std::size_t>(j)].setOneQ(state, 0, q[j]);
		system.realize(state, SimTK::Stage::Position);
	}

	bool prismatic(int j) const { return chain.joints[static_cast<std::size_t>(j)].type == UrdfJointType::Prismatic; }
};

UrdfArm::UrdfArm(UrdfChain chain, const Eigen::Isometry3d& camera_mount, const Eigen::Vector3d& gravity_mps2)
	: impl_(std::make_unique<Impl>(std::move(chain), camera_mount, gravity_mps2))
{}
UrdfArm::~UrdfArm() = default;
UrdfArm::UrdfArm(UrdfArm&&) noexcept = default;
UrdfArm& UrdfArm::operator=(UrdfArm&&) noexcept = default;

int UrdfArm::jointCount() const { return impl_->chain.jointCount(); }
const UrdfChain& UrdfArm::chain() const { return impl_->chain; }
const Eigen::Isometry3d& UrdfArm::cameraMount() const { return impl_->camera_mount; }

ArmKinematics UrdfArm::kinematics(const ArmVector& q, bool gradients)
{
	Impl& m = *impl_;
	m.realizeAt(q, "UrdfArm::kinematics");
	const int n = m.chain.jointCount();

	ArmKinematics k;
	k.fMc = toEigen(m.bodies.back().getBodyTransform(m.state)) * m.tip_to_camera;
	const Eigen::Vector3d camera_origin = k.fMc.translation();
	const Eigen::Matrix3d cRf = k.fMc.linear().transpose();
	k.J.resize(6, n);
	for (int j = 0; j < n; ++j)
		k.J.col(j) = mobilizerTwist(m.bodies[static_cast<std::size_t>(j)], m.state, m.prismatic(j), camera_origin, cRf);
	// Each mobilizer's twist is carried by the joints before it only (a Pin
	// keeps its axis, a Slider its direction, as the joint moves), so the
	// camera-frame columns are the chain's own twists that the bracket
	// formulas want (det Ad = 1 makes the frame irrelevant).
	if (n == 6) k.det_J = Matrix6d(k.J).determinant();
	if (!gradients)
	{
		k.manipulability = n == 6 ? std::abs(k.det_J) : std::sqrt((k.J * k.J.transpose()).determinant());
		return k;
	}
	const Manipulability w = chainManipulability(k.J);
	k.manipulability = w.w;
	k.dmanipulability_dq = w.dw_dq;
	if (n == 6) k.ddet_dq = chainDeterminantGradient(Matrix6d(k.J));
	return k;
}

std::vector<Eigen::Isometry3d> UrdfArm::bodyPoses(const ArmVector& q)
{
	Impl& m = *impl_;
	m.realizeAt(q, "UrdfArm::bodyPoses");
	std::vector<Eigen::Isometry3d> poses{Eigen::Isometry3d::Identity()};
	poses.reserve(m.bodies.size() + 1);
	for (const SimTK::MobilizedBody& body : m.bodies) poses.push_back(toEigen(body.getBodyTransform(m.state)));
	return poses;
}

void UrdfArm::placeAtRest(const ArmVector& q)
{
	Impl& m = *impl_;
	m.realizeAt(q, "UrdfArm::placeAtRest");
	m.state.setTime(0);
	m.joints.clearDrives();
	m.joints.writeJoints(q, ArmVector::Zero(q.size()));
}

void UrdfArm::stepDynamic(
	const DriveSettings<Eigen::Dynamic>& drive, const JointLimitsX& limits, JointLimitPolicy policy, HardStops& stops,
	const ArmVector& qdot_cmd, double dt, StepReportX& report)
{
	Impl& m = *impl_;
	// kinematics() and bodyPoses() may have moved the model's Q since: the
	// dynamics start from the driven state.
	m.joints.writeJoints(m.joints.q(), m.joints.qdot());
	m.joints.stepDynamic(drive, limits, policy, stops, qdot_cmd, dt, report);
}

const ArmVector& UrdfArm::drivenPositions() const { return impl_->joints.q(); }
const ArmVector& UrdfArm::drivenVelocities() const { return impl_->joints.qdot(); }

}  // namespace tfservo::robot
