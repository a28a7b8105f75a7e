#include "tfservo/robot/UrdfChain.h"

#include <tfservo/core/text.h>
#include <tfservo/core/units.h>

#include <Eigen/Eigenvalues>
#include <console_bridge/console.h>
#include <urdf_model/model.h>
#include <urdf_parser/urdf_parser.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <mutex>
#include <unordered_set>

#include "xml_nesting.h"

namespace tfservo::robot
{
namespace
{
std::string formatMessage(
	const std::string& file, const std::string& element, const std::string& found, const std::string& expected)
{
	// file: element = 'found': expected ...   (on one line whatever the parts hold)
	std::string msg = clippedForMessage(file) + ": " + clippedForMessage(element);
	msg += found.empty() ? ": missing" : " = '" + clippedForMessage(found) + "'";
	return oneLine(msg + ": expected " + expected);
}

/// urdfdom reports through console_bridge (stderr by default): while it
/// parses, its messages are kept here instead, for our one-line error. The
/// handler is process-wide: one parse at a time swaps it.
class CapturedConsole : public console_bridge::OutputHandler
{
   public:
	CapturedConsole() : lock_(mutex()), previous_(console_bridge::getOutputHandler())
	{
		console_bridge::useOutputHandler(this);
	}
	~CapturedConsole() override { console_bridge::useOutputHandler(previous_); }
	CapturedConsole(const CapturedConsole&) = delete;
	CapturedConsole& operator=(const CapturedConsole&) = delete;

	void log(const std::string& text, console_bridge::LogLevel level, const char*, int) override
	{
		if (level >= console_bridge::CONSOLE_BRIDGE_LOG_WARN) messages_.push_back(oneLine(text));
	}
	bool said(const std::string& part) const
	{
		return std::any_of(messages_.begin(), messages_.end(), [&](const std::string& m) {
			return m.find(part) != std::string::npos;
		});
	}
	std::string text() const
	{
		std::string all;
		for (const auto& m : messages_) all += (all.empty() ? "" : "; ") + m;
		return all;
	}

