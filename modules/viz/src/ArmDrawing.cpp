#include "tfservo/viz/ArmDrawing.h"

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

CRenderizable::Ptr shape(const robot::UrdfGeometry& g, const std::string& mesh_path, const mrpt::img::TColor& colour)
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
				mesh_path, CAssimpModel::LoadFlags::RealTimeFast | CAssimpModel::LoadFlags::IgnoreMaterialColor);
			mesh->setScale(
				static_cast<float>(g.mesh_scale.x()), static_cast<float>(g.mesh_scale.y()),
				static_cast<float>(g.mesh_scale.z()));
			return mesh;
		}
	}
	throw std::logic_error("ArmDrawing: unknown geometry type");
}
}  // namespace

std::string ArmDrawing::meshPath(const std::string& urdf_file, const std::string& mesh_filename)
{
	const std::string package = "package://", file = "file://";
	const fs::path folder = fs::path(urdf_file).parent_path();
	if (mesh_filename.rfind(package, 0) == 0)
	{
		const std::string rest = mesh_filename.substr(package.size());
		const std::size_t slash = rest.find('/');
		return (folder / (slash == std::string::npos ? "" : rest.substr(slash + 1))).string();
	}
	if (mesh_filename.rfind(file, 0) == 0) return mesh_filename.substr(file.size());
	const fs::path p(mesh_filename);
	return p.is_absolute() ? p.string() : (folder / p).string();
}

ArmDrawing::ArmDrawing(const robot::UrdfChain& chain)
{
	for (const robot::UrdfVisual& v : chain.visuals)
	{
		std::string mesh_path;
		if (v.geometry.type == robot::UrdfGeometryType::Mesh)
		{
			mesh_path = meshPath(chain.file, v.geometry.mesh_filename);
			std::error_code ec;
			if (!fs::is_regular_file(mesh_path, ec))
			{
				++skipped_;
				continue;
			}
		}
		drawn_.push_back(v);
		mesh_paths_.push_back(mesh_path);
	}
}

CSetOfObjects::Ptr ArmDrawing::build(const std::string& name, float alpha) const
{
	const mrpt::img::TColor grey(170, 170, 170, static_cast<uint8_t>(255 * std::clamp(alpha, 0.0f, 1.0f)));
	auto drawing = CSetOfObjects::Create();
	drawing->setName(name);
	for (std::size_t i = 0; i < drawn_.size(); ++i)
	{
		auto o = shape(drawn_[i].geometry, mesh_paths_[i], grey);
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
