#pragma once
/// A serial arm read from a URDF file: the chain of moving joints from a
/// base link to a camera link, fixed joints merged into the moving joints'
/// origins, with what a model, a controller and a view of the arm need.
/// SI units (m, rad, m/s, rad/s, N, N m, kg, kg m^2). No urdfdom type in
/// the interface: the parser stays private to the robot module.

#include <Eigen/Geometry>

#include <cstddef>
#include <stdexcept>
#include <string>
#include <vector>

namespace tfservo::robot
{
/// Bad URDF input: what() is one line naming the file, the element, the
/// offending value and what was expected.
class UrdfError : public std::runtime_error
{
   public:
	/// `element` as written in the file (`<joint name="joint3"> <axis>`),
	/// `found` the offending value as text (empty when something is
	/// missing), `expected` in words.
	UrdfError(std::string file, std::string element, std::string found, std::string expected);

	const std::string& file() const { return file_; }
	const std::string& element() const { return element_; }
	const std::string& found() const { return found_; }
	const std::string& expected() const { return expected_; }

   private:
	std::string file_, element_, found_, expected_;
};

enum class UrdfJointType
{
	Revolute,
	Continuous,	 ///< revolute without position limits
	Prismatic
};

/// Mass properties of the body a moving joint carries: its child link and
/// the links fixed to it along the chain, merged. Zero mass where the file
/// gives no inertial (kinematics never reads them).
struct UrdfInertial
{
	double mass = 0;  ///< kg
	Eigen::Vector3d com = Eigen::Vector3d::Zero();	///< centre of mass in the body frame (m)
	Eigen::Matrix3d inertia = Eigen::Matrix3d::Zero();	///< about the centre of mass, body axes (kg m^2)
};

struct UrdfJoint
{
	std::string name;
	UrdfJointType type = UrdfJointType::Revolute;
	/// The joint frame at q = 0 in the previous moving joint's child frame
	/// (base_link's frame for the first joint), the fixed joints between them
	/// composed in.
	Eigen::Isometry3d origin = Eigen::Isometry3d::Identity();
	/// Unit axis in the joint frame: child = previous * origin * motion(axis, q).
	Eigen::Vector3d axis = Eigen::Vector3d::UnitZ();
	double lower = 0, upper = 0;  ///< position limits (rad or m); -inf, +inf for continuous
	/// The <limit>'s velocity (rad/s or m/s) and effort (N m or N) as written,
	/// 0 without a <limit>: 0 or less is none given (files write 0 or -1 so).
	double velocity = 0;
	double effort = 0;
	std::string child_link;
	UrdfInertial inertial;
};

enum class UrdfGeometryType
{
	Box,
	Cylinder,  ///< along its local z
	Sphere,
	Mesh
};

struct UrdfGeometry
{
	UrdfGeometryType type = UrdfGeometryType::Box;
	Eigen::Vector3d box_size = Eigen::Vector3d::Zero();	 ///< m
	double radius = 0;	///< cylinder, sphere (m)
	double length = 0;	///< cylinder (m)
	std::string mesh_filename;	///< as written (may be a package:// URI)
	/// The mesh file it names, absolute, inside the URDF's folder or package
	/// (docs/robots.md); empty for a URI of another scheme (http://, model://).
	std::string mesh_path;
	Eigen::Vector3d mesh_scale = Eigen::Vector3d::Ones();
};

/// A visual of a link along the chain, for drawing the arm.
struct UrdfVisual
{
	std::string link;
	/// The body that carries it: 0 for base_link and the links fixed to it,
	/// i for the child of moving joint i (1-based) and the links fixed to it.
	int body = 0;
	/// The visual's frame in that body's frame (link pose and visual origin).
	Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
	UrdfGeometry geometry;
};

struct UrdfChain
{
	std::string file, base_link, camera_link;
	std::vector<UrdfJoint> joints;	///< base to camera, moving joints only
	/// camera_link in the last moving joint's child frame.
	Eigen::Isometry3d tip_to_camera = Eigen::Isometry3d::Identity();
	std::vector<UrdfVisual> visuals;

	int jointCount() const { return static_cast<int>(joints.size()); }
};

/// The joint counts the controller supports.
constexpr int kMinUrdfJoints = 6, kMaxUrdfJoints = 7;

/// The largest numbers the loader takes (UrdfError beyond): far above any
/// robot's, and where the loop's arithmetic (ranges, squares, degrees,
/// Simbody's inertias) stays finite.
constexpr double kMaxUrdfPosition = 1e3;  ///< |lower|, |upper| (rad or m); origins and visual sizes (m)
constexpr double kMaxUrdfRate = 1e6;  ///< <limit> velocity (rad/s or m/s)
constexpr double kMaxUrdfEffort = 1e6;	///< <limit> effort (N m or N)
/// The text's bounds, checked before the XML parser reads it: a URDF nests 4
/// to 6 elements deep (robot, link, visual, geometry, mesh) and the largest
/// files of real robots are a few megabytes. The parser (TinyXML 2.6 under
/// urdfdom) recurses once per level, about 225 bytes of stack each: 1,000
/// levels take 0.2 MB, 37,000 overflowed an 8 MB stack.
constexpr std::size_t kMaxUrdfXmlDepth = 1000;
constexpr std::size_t kMaxUrdfBytes = std::size_t{16} << 20;

/// What servo = dynamic needs of the chain and it lacks: the first moving
/// body (a joint's child link and the links fixed to it) without a mass > 0
/// and a positive-definite inertia, for which the arm's mass matrix would be
/// singular, as words naming the link; empty when every body has them.
std::string missingInertial(const UrdfChain& chain);

/// Reads `file` (URDF, parsed by liburdfdom) and returns the chain from
/// `base_link` to `camera_link`. Throws UrdfError for a missing or
/// unreadable file, a document that is not XML or not URDF (urdfdom's own
/// console output is captured, never printed), an unknown link (with the
/// closest link name), no path between the links, a floating, planar or
/// mimic joint on the chain, limits with lower > upper, non-finite or
/// absurd numbers (beyond the bounds above, a zero axis, an inertia no body
/// has), and a moving-joint count other than 6 or 7. The text is checked
/// before it is parsed: at most 16 MiB, UTF-8, elements nested at most
/// 1,000 deep (deeper ones overflow the XML parser's stack).
UrdfChain loadUrdfChain(const std::string& file, const std::string& base_link, const std::string& camera_link);

}  // namespace tfservo::robot