   private:
	static std::mutex& mutex()
	{
		static std::mutex m;
		return m;
	}
	std::lock_guard<std::mutex> lock_;
	console_bridge::OutputHandler* previous_;
	std::vector<std::string> messages_;
};

std::string numbers(std::initializer_list<double> values)
{
	std::string text;
	for (const double v : values) text += (text.empty() ? "" : " ") + formatDouble(v);
	return text;
}

std::string jointElement(const std::string& name) { return "<joint name=\"" + name + "\">"; }

Eigen::Isometry3d toEigen(const urdf::Pose& pose)
{
	Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
	const urdf::Rotation& r = pose.rotation;
	T.linear() = Eigen::Quaterniond(r.w, r.x, r.y, r.z).toRotationMatrix();
	T.translation() << pose.position.x, pose.position.y, pose.position.z;
	return T;
}

urdf::ModelInterfaceSharedPtr parseFile(const std::string& file)
{
	std::error_code ec;
	const auto status = std::filesystem::status(file, ec);
	if (!std::filesystem::exists(status))
		throw UrdfError(file, "file", "", "an existing URDF file (" + (ec ? ec.message() : "no such file") + ")");
	if (!std::filesystem::is_regular_file(status)) throw UrdfError(file, "file", "not a regular file", "a URDF file");
	const auto tooLarge = [&](std::uintmax_t bytes) {
		return UrdfError(
			file, "file", std::to_string(bytes) + " bytes",
			"a URDF file of at most " + std::to_string(kMaxUrdfBytes) + " bytes (16 MiB)");
	};
	if (const std::uintmax_t size = std::filesystem::file_size(file, ec); !ec && size > kMaxUrdfBytes)
		throw tooLarge(size);
	std::ifstream in(file, std::ios::binary);
	if (!in.is_open()) throw UrdfError(file, "file", "unreadable", "a URDF file this process can read");
	// Read up to the limit whatever the size said (the file may grow).
	std::string text;
	std::vector<char> chunk(1 << 16);
	while (in.read(chunk.data(), static_cast<std::streamsize>(chunk.size())) || in.gcount() > 0)
	{
		text.append(chunk.data(), static_cast<std::size_t>(in.gcount()));
		if (text.size() > kMaxUrdfBytes) throw tooLarge(text.size());
	}
	if (in.bad()) throw UrdfError(file, "file", "unreadable", "a URDF file this process can read");
	checkXmlNesting(text, file);

	CapturedConsole console;
	urdf::ModelInterfaceSharedPtr model;
	try
	{
		model = urdf::parseURDF(text);
	}
	catch (const std::exception& e)
	{
		throw UrdfError(file, "<robot>", e.what(), "a URDF document liburdfdom reads");
	}
	if (model) return model;
	if (console.said("Could not find the 'robot' element"))
		throw UrdfError(file, "<robot>", "", "a URDF document: an XML file whose root element is <robot>");
	if (console.said("Error parsing XML") || console.said("Error document") || console.said("Error reading") ||
		console.said("Failed to parse"))
		throw UrdfError(file, "document", console.text(), "an XML document (a URDF file)");
	// urdfdom names the joint or link it refused as "joint [name]" in its
	// messages: name the element as the file writes it.
	const std::string said = console.text();
	std::string element = "<robot>";
	for (const char* kind : {"joint", "link"})
	{
		const std::size_t at = said.find(std::string(kind) + " [");
		const std::size_t end = at == std::string::npos ? at : said.find(']', at);
		if (end == std::string::npos) continue;
		const std::size_t name = at + std::string(kind).size() + 2;
		element = "<" + std::string(kind) + " name=\"" + said.substr(name, end - name) + "\">";
		break;
	}
	throw UrdfError(file, element, said, "an element liburdfdom reads (its message quoted)");
}

std::vector<std::string> linkNames(const urdf::ModelInterface& model)
{
	std::vector<std::string> names;
	for (const auto& entry : model.links_) names.push_back(entry.first);
	return names;
}

urdf::LinkConstSharedPtr requireLink(
	const urdf::ModelInterface& model, const std::string& file, const std::string& role, const std::string& name)
{
	if (auto link = model.getLink(name)) return link;
	throw UrdfError(
		file, role, name,
		"the name of a <link> of the file (did you mean '" + closestMatch(name, linkNames(model)) + "'?)");
}

/// The joints from `base` down to `tip`, in that order: one step per link
/// above `tip` (each link knows the joint it hangs from), so that a chain of
/// 100,000 fixed joints is walked in linear time.
std::vector<urdf::JointConstSharedPtr> pathFromBase(
	const urdf::ModelInterface& model, const std::string& file, const std::string& base, const std::string& tip)
{
	std::vector<urdf::JointConstSharedPtr> path;
	std::unordered_set<const urdf::Link*> seen;
	const auto ancestors = [&] {
		std::string names;
		for (const auto& joint : path) names += (names.empty() ? "'" : ", '") + joint->parent_link_name + "'";
		return names.empty() ? std::string("none") : names;
	};
	for (urdf::LinkConstSharedPtr link = model.getLink(tip); link->name != base;)
	{
		seen.insert(link.get());
		const urdf::JointConstSharedPtr joint = link->parent_joint;
		if (!joint)
			throw UrdfError(
				file, "chain", base + " -> " + tip,
				"base link '" + base + "' to be an ancestor of camera link '" + tip + "' (the links above '" + tip +
					"': " + ancestors() + ")");
		path.push_back(joint);
		link = model.getLink(joint->parent_link_name);
		// urdfdom accepts a loop of links that does not reach the root.
		if (seen.count(link.get()))
			throw UrdfError(
				file, jointElement(joint->name) + " <parent> link", link->name,
				"a tree of links: the links above '" + tip + "' come back to '" + link->name + "'");
	}
	std::reverse(path.begin(), path.end());
	return path;
}

void checkOrigin(const urdf::Joint& joint, const std::string& file)
{
	const urdf::Vector3& p = joint.parent_to_joint_origin_transform.position;
	const urdf::Rotation& r = joint.parent_to_joint_origin_transform.rotation;
	const bool finite = std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z) && std::isfinite(r.x) &&
						std::isfinite(r.y) && std::isfinite(r.z) && std::isfinite(r.w);
	if (!finite || std::sqrt(p.x * p.x + p.y * p.y + p.z * p.z) > kMaxUrdfPosition)
		throw UrdfError(
			file, jointElement(joint.name) + " <origin> xyz", numbers({p.x, p.y, p.z}),
			"finite coordinates within 1000 m of the parent link's frame (m)");
}

Eigen::Vector3d unitAxis(const urdf::Joint& joint, const std::string& file)
{
	// stableNorm: the norm of a direction such as (1e308 -1 0) overflows.
	const Eigen::Vector3d axis(joint.axis.x, joint.axis.y, joint.axis.z);
	if (!axis.allFinite() || !(axis.stableNorm() > 1e-9))
		throw UrdfError(
			file, jointElement(joint.name) + " <axis> xyz", numbers({axis.x(), axis.y(), axis.z()}),
			"a finite, non-zero direction");
	return axis.stableNormalized();
}

UrdfJoint movingJoint(const urdf::Joint& joint, const std::string& file)
{
	UrdfJoint out;
	out.name = joint.name;
	out.type = joint.type == urdf::Joint::PRISMATIC	   ? UrdfJointType::Prismatic
			   : joint.type == urdf::Joint::CONTINUOUS ? UrdfJointType::Continuous
													   : UrdfJointType::Revolute;
	out.axis = unitAxis(joint, file);
	out.child_link = joint.child_link_name;
	constexpr double inf = std::numeric_limits<double>::infinity();
	out.lower = -inf;
	out.upper = inf;
	if (!joint.limits)
	{
		if (out.type != UrdfJointType::Continuous)
			throw UrdfError(file, jointElement(joint.name) + " <limit>", "", "position limits (lower, upper)");
		return out;
	}
	const urdf::JointLimits& lim = *joint.limits;
	const std::string limit = jointElement(joint.name) + " <limit>";
	const bool prismatic = out.type == UrdfJointType::Prismatic;
	// Far beyond any robot's, and where the arithmetic of the limits (their
	// range, its square, degrees) stays finite. A speed or an effort of 0 or
	// less is a file's way of giving none.
	if (!(std::isfinite(lim.velocity) && lim.velocity <= kMaxUrdfRate))
		throw UrdfError(
			file, limit + " velocity", formatDouble(lim.velocity),
			std::string("a speed of at most 1e6 ") + (prismatic ? "m/s" : "rad/s") +
				" (0 or less: none, [robot] dq_max gives it)");
	if (!(std::isfinite(lim.effort) && lim.effort <= kMaxUrdfEffort))
		throw UrdfError(
			file, limit + " effort", formatDouble(lim.effort),
			std::string("an effort of at most 1e6 ") + (prismatic ? "N" : "N m") +
				" (0 or less: none, [robot] dynamic_effort_max gives it)");
	out.velocity = lim.velocity;
	out.effort = lim.effort;
	if (out.type == UrdfJointType::Continuous) return out;	// a continuous joint's lower and upper mean nothing
	if (!(std::abs(lim.lower) <= kMaxUrdfPosition && std::abs(lim.upper) <= kMaxUrdfPosition && lim.lower <= lim.upper))
		throw UrdfError(
			file, limit + " lower upper", numbers({lim.lower, lim.upper}),
			std::string("limits within +-1000 ") + (prismatic ? "m" : "rad") + " with lower <= upper");
	out.lower = lim.lower;
	out.upper = lim.upper;
	return out;
}

/// A link's inertia about its centre of mass, refused unless it is a
/// body's: a finite mass in [0, 1e6] kg, principal moments >= 0 that satisfy
/// the triangle inequality, entries within 1e6 kg m^2 (the merged bodies
/// then pass Simbody's own check, which is looser).
Eigen::Matrix3d checkedInertia(const urdf::Link& link, const std::string& file)
{
	const urdf::Inertial& in = *link.inertial;
	const std::string element = "<link name=\"" + link.name + "\"> <inertial>";
	constexpr double kMaxMass_kg = 1e6, kMaxInertia = 1e6;
	if (!(in.mass >= 0 && in.mass <= kMaxMass_kg))
		throw UrdfError(file, element + " <mass> value", numbers({in.mass}), "a finite mass in [0, 1e6] kg");
	const urdf::Vector3& c = in.origin.position;
	if (!(std::sqrt(c.x * c.x + c.y * c.y + c.z * c.z) <= kMaxUrdfPosition))
		throw UrdfError(
			file, element + " <origin> xyz", numbers({c.x, c.y, c.z}),
			"finite coordinates within 1000 m of the link's frame (m)");
	Eigen::Matrix3d I;
	I << in.ixx, in.ixy, in.ixz, in.ixy, in.iyy, in.iyz, in.ixz, in.iyz, in.izz;
	const auto fail = [&] {
		throw UrdfError(
			file, element + " <inertia> ixx ixy ixz iyy iyz izz",
			numbers({in.ixx, in.ixy, in.ixz, in.iyy, in.iyz, in.izz}),
			"a body's inertia (kg m^2): principal moments >= 0 within the triangle inequality, entries within 1e6");
	};
	if (!I.allFinite() || I.cwiseAbs().maxCoeff() > kMaxInertia) fail();
	const Eigen::Vector3d moments =
		Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(I, Eigen::EigenvaluesOnly).eigenvalues();
	// Rounding of the eigenvalues only, far below Simbody's sqrt(eps) slop.
	const double slop = 1e-12 * std::max(I.trace(), 1e-300);
	for (int k = 0; k < 3; ++k)
		if (moments[k] < -slop || moments[k] > moments[(k + 1) % 3] + moments[(k + 2) % 3] + slop) fail();
	return I;
}

/// Adds a link's inertial, its frame at `body_link` in the body frame.
void addInertial(
	UrdfInertial& body, const urdf::Link& link, const Eigen::Isometry3d& body_link, const std::string& file)
{
	if (!link.inertial) return;
	const Eigen::Matrix3d I = checkedInertia(link, file);
	const urdf::Inertial& in = *link.inertial;
	if (in.mass == 0) return;
	const Eigen::Isometry3d frame = body_link * toEigen(in.origin);
	const Eigen::Matrix3d I_body = frame.linear() * I * frame.linear().transpose();
	// Both about the merged centre of mass (parallel axis theorem).
	const double mass = body.mass + in.mass;
	const Eigen::Vector3d com = (body.mass * body.com + in.mass * frame.translation()) / mass;
	const auto shifted = [&](const Eigen::Matrix3d& I_c, double m, const Eigen::Vector3d& c) {
		const Eigen::Vector3d d = c - com;
		return Eigen::Matrix3d(I_c + m * (d.squaredNorm() * Eigen::Matrix3d::Identity() - d * d.transpose()));
	};
	body.inertia = shifted(body.inertia, body.mass, body.com) + shifted(I_body, in.mass, frame.translation());
	body.mass = mass;
	body.com = com;
}

namespace fs = std::filesystem;

/// Whether `path` is `root` or inside it (both canonical).
bool within(const fs::path& path, const fs::path& root)
{
	auto p = path.begin();
	for (auto r = root.begin(); r != root.end(); ++r, ++p)
		if (p == path.end() || *p != *r) return false;
	return true;
}

/// Where a mesh of `urdf_file` is read: `package://NAME/rest` in the ROS
/// package the URDF is in (the folder NAME above it that holds a package.xml:
/// NAME/urdf/arm.urdf, NAME/meshes/...) or, outside one, in the URDF's
/// folder; a relative path or `file://` in the URDF's folder. Empty for
/// another scheme (nothing to read). A path that leaves its folder (`..`, an
/// absolute path elsewhere, a link to elsewhere) is refused: a URDF names
/// files of its own only.
std::string meshPath(const std::string& urdf_file, const std::string& filename, const std::string& element)
{
	std::error_code ec;
	const fs::path folder = fs::absolute(urdf_file).lexically_normal().parent_path();
	fs::path root = folder, path;
	const std::string package = "package://", file_scheme = "file://";
	if (filename.rfind(package, 0) == 0)
	{
		const std::string rest = filename.substr(package.size());
		const std::string name = rest.substr(0, rest.find('/'));
		for (fs::path up = folder; !name.empty() && up != up.parent_path(); up = up.parent_path())
			if (up.filename() == name && fs::is_regular_file(up / "package.xml", ec))
			{
				root = up;
				break;
			}
		path = root / (rest.size() > name.size() ? rest.substr(name.size() + 1) : "");
	}
	else if (filename.rfind(file_scheme, 0) == 0)
		path = folder / filename.substr(file_scheme.size());
	else if (const std::size_t scheme = filename.find("://");
			 scheme != std::string::npos && scheme > 0 &&
			 std::all_of(filename.begin(), filename.begin() + static_cast<std::ptrdiff_t>(scheme), [](char c) {
				 return std::isalnum(static_cast<unsigned char>(c)) || c == '+' || c == '-' || c == '.';
			 }))
		return {};
	else
		path = folder / filename;  // an absolute filename replaces the folder
	std::error_code root_ec, path_ec;
	const fs::path real_root = fs::weakly_canonical(root, root_ec), real = fs::weakly_canonical(path, path_ec);
	if (root_ec || path_ec || !within(real, real_root))
		throw UrdfError(
			urdf_file, element, filename,
			"a mesh file inside " + (root_ec ? root : real_root).string() +
				" (relative to the URDF; package://NAME/ in the ROS package NAME the URDF is in, else in its "
				"folder), not " +
				(path_ec ? path : real).string());
	return real.string();
}

/// A visual's numbers, refused beyond the loader's bounds: MRPT draws them
/// in floats, and a size of 1e308 is infinite there.
void checkVisual(const urdf::Visual& visual, const std::string& element, const std::string& file)
{
	const urdf::Vector3& p = visual.origin.position;
	if (!(std::sqrt(p.x * p.x + p.y * p.y + p.z * p.z) <= kMaxUrdfPosition))
		throw UrdfError(
			file, element + " <origin> xyz", numbers({p.x, p.y, p.z}),
			"finite coordinates within 1000 m of the link's frame (m)");
	const auto sizes = [&](const char* what, std::initializer_list<double> values, double lowest) {
		for (const double v : values)
			if (!(v >= lowest && v <= kMaxUrdfPosition))
				throw UrdfError(
					file, element + " <geometry> " + what, numbers(values),
					lowest < 0 ? "factors within +-1000" : "sizes in [0, 1000] m");
	};
	const urdf::Geometry& g = *visual.geometry;
	switch (g.type)
	{
		case urdf::Geometry::BOX: {
			const urdf::Vector3& d = static_cast<const urdf::Box&>(g).dim;
			sizes("<box> size", {d.x, d.y, d.z}, 0);
			break;
		}
		case urdf::Geometry::CYLINDER: {
			const auto& c = static_cast<const urdf::Cylinder&>(g);
			sizes("<cylinder> radius length", {c.radius, c.length}, 0);
			break;
		}
		case urdf::Geometry::SPHERE: sizes("<sphere> radius", {static_cast<const urdf::Sphere&>(g).radius}, 0); break;
		case urdf::Geometry::MESH: {
			const urdf::Vector3& k = static_cast<const urdf::Mesh&>(g).scale;
			sizes("<mesh> scale", {k.x, k.y, k.z}, -kMaxUrdfPosition);
			break;
		}
	}
}

void addVisuals(
	std::vector<UrdfVisual>& out, const urdf::Link& link, int body, const Eigen::Isometry3d& body_link,
	const std::string& file)
{
	for (const auto& visual : link.visual_array)
	{
		if (!visual || !visual->geometry) continue;
		const std::string element = "<link name=\"" + link.name + "\"> <visual>";
		checkVisual(*visual, element, file);
		UrdfVisual v;
		v.link = link.name;
		v.body = body;
		v.pose = body_link * toEigen(visual->origin);
		const urdf::Geometry& g = *visual->geometry;
		switch (g.type)
		{
			case urdf::Geometry::BOX: {
				const auto& box = static_cast<const urdf::Box&>(g);
				v.geometry.type = UrdfGeometryType::Box;
				v.geometry.box_size << box.dim.x, box.dim.y, box.dim.z;
				break;
			}
			case urdf::Geometry::CYLINDER: {
				const auto& cylinder = static_cast<const urdf::Cylinder&>(g);
				v.geometry.type = UrdfGeometryType::Cylinder;
				v.geometry.radius = cylinder.radius;
				v.geometry.length = cylinder.length;
				break;
			}
			case urdf::Geometry::SPHERE:
				v.geometry.type = UrdfGeometryType::Sphere;
				v.geometry.radius = static_cast<const urdf::Sphere&>(g).radius;
				break;
			case urdf::Geometry::MESH: {
				const auto& mesh = static_cast<const urdf::Mesh&>(g);
				v.geometry.type = UrdfGeometryType::Mesh;
				v.geometry.mesh_filename = mesh.filename;
				v.geometry.mesh_path = meshPath(file, mesh.filename, element + " <mesh> filename");
				v.geometry.mesh_scale << mesh.scale.x, mesh.scale.y, mesh.scale.z;
				break;
			}
		}
		out.push_back(std::move(v));
	}
}
}  // namespace

