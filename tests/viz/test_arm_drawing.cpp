/// The URDF arm in the run's 3D scene (ArmDrawing, RunScene with an arm):
/// - panda.urdf drawn as one object per visual, each of the shape and size
///   urdfdom reads in the file (an independent parse), at the body's frame
///   (UrdfArm::bodyPoses, checked against KDL in tests/robot) times the
///   visual's origin, a cylinder centred there;
/// - a mesh that Assimp reads is a CAssimpModel of its triangles; one that
///   is missing, not a mesh or not resolved is a box of
///   kPlaceholderSize_m at its origin, with a one-line warning naming it;
/// - a RunScene with an arm, saved and read back with mrpt::opengl, holds
///   the arm at the last frame's q and its ghost at the first frame's;
///   without an arm its objects are those of kObjectNames only, and an
///   arm's scene without the arm is byte identical to it.

#include <tfservo/robot/UrdfArm.h>
#include <tfservo/test/scratch.h>
#include <tfservo/test/urdf_joints.h>
#include <tfservo/viz/ArmDrawing.h>
#include <tfservo/viz/RunScene.h>

#include <gtest/gtest.h>
#include <mrpt/io/CMemoryStream.h>
#include <mrpt/opengl/CAssimpModel.h>
#include <mrpt/opengl/CBox.h>
#include <mrpt/opengl/CCylinder.h>
#include <mrpt/opengl/COpenGLScene.h>
#include <mrpt/opengl/CSetOfObjects.h>
#include <mrpt/opengl/CSphere.h>
#include <mrpt/poses/CPose3D.h>
#include <mrpt/serialization/CArchive.h>
#include <sys/wait.h>
#include <unistd.h>
#include <urdf_parser/urdf_parser.h>

#include <fstream>
#include <iterator>
#include <map>
#include <random>

#include "mrpt_pose.h"

using namespace tfservo;
namespace fs = std::filesystem;

