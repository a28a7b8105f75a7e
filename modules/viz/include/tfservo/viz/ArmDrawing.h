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
	/// The visuals of `chain`, a mesh Assimp cannot read (missing, not a
	/// mesh, a URI of another scheme) replaced by a box of
	/// kPlaceholderSize_m at its origin, with a warning.
	explicit ArmDrawing(const robot::UrdfChain& chain);

	/// A mesh's stand-in: its own bounds are unknown when it cannot be read.
	static constexpr double kPlaceholderSize_m = 0.05;

	/// A new drawing named `name`: one object per drawn visual, named after
	/// its link, in the order of drawnVisuals(); opacity `alpha` in [0, 1].
	mrpt::opengl::CSetOfObjects::Ptr build(const std::string& name, float alpha) const;

	/// Places the objects of a drawing from build(): each visual at
	/// body_poses[visual.body] * visual.pose (base frame), body_poses as
	/// robot::UrdfArm::bodyPoses gives them.
	void place(mrpt::opengl::CSetOfObjects& drawing, const std::vector<Eigen::Isometry3d>& body_poses) const;

	/// The visuals as drawn, one per visual of the chain.
	const std::vector<robot::UrdfVisual>& drawnVisuals() const { return drawn_; }
	/// One line per mesh drawn as a box: the URDF, the link, the mesh and why.
	const std::vector<std::string>& warnings() const { return warnings_; }

   private:
	std::vector<robot::UrdfVisual> drawn_;
	std::vector<std::string> warnings_;
};

}  // namespace tfservo::viz
