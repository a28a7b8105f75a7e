#pragma once
/// The 3D scene of a run (mrpt::opengl::COpenGLScene, saved as
/// <name>.3Dscene, the format SceneViewer3D opens; the live window shows the
/// same scene). One CSetOfObjects "base" holds everything in the robot base
/// frame; its own pose turns the gantry's base (z down,
/// docs/paper-corrections.md) into the viewers' z-up display (a URDF base is
/// z-up: identity). Inside it, by name (kObjectNames):
///   world_frame     CSetOfObjects  the base frame's axes (x red, y green, z blue)
///   workspace       CBox           the gantry's q1..q3 limit box (wireframe, grey; not with an arm)
///   activation_box  CBox           the q1..q3 activation thresholds, eq. (15) (orange; secondary =
///                                  thresholds only; not with an arm)
///   camera_start    CSetOfObjects  at fMc of the first frame: axes, CFrustum, label
///   camera_end      CSetOfObjects  at fMc of the last frame (the current one live)
///   camera_path     CSetOfObjects  the camera centre's polyline, CSetOfLines
///                                  pieces coloured by time (jet: blue first, red last)
///   target          CTexturedPlane the target's face (tag or stripe) at its last pose
///   target_path     CSetOfLines    the target origin's path (a moving target only)
///   arm             CSetOfObjects  a URDF arm (RunSetup::arm only) at the last frame's q:
///                                  one object per visual (ArmDrawing)
///   arm_start       CSetOfObjects  the same arm at the first frame's q, faint (a ghost)
/// and, beside "base", the CCamera SceneViewer3D starts from.

#include <tfservo/render/TargetFace.h>
#include <tfservo/robot/UrdfArm.h>
#include <tfservo/viz/ArmDrawing.h>
#include <tfservo/viz/FrameView.h>

#include <mrpt/opengl/COpenGLScene.h>

#include <array>
#include <optional>
#include <string>
#include <vector>

namespace tfservo::viz
{
class RunScene
{
   public:
	static constexpr std::array<const char*, 9> kObjectNames{
		{"base", "world_frame", "workspace", "activation_box", "camera_start", "camera_end", "camera_path", "target",
		 "target_path"}};
	/// The arm's objects, with RunSetup::arm only.
	static constexpr std::array<const char*, 2> kArmObjectNames{{"arm", "arm_start"}};
	/// The opacity of arm_start.
	static constexpr float kGhostAlpha = 0.25f;
	/// At most this many pieces of one colour in camera_path.
	static constexpr int kPathColours = 32;
	/// The initial view (the scene's CCamera, and the live window's).
	static constexpr float kViewDistance = 3.0f, kViewAzimuthDeg = -60, kViewElevationDeg = 25;

	explicit RunScene(const RunSetup& setup);

	/// A path keeps at most this many points, one per frame up to there:
	/// beyond, every other one is dropped and it keeps one frame in 2, then
	/// 4, ..., so that a run of 2^31 frames costs no more than one of 10^5
	/// (the polyline looks the same; its newest point is always the frame's).
	static constexpr int kMaxPathPoints = 100000;

	/// A path of one point per frame, decimated past kMaxPathPoints.
	class Path
	{
	   public:
		/// Room for `frames` frames (at most kMaxPathPoints + 1 points).
		void reserve(int frames);
		void add(const Eigen::Vector3d& p);
		/// First to newest, each stride() frames after the one before (the
		/// newest: after the last of those, fewer frames later).
		const std::vector<Eigen::Vector3d>& points() const { return points_; }
		int stride() const { return stride_; }

	   private:
		std::vector<Eigen::Vector3d> points_;
		int frames_ = 0, stride_ = 1;
		bool newest_off_stride_ = false;  ///< points_.back() is the newest frame, between two kept ones
	};

	/// Keeps what the scene needs of frame f (poses and positions): no
	/// allocation after the first frame.
	void addFrame(const FrameRecord& f);
	int frames() const { return frames_; }

	/// The scene of the frames added so far (at least one).
	mrpt::opengl::COpenGLScene::Ptr build() const;
	/// Brings a scene made by build() to the frames added since: the end
	/// camera, the paths and the target.
	void update(mrpt::opengl::COpenGLScene& scene) const;
	/// build() into `path`, gzip-compressed like COpenGLScene::saveToFile,
	/// through a temporary file: checked, never half written.
	void save(const std::string& path) const;

	/// The point the views look at (display frame): midway between the first
	/// camera and the target; at least one frame added.
	mrpt::math::TPoint3D lookAt() const;

	/// The arm's meshes drawn as boxes, one line each (ArmDrawing::warnings).
	std::vector<std::string> warnings() const;

   private:
	RunSetup setup_;
	bool target_moves_ = false;
	render::TargetSheet sheet_;
	Eigen::Isometry3d fMc_first_, fMc_last_, fMt_last_;
	int frames_ = 0;
	Path camera_path_, target_path_;
	/// With RunSetup::arm: its model, whose state bodyPoses() sets (hence
	/// mutable: drawing changes no result of the scene), and its drawing.
	mutable std::optional<robot::UrdfArm> arm_;
	std::optional<ArmDrawing> arm_drawing_;
	robot::ArmVector q_first_, q_last_;
};

}  // namespace tfservo::viz