namespace
{
const std::string kRobots = TFSERVO_SOURCE_DIR "/share/tfservo/robots/";

robot::UrdfChain loadArm(const std::string& file)
{
	return robot::loadUrdfChain(kRobots + file, "base_link", "camera_link");
}

/// The scene stores poses in single precision.
constexpr double kPoseTol = 1e-5;

/// Each drawn object at body_poses[body] * visual.pose.
void expectPlaced(
	const mrpt::opengl::CSetOfObjects& drawing, const robot::UrdfChain& chain,
	const std::vector<Eigen::Isometry3d>& body_poses)
{
	ASSERT_EQ(static_cast<std::size_t>(std::distance(drawing.begin(), drawing.end())), chain.visuals.size());
	auto o = drawing.begin();
	for (const robot::UrdfVisual& v : chain.visuals)
	{
		SCOPED_TRACE(v.link);
		const Eigen::Isometry3d visual = body_poses[static_cast<std::size_t>(v.body)] * v.pose;
		// A cylinder is drawn from its base, half its length below the centre.
		Eigen::Isometry3d centred = Eigen::Isometry3d::Identity();
		if (v.geometry.type == robot::UrdfGeometryType::Cylinder) centred.translation().z() = 0.5 * v.geometry.length;
		const Eigen::Matrix4d placed = test::matrix(mrpt::poses::CPose3D((*o)->getPose())) * centred.matrix();
		EXPECT_LE((placed - visual.matrix()).cwiseAbs().maxCoeff(), kPoseTol);
		++o;
	}
}

void expectSameGeometry(const mrpt::opengl::CRenderizable& o, const urdf::Geometry& g)
{
	using namespace mrpt::opengl;
	switch (g.type)
	{
		case urdf::Geometry::BOX: {
			const auto& size = static_cast<const urdf::Box&>(g).dim;
			const auto* box = dynamic_cast<const CBox*>(&o);
			ASSERT_TRUE(box);
			mrpt::math::TPoint3D a, b;
			box->getBoxCorners(a, b);
			EXPECT_NEAR(b.x - a.x, size.x, 1e-7);
			EXPECT_NEAR(b.y - a.y, size.y, 1e-7);
			EXPECT_NEAR(b.z - a.z, size.z, 1e-7);
			EXPECT_NEAR(a.x + b.x, 0, 1e-7);  // centred on the visual's origin
			EXPECT_FALSE(box->isWireframe());
			break;
		}
		case urdf::Geometry::CYLINDER: {
			const auto& c = static_cast<const urdf::Cylinder&>(g);
			const auto* cyl = dynamic_cast<const CCylinder*>(&o);
			ASSERT_TRUE(cyl);
			EXPECT_NEAR(cyl->getBottomRadius(), c.radius, 1e-7);
			EXPECT_NEAR(cyl->getTopRadius(), c.radius, 1e-7);
			EXPECT_NEAR(cyl->getHeight(), c.length, 1e-7);
			break;
		}
		case urdf::Geometry::SPHERE: {
			const auto* sphere = dynamic_cast<const CSphere*>(&o);
			ASSERT_TRUE(sphere);
			EXPECT_NEAR(sphere->getRadius(), static_cast<const urdf::Sphere&>(g).radius, 1e-7);
			break;
		}
		case urdf::Geometry::MESH: FAIL() << "panda.urdf has no mesh";
	}
}

/// A one-triangle ASCII STL, 0.1 m on a side in x and y.
void writeTriangleStl(const fs::path& p)
{
	fs::create_directories(p.parent_path());
	std::ofstream(p) << "solid t\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 0.1 0 0\nvertex 0 0.1 0\n"
						"endloop\nendfacet\nendsolid t\n";
}

/// A mesh visual as the loader gives it: the filename as written, the file
/// it resolved to (empty: none).
robot::UrdfVisual meshVisual(const std::string& link, int body, const std::string& filename, const fs::path& path)
{
	robot::UrdfVisual v;
	v.link = link;
	v.body = body;
	v.pose.translation() << 0.1, 0.2, 0.3;
	v.geometry.type = robot::UrdfGeometryType::Mesh;
	v.geometry.mesh_filename = filename;
	v.geometry.mesh_path = path.string();
	v.geometry.mesh_scale << 2, 2, 2;
	return v;
}

/// A run's setup for RunScene: the defaults, and the arm when given.
viz::RunSetup setupWith(std::shared_ptr<const robot::UrdfChain> arm, const Eigen::Isometry3d& mount)
{
	viz::RunSetup s;
	s.name = "arm_scene";
	s.max_frames = 2;
	if (!arm)  // the gantry's boxes, secondary = thresholds
	{
		s.workspace = Eigen::AlignedBox3d(Eigen::Vector3d::Constant(-1), Eigen::Vector3d::Constant(1));
		s.activation_box = Eigen::AlignedBox3d(Eigen::Vector3d::Constant(-0.9), Eigen::Vector3d::Constant(0.9));
	}
	s.arm = std::move(arm);
	s.camera_mount = mount;
	return s;
}

FrameRecord frameAt(robot::UrdfArm& arm, const robot::ArmVector& q, int k)
{
	FrameRecord f;
	f.k = k;
	f.q = q;
	f.fMc = arm.kinematics(q, false).fMc;
	f.fMt.translation() << 0.5, 0, 0.3;
	return f;
}

std::string bytes(const mrpt::opengl::COpenGLScene& scene)
{
	mrpt::io::CMemoryStream buffer;
	auto archive = mrpt::serialization::archiveFrom(buffer);
	archive << scene;
	const auto* p = static_cast<const char*>(buffer.getRawBufferData());
	return std::string(p, p + buffer.getTotalBytesCount());
}
}  // namespace

TEST(ArmDrawing, PandaHasOneObjectPerVisualOfTheFilesShapeAndSize)
{
	const robot::UrdfChain chain = loadArm("panda.urdf");
	const viz::ArmDrawing drawing(chain);
	EXPECT_TRUE(drawing.warnings().empty());
	const auto arm = drawing.build("arm", 1.0f);
	EXPECT_EQ(arm->getName(), "arm");
	ASSERT_EQ(arm->size(), chain.visuals.size());

	// urdfdom's visuals of each link, in the file's order, against the
	// objects named after that link, in the drawing's order.
	const urdf::ModelInterfaceSharedPtr model = urdf::parseURDFFile(kRobots + "panda.urdf");
	ASSERT_TRUE(model);
	std::map<std::string, std::size_t> seen;
	std::size_t checked = 0;
	for (const auto& o : *arm)
	{
		SCOPED_TRACE(o->getName());
		const auto link = model->getLink(o->getName());
		ASSERT_TRUE(link);
		const std::size_t i = seen[o->getName()]++;
		ASSERT_LT(i, link->visual_array.size());
		expectSameGeometry(*o, *link->visual_array[i]->geometry);
		EXPECT_EQ(o->getColor_u8().A, 255);
		++checked;
	}
	EXPECT_EQ(checked, chain.visuals.size());
	// The ghost: the same objects, faint.
	const auto ghost = drawing.build("arm_start", 0.25f);
	ASSERT_EQ(ghost->size(), arm->size());
	for (const auto& o : *ghost) EXPECT_EQ(o->getColor_u8().A, 63);
}

