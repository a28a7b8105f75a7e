#pragma once
/// KDL's model of a URDF file, the tests' independent reference for the
/// arms: the chain built here from urdfdom's model (not from tfservo's
/// loadUrdfChain), its forward kinematics, camera Jacobian (in the camera
/// frame, as tfservo's), manipulability and det J, and its rigid-body
/// dynamics (mass matrix, gravity torques) from the links' <inertial>s. For
/// the tests only: liborocos-kdl is a test dependency.

#include <tfservo/core/joints.h>

#include <Eigen/Cholesky>
#include <Eigen/Geometry>
#include <Eigen/LU>
#include <Eigen/QR>
#include <kdl/chain.hpp>
#include <kdl/chaindynparam.hpp>
#include <kdl/chainfksolverpos_recursive.hpp>
#include <kdl/chainjnttojacsolver.hpp>
#include <urdf_parser/urdf_parser.h>

#include <stdexcept>
#include <string>
#include <vector>

namespace tfservo::test
{
inline KDL::Frame toKdl(const urdf::Pose& p)
{
	return KDL::Frame(
		KDL::Rotation::Quaternion(p.rotation.x, p.rotation.y, p.rotation.z, p.rotation.w),
		KDL::Vector(p.position.x, p.position.y, p.position.z));
}

inline KDL::Frame toKdl(const Eigen::Isometry3d& T)
{
	const Eigen::Matrix3d R = T.linear();
	return KDL::Frame(
		KDL::Rotation(R(0, 0), R(0, 1), R(0, 2), R(1, 0), R(1, 1), R(1, 2), R(2, 0), R(2, 1), R(2, 2)),
		KDL::Vector(T.translation().x(), T.translation().y(), T.translation().z()));
}

inline Eigen::Matrix4d toEigen(const KDL::Frame& F)
{
	Eigen::Matrix4d T = Eigen::Matrix4d::Identity();
	for (int r = 0; r < 3; ++r)
	{
		for (int c = 0; c < 3; ++c) T(r, c) = F.M(r, c);
		T(r, 3) = F.p(r);
	}
	return T;
}

/// A link's <inertial> as KDL holds it: the centre of mass in the link frame
/// and the inertia about it in the link's axes (the URDF gives it in the
/// axes of the inertial's own origin: R I R^T).
inline KDL::RigidBodyInertia kdlInertia(const urdf::Link& link)
{
	if (!link.inertial) return KDL::RigidBodyInertia::Zero();
	const urdf::Inertial& in = *link.inertial;
	const urdf::Rotation& r = in.origin.rotation;
	const Eigen::Matrix3d R = Eigen::Quaterniond(r.w, r.x, r.y, r.z).toRotationMatrix();
	Eigen::Matrix3d I;
	I << in.ixx, in.ixy, in.ixz, in.ixy, in.iyy, in.iyz, in.ixz, in.iyz, in.izz;
	const Eigen::Matrix3d I_link = R * I * R.transpose();
	const urdf::Vector3& c = in.origin.position;
	return KDL::RigidBodyInertia(
		in.mass, KDL::Vector(c.x, c.y, c.z),
		KDL::RotationalInertia(I_link(0, 0), I_link(1, 1), I_link(2, 2), I_link(0, 1), I_link(0, 2), I_link(1, 2)));
}

/// KDL's chain from `base` to `tip` of urdfdom's model, one segment per URDF
/// joint (as kdl_parser builds it: the joint's axis and origin in the parent
/// frame, the segment's tip frame the joint origin, the child link's
/// inertia), then the camera mount.
inline KDL::Chain kdlChain(
	const std::string& file, const std::string& base, const std::string& tip, const Eigen::Isometry3d& camera_mount)
{
	const urdf::ModelInterfaceSharedPtr model = urdf::parseURDFFile(file);
	if (!model) throw std::runtime_error("urdfdom cannot read " + file);
	std::vector<urdf::JointConstSharedPtr> joints;
	for (auto link = model->getLink(tip); link->name != base; link = link->getParent())
		joints.insert(joints.begin(), link->parent_joint);
	KDL::Chain chain;
	for (const auto& j : joints)
	{
		const KDL::Frame F = toKdl(j->parent_to_joint_origin_transform);
		const KDL::Vector axis = F.M * KDL::Vector(j->axis.x, j->axis.y, j->axis.z);
		KDL::Joint joint(j->name, KDL::Joint::Fixed);
		if (j->type == urdf::Joint::REVOLUTE || j->type == urdf::Joint::CONTINUOUS)
			joint = KDL::Joint(j->name, F.p, axis / axis.Norm(), KDL::Joint::RotAxis);
		else if (j->type == urdf::Joint::PRISMATIC)
			joint = KDL::Joint(j->name, F.p, axis / axis.Norm(), KDL::Joint::TransAxis);
		chain.addSegment(KDL::Segment(j->child_link_name, joint, F, kdlInertia(*model->getLink(j->child_link_name))));
	}
	chain.addSegment(KDL::Segment("camera", KDL::Joint(KDL::Joint::Fixed), toKdl(camera_mount)));
	return chain;
}

/// KDL's answer at q: fMc, and the camera Jacobian in the camera frame (KDL
/// gives it in the base frame with the reference point at the tip, the
/// camera origin: only the rotation to the camera frame is left).
struct KdlModel
{
	KDL::Chain chain;
	KDL::ChainFkSolverPos_recursive fk{chain};
	KDL::ChainJntToJacSolver jac{chain};