UrdfError::UrdfError(std::string file, std::string element, std::string found, std::string expected)
	: std::runtime_error(formatMessage(file, element, found, expected)),
	  file_(std::move(file)),
	  element_(std::move(element)),
	  found_(std::move(found)),
	  expected_(std::move(expected))
{}

namespace
{
/// urdfdom links hold their children by shared_ptr: the model of a file
/// whose links loop (refused, but parsed) would hold itself and leak.
struct ModelReleaser
{
	const urdf::ModelInterfaceSharedPtr& model;
	~ModelReleaser()
	{
		for (auto& [name, link] : model->links_)
		{
			link->child_links.clear();
			link->child_joints.clear();
		}
	}
};
}  // namespace

std::string missingInertial(const UrdfChain& chain)
{
	for (const UrdfJoint& joint : chain.joints)
	{
		const UrdfInertial& in = joint.inertial;
		const double least_moment =
			Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(in.inertia, Eigen::EigenvaluesOnly).eigenvalues()[0];
		if (!(in.mass > 0 && least_moment > 0))
			return "<link name=\"" + joint.child_link + "\"> (with the links fixed to it) has " +
				   (in.mass > 0 ? "an inertia with a zero principal moment" : "no mass") +
				   ": the mass matrix would be singular";
	}
	return {};
}