TEST(ArmDrawing, EveryVisualAtItsBodysPoseTimesItsOrigin)
{
	for (const char* file : {"panda.urdf", "ur5e.urdf", "viper850.urdf", "iiwa14.urdf"})
	{
		SCOPED_TRACE(file);
		const robot::UrdfChain chain = loadArm(file);
		robot::UrdfArm arm(chain);
		const viz::ArmDrawing drawing(chain);
		const auto objects = drawing.build("arm", 1.0f);
		std::mt19937 rng(21);
		for (int k = 0; k < 20; ++k)
		{
			const std::vector<Eigen::Isometry3d> poses = arm.bodyPoses(test::randomJoints(chain, rng));
			drawing.place(*objects, poses);
			expectPlaced(*objects, chain, poses);
		}
	}
}

TEST(ArmDrawing, MeshFilesAreLoadedOthersDrawnAsBoxesWithAWarning)
{
	const fs::path folder = test::scratch("arm_meshes");
	writeTriangleStl(folder / "meshes" / "link1.stl");
	std::ofstream(folder / "meshes" / "garbage.stl") << "these bytes are no mesh\n";
	robot::UrdfChain chain;
	chain.file = (folder / "arm.urdf").string();
	chain.visuals = {
		meshVisual("link1", 1, "package://my_arm/meshes/link1.stl", folder / "meshes" / "link1.stl"),
		meshVisual("link2", 2, "meshes/link1.stl", folder / "meshes" / "link1.stl"),
		meshVisual("link3", 3, "package://my_arm/meshes/missing.stl", folder / "meshes" / "missing.stl"),
		meshVisual("link4", 4, "meshes/garbage.stl", folder / "meshes" / "garbage.stl"),
		meshVisual("link5", 5, "model://elsewhere/x.dae", "")};
	const viz::ArmDrawing drawing(chain);
	ASSERT_EQ(drawing.drawnVisuals().size(), 5u);
	const auto objects = drawing.build("arm", 1.0f);
	ASSERT_EQ(objects->size(), 5u);
	auto o = objects->begin();
	for (int k = 0; k < 2; ++k, ++o)
	{
		const auto mesh = std::dynamic_pointer_cast<mrpt::opengl::CAssimpModel>(*o);
		ASSERT_TRUE(mesh) << (*o)->getName();
		// The triangle's extent, before the URDF's scale (applied when drawn).
		const auto box = mesh->internalBoundingBoxLocal();
		EXPECT_NEAR(box.max.x - box.min.x, 0.1, 1e-6);
		EXPECT_NEAR(box.max.y - box.min.y, 0.1, 1e-6);
		EXPECT_EQ(mesh->getScaleX(), 2.0f);
	}
	// The three others: a box of the placeholder's size each, and one line
	// each naming the URDF, the link, the mesh as written and why.
	for (; o != objects->end(); ++o)
	{
		const auto box = std::dynamic_pointer_cast<mrpt::opengl::CBox>(*o);
		ASSERT_TRUE(box) << (*o)->getName();
		mrpt::math::TPoint3D lo, hi;
		box->getBoxCorners(lo, hi);
		EXPECT_NEAR(hi.x - lo.x, viz::ArmDrawing::kPlaceholderSize_m, 1e-6);
		EXPECT_NEAR(hi.z - lo.z, viz::ArmDrawing::kPlaceholderSize_m, 1e-6);
	}
	const std::vector<std::string>& w = drawing.warnings();
	ASSERT_EQ(w.size(), 3u);
	const std::string urdf = chain.file + ": ";
	EXPECT_EQ(w[0].rfind(urdf + "<link name=\"link3\"> mesh 'package://my_arm/meshes/missing.stl' (", 0), 0u) << w[0];
	EXPECT_NE(w[0].find("): no such file; drawn as a box of 0.05 m"), std::string::npos) << w[0];
	EXPECT_EQ(w[1].rfind(urdf + "<link name=\"link4\"> mesh 'meshes/garbage.stl' (", 0), 0u) << w[1];
	EXPECT_NE(w[1].find("; drawn as a box of 0.05 m"), std::string::npos) << w[1];
	EXPECT_EQ(
		w[2], urdf +
				  "<link name=\"link5\"> mesh 'model://elsewhere/x.dae': a URI tfservo does not resolve; drawn as a "
				  "box of 0.05 m");
	for (const std::string& line : w) EXPECT_EQ(line.find('\n'), std::string::npos);

	// Placed as the other shapes, at body * origin.
	std::vector<Eigen::Isometry3d> poses(6, Eigen::Isometry3d::Identity());
	poses[2].translation() << 1, 0, 0;
	poses[4].translation() << 0, 1, 0;
	drawing.place(*objects, poses);
	const auto p = (*std::next(objects->begin()))->getPose();
	EXPECT_NEAR(p.x, 1.1, 1e-6);
	EXPECT_NEAR(p.z, 0.3, 1e-6);
	const auto q = (*std::next(objects->begin(), 3))->getPose();
	EXPECT_NEAR(q.y, 1.2, 1e-6);

	// A mesh survives the .3Dscene's serialization.
	mrpt::opengl::COpenGLScene scene, back;
	scene.insert(objects);
	mrpt::io::CMemoryStream buffer;
	auto archive = mrpt::serialization::archiveFrom(buffer);
	archive << scene;
	buffer.Seek(0);
	archive >> back;
	EXPECT_TRUE(std::dynamic_pointer_cast<mrpt::opengl::CAssimpModel>(back.getByName("link2")));
}

