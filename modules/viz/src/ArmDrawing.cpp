#include "tfservo/viz/ArmDrawing.h"

#include <tfservo/core/text.h>
#include <tfservo/core/units.h>
#include <tfservo/record/RawlogWriter.h>

#include <mrpt/opengl/CAssimpModel.h>
#include <mrpt/opengl/CBox.h>
#include <mrpt/opengl/CCylinder.h>
#include <mrpt/opengl/CSphere.h>

#include <algorithm>
#include <filesystem>
#include <stdexcept>

namespace tfservo::viz
{
namespace
{
using namespace mrpt::opengl;
namespace fs = std::filesystem;

/// MRPT's cylinder rises from z = 0, URDF's is centred on its origin.
Eigen::Isometry3d centringOffset(const robot::UrdfGeometry& g)
{
	Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
	if (g.type == robot::UrdfGeometryType::Cylinder) T.translation().z() = -0.5 * g.length;
	return T;
}

CRenderizable::Ptr shape(const robot::UrdfGeometry& g, const mrpt::img::TColor& colour)
{
	switch (g.type)
	{
		case robot::UrdfGeometryType::Box: {
			const Eigen::Vector3d h = 0.5 * g.box_size;
			return CBox::Create(
				mrpt::math::TPoint3D(-h.x(), -h.y(), -h.z()), mrpt::math::TPoint3D(h.x(), h.y(), h.z()));
		}
		case robot::UrdfGeometryType::Cylinder: {
			const auto r = static_cast<float>(g.radius);
			return CCylinder::Create(r, r, static_cast<float>(g.length), 24);
		}
		case robot::UrdfGeometryType::Sphere: return CSphere::Create(static_cast<float>(g.radius));
		case robot::UrdfGeometryType::Mesh: {
			auto mesh = CAssimpModel::Create();
			// IgnoreMaterialColor takes the colour set before loading.
			mesh->setColor_u8(colour);
			mesh->loadScene(
				g.mesh_path, CAssimpModel::LoadFlags::RealTimeFast | CAssimpModel::LoadFlags::IgnoreMaterialColor);
			mesh->setScale(
				static_cast<float>(g.mesh_scale.x()), static_cast<float>(g.mesh_scale.y()),
				static_cast<float>(g.mesh_scale.z()));
			return mesh;
		}
	}
	throw std::logic_error("ArmDrawing: unknown geometry type");
}

/// What Assimp said of `path`, out of MRPT's exception text ("==== MRPT
/// exception ==== Message: Error importing 'PATH': WHY Location: ...").
std::string assimpReason(const std::string& what, const std::string& path)
{
	std::string reason = what;
	if (const auto m = reason.find("Message: "); m != std::string::npos) reason = reason.substr(m + 9);
	if (const auto l = reason.find(" Location: "); l != std::string::npos) reason.resize(l);
	const std::string importing = "Error importing '" + path + "': ";
	if (reason.rfind(importing, 0) == 0) reason = reason.substr(importing.size());
	return reason;
}
}  // namespace

ArmDrawing::ArmDrawing(const robot::UrdfChain& chain)
{
	for (const robot::UrdfVisual& v : chain.visuals)
	{
		if (v.geometry.type != robot::UrdfGeometryType::Mesh)
		{
			drawn_.push_back(v);
			continue;
		}
		// The loader resolved the path and kept it inside the URDF's folder
		// or package; what is there may still be no mesh Assimp reads.
		const std::string& path = v.geometry.mesh_path;
		std::string problem;
		std::error_code ec;
		if (path.empty())
			problem = "a URI tfservo does not resolve";
		else if (!fs::exists(path, ec))
			problem = "no such file";
		else if (!fs::is_regular_file(path, ec))
			problem = "not a regular file";
		else
			try
			{
				CAssimpModel::Create()->loadScene(path, CAssimpModel::LoadFlags::RealTimeFast);
			}
			catch (const std::exception& e)
			{
				problem = assimpReason(oneLine(e.what()), path);
			}
		if (problem.empty())
		{
			drawn_.push_back(v);
			continue;
		}
		robot::UrdfVisual box = v;
		box.geometry = robot::UrdfGeometry();
		box.geometry.box_size.setConstant(kPlaceholderSize_m);
		drawn_.push_back(box);
		warnings_.push_back(
			printable(
				chain.file + ": <link name=\"" + v.link + "\"> mesh '" + v.geometry.mesh_filename + "'" +
				(path.empty() ? "" : " (" + path + ")") + ": " + problem.substr(0, 200)) +
			"; drawn as a box of " + formatDouble(kPlaceholderSize_m) + " m");
	}
}

CSetOfObjects::Ptr ArmDrawing::build(const std::string& name, float alpha) const
{
	const mrpt::img::TColor grey(170, 170, 170, static_cast<uint8_t>(255 * std::clamp(alpha, 0.0f, 1.0f)));
	auto drawing = CSetOfObjects::Create();
	drawing->setName(name);
	for (std::size_t i = 0; i < drawn_.size(); ++i)
	{
		auto o = shape(drawn_[i].geometry, grey);
		o->setName(drawn_[i].link);
		o->setColor_u8(grey);
		drawing->insert(o);
	}
	return drawing;
}

void ArmDrawing::place(CSetOfObjects& drawing, const std::vector<Eigen::Isometry3d>& body_poses) const
{
	if (drawing.size() != drawn_.size())
		throw std::logic_error("ArmDrawing::place: " + drawing.getName() + " is no drawing of this arm");
	auto o = drawing.begin();
	for (const robot::UrdfVisual& v : drawn_)
	{
		const Eigen::Isometry3d pose =
			body_poses.at(static_cast<std::size_t>(v.body)) * v.pose * centringOffset(v.geometry);
		(*o++)->setPose(record::toCPose3D(pose));
	}
}

}  // namespace tfservo::viz
