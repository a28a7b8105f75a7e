#pragma once
/// A URDF arm as mrpt::opengl objects: one per visual of a UrdfChain, in a
/// CSetOfObjects in the arm's base frame (CBox, CCylinder, CSphere, and
/// CAssimpModel for a mesh), uniformly grey so that the pose reads and not
/// the materials, and as transparent as asked for a ghost of it.

#include <tfservo/robot/UrdfChain.h>

#include <Eigen/Geometry>
#include <mrpt/opengl/CSetOfObjects.h>

#include <string>
#include <vector>

namespace tfservo::viz
{
class ArmDrawing
{
   public:
	/// The visuals of `chain` that can be drawn: a mesh is looked for with
	/// meshPath(chain.file, ...) and skipped if no such file exists.
	explicit ArmDrawing(const robot::UrdfChain& chain);

	/// A new drawing named `name`: one object per drawn visual, named after
	/// its link, in the order of drawnVisuals(); opacity `alpha` in [0, 1].
	/// Throws std::runtime_error for a mesh file Assimp cannot read.
	mrpt::opengl::CSetOfObjects::Ptr build(const std::string& name, float alpha) const;

	/// Places the objects of a drawing from build(): each visual at
	/// body_poses[visual.body] * visual.pose (base frame), body_poses as
	/// robot::UrdfArm::bodyPoses gives them.
	void place(mrpt::opengl::CSetOfObjects& drawing, const std::vector<Eigen::Isometry3d>& body_poses) const;

	const std::vector<robot::UrdfVisual>& drawnVisuals() const { return drawn_; }
	/// The visuals left out: meshes whose file does not exist.
	int skippedVisuals() const { return skipped_; }

	/// Where a URDF's mesh is looked for: `package://<package>/<rest>` and a
	/// relative path in the URDF file's folder (no ROS package index to ask),
	/// `file://<path>` and an absolute path as they are.
	static std::string meshPath(const std::string& urdf_file, const std::string& mesh_filename);

   private:
	std::vector<robot::UrdfVisual> drawn_;
	std::vector<std::string> mesh_paths_;  ///< per drawn visual; empty but for meshes
	int skipped_ = 0;
};

}  // namespace tfservo::viz