TEST(RunSceneArm, ScenesSavedByTwoProcessesAtOnceAllReadBack)
{
	// A campaign's runs save their scenes in the same second.
	const auto chain = std::make_shared<const robot::UrdfChain>(loadArm("ur5e.urdf"));
	robot::UrdfArm arm(*chain, Eigen::Isometry3d::Identity());
	std::mt19937 rng(5);
	viz::RunScene run(setupWith(chain, Eigen::Isometry3d::Identity()));
	run.addFrame(frameAt(arm, test::randomJoints(*chain, rng), 0));
	run.addFrame(frameAt(arm, test::randomJoints(*chain, rng), 1));
	const fs::path dir = test::scratch("scenes_at_once");
	fs::create_directories(dir);
	constexpr int kScenes = 20;
	const pid_t child = fork();
	ASSERT_GE(child, 0);
	const std::string who = child == 0 ? "child" : "parent";
	int failed = 0;
	for (int i = 0; i < kScenes; ++i) try
		{
			run.save((dir / (who + std::to_string(i) + ".3Dscene")).string());
		}
		catch (const std::exception&)
		{
			++failed;
		}
	if (child == 0) _exit(failed);
	int status = 0;
	ASSERT_EQ(waitpid(child, &status, 0), child);
	EXPECT_EQ(failed, 0);
	EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << "the child's saves failed";
	for (const std::string process : {"parent", "child"})
		for (int i = 0; i < kScenes; ++i)
		{
			mrpt::opengl::COpenGLScene scene;
			const fs::path file = dir / (process + std::to_string(i) + ".3Dscene");
			ASSERT_TRUE(scene.loadFromFile(file.string())) << file;
			EXPECT_TRUE(scene.getByName("arm")) << file;
		}
}

TEST(RunSceneArm, SavedSceneHoldsTheArmAtTheLastQAndItsGhostAtTheFirst)
{
	const auto chain = std::make_shared<const robot::UrdfChain>(loadArm("ur5e.urdf"));
	Eigen::Isometry3d mount = Eigen::Isometry3d::Identity();
	mount.translation() << 0, 0.05, 0.02;
	robot::UrdfArm arm(*chain, mount);
	std::mt19937 rng(22);
	const robot::ArmVector q_first = test::randomJoints(*chain, rng), q_mid = test::randomJoints(*chain, rng),
						   q_last = test::randomJoints(*chain, rng);

	viz::RunScene run(setupWith(chain, mount));
	run.addFrame(frameAt(arm, q_first, 0));
	run.addFrame(frameAt(arm, q_mid, 1));
	run.addFrame(frameAt(arm, q_last, 2));
	const fs::path file = test::scratch("arm_scene.3Dscene");
	run.save(file.string());

	mrpt::opengl::COpenGLScene scene;
	ASSERT_TRUE(scene.loadFromFile(file.string()));
	const auto end = std::dynamic_pointer_cast<mrpt::opengl::CSetOfObjects>(scene.getByName("arm"));
	const auto start = std::dynamic_pointer_cast<mrpt::opengl::CSetOfObjects>(scene.getByName("arm_start"));
	ASSERT_TRUE(end);
	ASSERT_TRUE(start);
	{
		SCOPED_TRACE("arm");
		expectPlaced(*end, *chain, arm.bodyPoses(q_last));
	}
	{
		SCOPED_TRACE("arm_start");
		expectPlaced(*start, *chain, arm.bodyPoses(q_first));
	}
	for (const auto& o : *end) EXPECT_EQ(o->getColor_u8().A, 255);
	for (const auto& o : *start) EXPECT_LT(o->getColor_u8().A, 255);
	// In the base frame, as the cameras: the camera's frame is fMc there.
	const auto camera = scene.getByName("camera_end");
	ASSERT_TRUE(camera);
	EXPECT_TRUE(test::matrix(mrpt::poses::CPose3D(camera->getPose()))
					.isApprox(arm.kinematics(q_last, false).fMc.matrix(), kPoseTol));
	// The view looks midway between the first camera and the target, in the
	// arm's z-up base as it is (the gantry's is turned for display).
	const auto view = scene.getByClass<mrpt::opengl::CCamera>();
	ASSERT_TRUE(view);
	const Eigen::Vector3d mid =
		0.5 * (arm.kinematics(q_first, false).fMc.translation() + Eigen::Vector3d(0.5, 0, 0.3));  // frameAt's target
	// (CCamera keeps floats.)
	EXPECT_NEAR(view->getPointingAtX(), mid.x(), 1e-6);
	EXPECT_NEAR(view->getPointingAtY(), mid.y(), 1e-6);
	EXPECT_NEAR(view->getPointingAtZ(), mid.z(), 1e-6);
}