	KdlModel(
		const std::string& file, const std::string& base, const std::string& tip, const Eigen::Isometry3d& camera_mount)
		: chain(kdlChain(file, base, tip, camera_mount))
	{}

	void at(const JointVectorX& q, Eigen::Matrix4d& fMc, Eigen::MatrixXd& J)
	{
		KDL::JntArray jq(chain.getNrOfJoints());
		for (int i = 0; i < q.size(); ++i) jq(i) = q[i];
		KDL::Frame F;
		if (fk.JntToCart(jq, F) < 0) throw std::runtime_error("KDL forward kinematics failed");
		KDL::Jacobian jac_base(chain.getNrOfJoints());
		if (jac.JntToJac(jq, jac_base) < 0) throw std::runtime_error("KDL Jacobian failed");
		fMc = toEigen(F);
		const Eigen::Matrix3d cRf = fMc.topLeftCorner<3, 3>().transpose();
		J = jac_base.data;
		J.topRows<3>() = cRf * jac_base.data.topRows<3>();
		J.bottomRows<3>() = cRf * jac_base.data.bottomRows<3>();
	}
	double manipulability(const JointVectorX& q)
	{
		Eigen::Matrix4d fMc;
		Eigen::MatrixXd J;
		at(q, fMc, J);
		// sqrt(det(J J^T)) = |det R| of J^T = Q R (Householder): forming J J^T
		// would square J's condition number (relative errors of 1e-10 in w
		// at ordinary q, 1e-9 instead of 0 at a singular one).
		const Eigen::MatrixXd R = Eigen::HouseholderQR<Eigen::MatrixXd>(J.transpose()).matrixQR();
		return std::abs(R.diagonal().prod());
	}
	double determinant(const JointVectorX& q)
	{
		Eigen::Matrix4d fMc;
		Eigen::MatrixXd J;
		at(q, fMc, J);
		return J.determinant();
	}
	/// The joint accelerations of the arm let go at rest at q: M(q) qddot =
	/// -g(q), gravity `gravity_mps2` in the base frame.
	Eigen::VectorXd freeFallAcceleration(const JointVectorX& q, const Eigen::Vector3d& gravity_mps2)
	{
		KDL::ChainDynParam dynamics(chain, KDL::Vector(gravity_mps2.x(), gravity_mps2.y(), gravity_mps2.z()));
		const unsigned n = chain.getNrOfJoints();
		KDL::JntArray jq(n), g(n);
		for (int i = 0; i < q.size(); ++i) jq(i) = q[i];
		KDL::JntSpaceInertiaMatrix M(n);
		if (dynamics.JntToMass(jq, M) < 0 || dynamics.JntToGravity(jq, g) < 0)
			throw std::runtime_error("KDL dynamics failed");
		return M.data.ldlt().solve(-g.data);
	}
};

}  // namespace tfservo::test