UrdfChain loadUrdfChain(const std::string& file, const std::string& base_link, const std::string& camera_link)
{
	const urdf::ModelInterfaceSharedPtr model = parseFile(file);
	const ModelReleaser release{model};
	const urdf::LinkConstSharedPtr base = requireLink(*model, file, "base link", base_link);
	requireLink(*model, file, "camera link", camera_link);

	UrdfChain chain;
	chain.file = file;
	chain.base_link = base_link;
	chain.camera_link = camera_link;
	// The current link's frame in the frame of the body carrying it (base_link
	// or the last moving joint's child): the fixed joints since compose in.
	Eigen::Isometry3d body_link = Eigen::Isometry3d::Identity();
	addVisuals(chain.visuals, *base, 0, body_link, file);
	std::string moving_names;
	for (const urdf::JointConstSharedPtr& joint : pathFromBase(*model, file, base_link, camera_link))
	{
		checkOrigin(*joint, file);
		const std::string element = jointElement(joint->name);
		switch (joint->type)
		{
			case urdf::Joint::REVOLUTE:
			case urdf::Joint::CONTINUOUS:
			case urdf::Joint::PRISMATIC:
				if (joint->mimic)
					throw UrdfError(
						file, element + " <mimic> joint", joint->mimic->joint_name,
						"no mimic joint between " + base_link + " and " + camera_link +
							" (the controller drives every joint of the chain on its own)");
				chain.joints.push_back(movingJoint(*joint, file));
				chain.joints.back().origin = body_link * toEigen(joint->parent_to_joint_origin_transform);
				body_link.setIdentity();
				moving_names += (moving_names.empty() ? "" : ", ") + joint->name;
				break;
			case urdf::Joint::FIXED: body_link = body_link * toEigen(joint->parent_to_joint_origin_transform); break;
			default:
				throw UrdfError(
					file, element + " type",
					joint->type == urdf::Joint::FLOATING ? "floating"
					: joint->type == urdf::Joint::PLANAR ? "planar"
														 : "unknown",
					"revolute, continuous, prismatic or fixed between " + base_link + " and " + camera_link +
						" (a serial arm)");
		}
		const urdf::Link& child = *model->getLink(joint->child_link_name);
		const int body = chain.jointCount();
		if (body > 0) addInertial(chain.joints.back().inertial, child, body_link, file);
		addVisuals(chain.visuals, child, body, body_link, file);
	}
	const int n = chain.jointCount();
	if (n < kMinUrdfJoints || n > kMaxUrdfJoints)
		throw UrdfError(
			file, "chain " + base_link + " -> " + camera_link,
			std::to_string(n) + " moving joints" + (moving_names.empty() ? "" : " (" + moving_names + ")"),
			"6 or 7 moving joints: the controller supports N = 6 and N = 7");
	chain.tip_to_camera = body_link;
	return chain;
}

}  // namespace tfservo::robot