TEST(RunSceneArm, WithoutAnArmTheObjectsAreThoseOfBefore)
{
	const auto chain = std::make_shared<const robot::UrdfChain>(loadArm("viper850.urdf"));
	robot::UrdfArm arm(*chain);
	std::mt19937 rng(23);
	const robot::ArmVector q_first = test::randomJoints(*chain, rng), q_last = test::randomJoints(*chain, rng);
	viz::RunScene plain(setupWith(nullptr, Eigen::Isometry3d::Identity()));
	viz::RunScene armed(setupWith(chain, Eigen::Isometry3d::Identity()));
	for (viz::RunScene* s : {&plain, &armed})
	{
		s->addFrame(frameAt(arm, q_first, 0));
		s->addFrame(frameAt(arm, q_last, 1));
	}

	const auto without = plain.build();
	const auto base = std::dynamic_pointer_cast<mrpt::opengl::CSetOfObjects>(without->getByName("base"));
	ASSERT_TRUE(base);
	std::vector<std::string> names;
	for (const auto& o : *base) names.push_back(o->getName());
	// A still target: no target_path.
	const std::vector<std::string> expected(
		viz::RunScene::kObjectNames.begin() + 1, viz::RunScene::kObjectNames.end() - 1);
	EXPECT_EQ(names, expected);
	for (const char* name : viz::RunScene::kArmObjectNames) EXPECT_FALSE(without->getByName(name)) << name;

	// The arm adds its objects in place of the gantry's boxes, in a z-up
	// base, and changes none of the others.
	const auto with = armed.build();
	for (const char* name : {"workspace", "activation_box"})
	{
		EXPECT_FALSE(with->getByName(name)) << name;
		base->removeObject(base->getByName(name));
	}
	const auto armed_base = std::dynamic_pointer_cast<mrpt::opengl::CSetOfObjects>(with->getByName("base"));
	ASSERT_TRUE(armed_base);
	EXPECT_EQ(armed_base->getPose(), mrpt::math::TPose3D());
	base->setPose(mrpt::poses::CPose3D());
	// The view looks at the same point, in the arm's unturned base.
	const auto plain_view = without->getByClass<mrpt::opengl::CCamera>();
	const auto armed_view = with->getByClass<mrpt::opengl::CCamera>();
	ASSERT_TRUE(plain_view && armed_view);
	EXPECT_EQ(armed_view->getPointingAtX(), plain_view->getPointingAtX());
	EXPECT_EQ(armed_view->getPointingAtY(), -plain_view->getPointingAtY());
	EXPECT_EQ(armed_view->getPointingAtZ(), -plain_view->getPointingAtZ());
	plain_view->setPointingAt(armed_view->getPointingAtX(), armed_view->getPointingAtY(), armed_view->getPointingAtZ());
	for (const char* name : viz::RunScene::kArmObjectNames)
	{
		const auto o = armed_base->getByName(name);
		ASSERT_TRUE(o) << name;
		armed_base->removeObject(o);
	}
	EXPECT_EQ(bytes(*with), bytes(*without));
}
