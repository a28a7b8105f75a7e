/// loadUrdfChain: the chains of the shipped arms and of a made-up arm with
/// every joint kind, against urdfdom's own model of the file and the
/// numbers written in it; and every bad input of tests/data/bad-urdf/ as one
/// line naming file, element, value and expectation, nothing printed,
/// nothing returned; the text's checks before the parser (nesting against
/// TinyXML's own reading, size, encoding), a chain of 10^5 fixed joints in
/// linear work, and the meshes' paths.

#include <tfservo/robot/UrdfChain.h>
#include <tfservo/test/scratch.h>
#include <tfservo/test/urdf_files.h>

#include <Eigen/Eigenvalues>
#include <gtest/gtest.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <tinyxml.h>
#include <unistd.h>
#include <urdf_parser/urdf_parser.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

using namespace tfservo;

namespace
{
const std::string kRobots = TFSERVO_SOURCE_DIR "/share/tfservo/robots/";
const std::string kData = TFSERVO_SOURCE_DIR "/tests/data/";

std::vector<urdf::LinkConstSharedPtr> linksFromBase(
	const urdf::ModelInterface& model, const std::string& base, const std::string& tip)
{
	std::vector<urdf::LinkConstSharedPtr> links;
	for (auto link = model.getLink(tip); link; link = link->getParent())
	{
		links.insert(links.begin(), link);
		if (link->name == base) break;
	}
	return links;
}

Eigen::Matrix3d rpy(double r, double p, double y)
{
	return (Eigen::AngleAxisd(y, Eigen::Vector3d::UnitZ()) * Eigen::AngleAxisd(p, Eigen::Vector3d::UnitY()) *
			Eigen::AngleAxisd(r, Eigen::Vector3d::UnitX()))
		.toRotationMatrix();
}
}  // namespace

TEST(UrdfChain, ShippedArmsMatchUrdfdomsModel)
{
	// Joint counts of docs/robots.md's table.
	for (const auto& [name, n] :
		 std::vector<std::pair<std::string, int>>{{"viper850", 6}, {"ur5e", 6}, {"panda", 7}, {"iiwa14", 7}})
	{
		SCOPED_TRACE(name);
		const std::string file = kRobots + name + ".urdf";
		const robot::UrdfChain chain = robot::loadUrdfChain(file, "base_link", "camera_link");
		const urdf::ModelInterfaceSharedPtr model = urdf::parseURDFFile(file);
		ASSERT_TRUE(model);
		ASSERT_EQ(chain.jointCount(), n);
		std::size_t visuals = 0;
		for (const auto& link : linksFromBase(*model, "base_link", "camera_link")) visuals += link->visual_array.size();
		EXPECT_EQ(chain.visuals.size(), visuals);
		for (int i = 0; i < n; ++i)
		{
			const robot::UrdfJoint& j = chain.joints[i];
			const auto ref = model->getJoint("joint" + std::to_string(i + 1));
			ASSERT_TRUE(ref);
			EXPECT_EQ(j.name, ref->name);
			EXPECT_EQ(j.child_link, "link" + std::to_string(i + 1));
			EXPECT_EQ(j.type, robot::UrdfJointType::Revolute);
			EXPECT_EQ(j.lower, ref->limits->lower);
			EXPECT_EQ(j.upper, ref->limits->upper);
			EXPECT_EQ(j.velocity, ref->limits->velocity);
			EXPECT_EQ(j.effort, ref->limits->effort);
			EXPECT_TRUE(j.axis.isApprox(Eigen::Vector3d::UnitZ(), 1e-15));
			EXPECT_GT(j.inertial.mass, 0);
		}
	}
}

TEST(UrdfChain, MergesFixedJointsAndReadsEveryJointKind)
{
	const robot::UrdfChain chain = robot::loadUrdfChain(kData + "urdf/mixed7.urdf", "base_link", "camera_link");
	ASSERT_EQ(chain.jointCount(), 7);
	const auto& J = chain.joints;
	EXPECT_EQ(J[0].type, robot::UrdfJointType::Prismatic);
	EXPECT_EQ(J[0].lower, -0.4);
	EXPECT_EQ(J[0].upper, 0.6);
	EXPECT_EQ(J[0].velocity, 0.5);
	EXPECT_EQ(J[4].type, robot::UrdfJointType::Continuous);
	EXPECT_EQ(J[4].name, "wrist_roll");
	EXPECT_EQ(J[4].lower, -INFINITY);
	EXPECT_EQ(J[4].upper, INFINITY);
	EXPECT_EQ(J[4].velocity, 3);
	// Axes as written, made unit.
	EXPECT_LE((J[0].axis - Eigen::Vector3d(0.6, 0, 0.8)).norm(), 1e-15);
	EXPECT_LE((J[1].axis - Eigen::Vector3d::UnitZ()).norm(), 1e-15);
	EXPECT_LE((J[2].axis + Eigen::Vector3d::UnitY()).norm(), 1e-15);
	EXPECT_LE((J[3].axis - Eigen::Vector3d(1, 1, 0) / std::sqrt(2.0)).norm(), 1e-15);

	// shoulder_pitch's origin: the adapter plate (fixed) then its own.
	Eigen::Isometry3d adapter = Eigen::Isometry3d::Identity(), own = Eigen::Isometry3d::Identity();
	adapter.linear() = rpy(1.2, 0.1, -0.4);
	adapter.translation() << 0.02, 0.01, 0.1;
	own.linear() = rpy(0, 0.5, 0);
	own.translation() << 0, 0, 0.03;
	EXPECT_LE(((adapter * own).matrix() - J[2].origin.matrix()).cwiseAbs().maxCoeff(), 1e-15);
	// camera_link after the last moving joint: flange_joint then camera_joint.
	Eigen::Isometry3d flange = Eigen::Isometry3d::Identity(), camera = Eigen::Isometry3d::Identity();
	flange.linear() = rpy(0, 0, 0.25);
	flange.translation() << 0, 0, 0.04;
	camera.linear() = rpy(0.05, -0.1, 1.5);
	camera.translation() << 0.01, -0.02, 0.05;
	EXPECT_LE(((flange * camera).matrix() - chain.tip_to_camera.matrix()).cwiseAbs().maxCoeff(), 1e-15);

	// Masses: the turret (none) and its adapter plate (0.5 kg) are one body,
	// its centre of mass the plate's; the upper arm has none (the cable
	// guide is off the chain); wrist3 (none) carries the flange (0.1 kg).
	EXPECT_EQ(J[0].inertial.mass, 3);
	EXPECT_LE((J[0].inertial.com - Eigen::Vector3d(0.01, 0, 0.02)).norm(), 1e-15);
	EXPECT_LE((J[0].inertial.inertia - Eigen::Vector3d(0.02, 0.03, 0.04).asDiagonal().toDenseMatrix()).norm(), 1e-15);
	EXPECT_EQ(J[1].inertial.mass, 0.5);
	EXPECT_LE((J[1].inertial.com - adapter * Eigen::Vector3d(0, 0.01, 0)).norm(), 1e-15);
	// The plate's tensor turned into the body's axes keeps its eigenvalues.
	const Eigen::Vector3d eig = Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(J[1].inertial.inertia).eigenvalues();
	EXPECT_LE((eig - Eigen::Vector3d(0.001, 0.0015, 0.002)).norm(), 1e-15);
	EXPECT_EQ(J[2].inertial.mass, 0);
	EXPECT_EQ(J[6].inertial.mass, 0.1);

	// Visuals: the chain's links only, each on the body that carries it.
	std::vector<std::string> links;
	for (const auto& v : chain.visuals) links.push_back(v.link + "@" + std::to_string(v.body));
	EXPECT_EQ(
		links, (std::vector<std::string>{
				   "base_link@0", "carriage@1", "turret@2", "adapter_plate@2", "upper_arm@3", "forearm@4", "wrist1@5",
				   "camera_link@7"}));
	const robot::UrdfVisual& plate = chain.visuals[3];
	EXPECT_EQ(plate.geometry.type, robot::UrdfGeometryType::Sphere);
	EXPECT_EQ(plate.geometry.radius, 0.04);
	EXPECT_LE((plate.pose.matrix() - adapter.matrix()).cwiseAbs().maxCoeff(), 1e-15);
	const robot::UrdfVisual& wrist = chain.visuals[6];
	EXPECT_EQ(wrist.geometry.type, robot::UrdfGeometryType::Mesh);
	EXPECT_EQ(wrist.geometry.mesh_filename, "package://mixed7/wrist.stl");
	EXPECT_EQ(wrist.geometry.mesh_scale, Eigen::Vector3d::Constant(0.001));
	EXPECT_EQ(chain.visuals[4].geometry.type, robot::UrdfGeometryType::Cylinder);
	EXPECT_EQ(chain.visuals[4].geometry.length, 0.4);
	EXPECT_EQ(chain.visuals[0].geometry.box_size, Eigen::Vector3d(0.3, 0.3, 0.04));
}

namespace
{
struct BadCase
{
	std::string file, base, camera;
	std::vector<std::string> parts;
};

std::string trimmed(const std::string& s)
{
	const auto b = s.find_first_not_of(' '), e = s.find_last_not_of(' ');
	return b == std::string::npos ? "" : s.substr(b, e - b + 1);
}

std::vector<BadCase> badCases()
{
	std::ifstream in(kData + "bad-urdf/EXPECTED.txt");
	std::vector<BadCase> cases;
	for (std::string line; std::getline(in, line);)
	{
		if (line.empty() || line[0] == '#') continue;
		std::vector<std::string> fields;
		std::size_t start = 0;
		for (std::size_t bar; (bar = line.find(" | ", start)) != std::string::npos; start = bar + 3)
			fields.push_back(trimmed(line.substr(start, bar - start)));
		fields.push_back(trimmed(line.substr(start)));
		if (fields.size() < 4)
			ADD_FAILURE() << "EXPECTED.txt: a line needs file | base | camera | parts: " << line;
		else
			cases.push_back({fields[0], fields[1], fields[2], {fields.begin() + 3, fields.end()}});
	}
	return cases;
}

/// The message of the UrdfError that loading throws ("" if none), checking
/// that nothing was printed and nothing returned.
std::string loadError(const std::string& file, const std::string& base, const std::string& camera)
{
	robot::UrdfChain chain;
	chain.file = "untouched";
	std::string message;
	testing::internal::CaptureStderr();
	testing::internal::CaptureStdout();
	try
	{
		chain = robot::loadUrdfChain(file, base, camera);
	}
	catch (const robot::UrdfError& e)
	{
		message = e.what();
	}
	const std::string err = testing::internal::GetCapturedStderr(), out = testing::internal::GetCapturedStdout();
	EXPECT_EQ(err, "");
	EXPECT_EQ(out, "");
	EXPECT_EQ(chain.file, "untouched");
	EXPECT_TRUE(chain.joints.empty() && chain.visuals.empty());
	return message;
}
}  // namespace

TEST(UrdfChain, AHugeAxisIsItsDirection)
{
	// Found by the URDF fuzzer: the norm of (1e308 1e308 0) overflowed, the
	// axis became NaN and Simbody refused the arm's inertia.
	std::ifstream in(kData + "urdf/mixed7.urdf");
	std::stringstream text;
	text << in.rdbuf();
	std::string urdf = text.str();
	const std::string axis = "<axis xyz=\"1 1 0\"/>";
	ASSERT_NE(urdf.find(axis), std::string::npos);
	urdf.replace(urdf.find(axis), axis.size(), "<axis xyz=\"1e308 1e308 0\"/>");
	const auto path = std::filesystem::temp_directory_path() / ("huge_axis_" + std::to_string(::getpid()) + ".urdf");
	std::ofstream(path) << urdf;
	const robot::UrdfChain chain = robot::loadUrdfChain(path.string(), "base_link", "camera_link");
	std::filesystem::remove(path);
	EXPECT_LE((chain.joints[3].axis - Eigen::Vector3d(1, 1, 0) / std::sqrt(2.0)).norm(), 1e-15);
}

TEST(UrdfChain, EveryBadFileIsOneLineNamingFileElementValueAndExpectation)
{
	const std::vector<BadCase> cases = badCases();
	EXPECT_GE(cases.size(), 18u);
	for (const BadCase& c : cases)
	{
		SCOPED_TRACE(c.file + " " + c.base + " " + c.camera);
		const std::string message = loadError(kData + "bad-urdf/" + c.file, c.base, c.camera);
		ASSERT_NE(message, "") << "no UrdfError";
		EXPECT_EQ(message.find('\n'), std::string::npos) << message;
		EXPECT_NE(message.find(c.file + ": "), std::string::npos) << message;
		for (const std::string& part : c.parts) EXPECT_NE(message.find(part), std::string::npos) << message;
	}
}

TEST(UrdfChain, MissingFileAndFolderAreUrdfErrors)
{
	const std::string missing = kData + "bad-urdf/no_such_file.urdf";
	std::string message = loadError(missing, "base_link", "camera_link");
	EXPECT_NE(message.find(missing + ": file: missing: expected an existing URDF file"), std::string::npos) << message;
	message = loadError(kData + "bad-urdf", "base_link", "camera_link");
	EXPECT_NE(message.find("bad-urdf: file = 'not a regular file': expected a URDF file"), std::string::npos)
		<< message;
}

TEST(UrdfChain, LongValuesAreClippedInTheMessage)
{
	const robot::UrdfError e("f.urdf", "camera link", std::string(5000, 'x'), "a link");
	EXPECT_LT(std::string(e.what()).size(), 300u);
	EXPECT_NE(std::string(e.what()).find("(5000 bytes)"), std::string::npos);
	EXPECT_EQ(e.found().size(), 5000u);
}

namespace
{
namespace files = test::urdf_files;

/// `text` in a scratch file of its own.
std::string urdfFile(const std::string& name, const std::string& text)
{
	const std::filesystem::path p = test::scratch(name + ".urdf");
	std::ofstream(p, std::ios::binary) << text;
	return p.string();
}

/// The deepest element of `text` as TinyXML 2.6, urdfdom's parser, reads it
/// (the reference of the loader's nesting check), -1 if it reports an error.
int tinyXmlDepth(const std::string& text)
{
	TiXmlDocument doc;
	doc.Parse(text.c_str());
	if (doc.Error()) return -1;
	int deepest = 0;
	std::vector<std::pair<const TiXmlElement*, int>> open;
	for (const TiXmlElement* e = doc.FirstChildElement(); e; e = e->NextSiblingElement()) open.emplace_back(e, 1);
	while (!open.empty())
	{
		const auto [e, depth] = open.back();
		open.pop_back();
		deepest = std::max(deepest, depth);
		for (const TiXmlElement* c = e->FirstChildElement(); c; c = c->NextSiblingElement())
			open.emplace_back(c, depth + 1);
	}
	return deepest;
}

/// Whether loading `file` is refused for its nesting (other errors, and a
/// chain loaded, are not).
bool refusedForNesting(const std::string& file)
{
	try
	{
		robot::loadUrdfChain(file, "base_link", "camera_link");
	}
	catch (const robot::UrdfError& e)
	{
		return std::string(e.what()).find(" nested elements (") != std::string::npos;
	}
	return false;
}
}  // namespace

TEST(UrdfChainText, NestingDeeperThanTheLimitIsRefusedBeforeTheParser)
{
	ASSERT_EQ(robot::kMaxUrdfXmlDepth, 1000u);
	// The arm with 999 nested elements in <robot> (1000 levels) loads.
	const std::string at_limit = files::deepArm(999);
	ASSERT_EQ(tinyXmlDepth(at_limit), 1000);
	EXPECT_EQ(robot::loadUrdfChain(urdfFile("deep999", at_limit), "base_link", "camera_link").jointCount(), 6);
	// One more level is refused, naming the file, the line and element, the
	// depth and the limit.
	const std::string over = files::deepArm(1000);
	ASSERT_EQ(tinyXmlDepth(over), 1001);
	const std::string file = urdfFile("deep1000", over);
	const int line = 1 + static_cast<int>(std::count(over.begin(), over.begin() + over.find("<a>"), '\n'));
	EXPECT_EQ(
		loadError(file, "base_link", "camera_link"),
		file + ": document line " + std::to_string(line) +
			" <a> = 'nested 1001 elements deep': expected at most 1000 nested elements (a URDF nests about 5; a "
			"deeper document overflows the XML parser's stack)");
	// The depth that overflowed the 8 MB stack of every command (SIGSEGV).
	EXPECT_TRUE(refusedForNesting(urdfFile("deep40000", files::deepArm(40000))));
}

TEST(UrdfChainText, EndTagsHiddenInMarkupDoNotCount)
{
	// Each piece of markup holds a "</a>" that is none to TinyXML: a count
	// of the text's end tags would put these documents 1000 levels higher
	// than they are. TinyXML itself says how deep each goes.
	for (const auto& [name, markup] : files::hiddenEndTags())
	{
		SCOPED_TRACE(name);
		std::set<bool> outcomes;
		for (const int n : {998, 999, 1000})
		{
			const std::string text = files::deepArm(n, markup);
			const int depth = tinyXmlDepth(text);
			ASSERT_GE(depth, 999);
			EXPECT_EQ(refusedForNesting(urdfFile("hidden_" + name, text)), depth > 1000) << depth;
			outcomes.insert(depth > 1000);
		}
		EXPECT_EQ(outcomes.size(), 2u);	 // both sides of the limit tried
	}
	// Start tags in a comment, in CDATA or in an attribute open nothing.
	for (const std::string& skipped : {"<!-- <a> -->", "<![CDATA[<a>]]>", "<b x=\"<a>\"/>"})
	{
		SCOPED_TRACE(skipped);
		std::string opens;
		for (int i = 0; i < 3000; ++i) opens += skipped;
		std::string text = files::longChain(0);
		text.insert(text.rfind("</robot>"), opens);
		ASSERT_EQ(tinyXmlDepth(text), 3);  // robot, joint, parent
		EXPECT_EQ(robot::loadUrdfChain(urdfFile("skipped_opens", text), "base_link", "camera_link").jointCount(), 6);
	}
}

TEST(UrdfChainText, LargeFilesAndOtherEncodingsAreRefusedUnparsed)
{
	// The limit itself loads (the arm, then spaces), a byte more does not,
	// and is not read: a sparse file of 1 GiB is refused by its size.
	std::string text = files::longChain(0);
	text.resize(robot::kMaxUrdfBytes, ' ');
	EXPECT_EQ(robot::loadUrdfChain(urdfFile("at_limit", text), "base_link", "camera_link").jointCount(), 6);
	const std::string over = urdfFile("over_limit", text + " ");
	EXPECT_EQ(
		loadError(over, "base_link", "camera_link"),
		over + ": file = '16777217 bytes': expected a URDF file of at most 16777216 bytes (16 MiB)");
	const std::string huge = urdfFile("sparse_gib", "");
	std::filesystem::resize_file(huge, 1u << 30);
	EXPECT_NE(loadError(huge, "base_link", "camera_link").find("'1073741824 bytes'"), std::string::npos);
	// UTF-8 only (a byte-order mark at the start is skipped).
	EXPECT_EQ(
		robot::loadUrdfChain(urdfFile("bom", "\xEF\xBB\xBF" + files::longChain(0)), "base_link", "camera_link")
			.jointCount(),
		6);
	const std::string latin1 = urdfFile("latin1", "<!-- r\xE9sum\xE9 -->\n" + files::longChain(0));
	EXPECT_EQ(
		loadError(latin1, "base_link", "camera_link"),
		latin1 +
			": document line 1, byte 6 = '\\xE9sum': expected UTF-8 text without U+FEFF (but at the start), U+FFFE "
			"or U+FFFF");
}

TEST(UrdfChainText, AHundredThousandFixedJointsLoadInLinearWork)
{
	// The chain search walked a string of every link above the camera for
	// each link: 10^5 fixed joints took a minute of CPU. Loaded in a child
	// with 10 s of CPU time at most (it takes under one; the search is linear,
	// tests/bench's BM_UrdfLongChain measures it at four sizes).
	constexpr int fixed = 100000;
	const std::string file = urdfFile("long_chain", files::longChain(fixed));
	const pid_t child = fork();
	ASSERT_GE(child, 0);
	if (child == 0)
	{
		const rlimit budget{10, 10};
		setrlimit(RLIMIT_CPU, &budget);
		const robot::UrdfChain chain = robot::loadUrdfChain(file, "base_link", "camera_link");
		// The fixed joints compose into the first moving joint's origin: 1 m
		// along x in 10^5 steps of 10 um; camera_link sits on the last link.
		bool right = chain.jointCount() == 6 && chain.joints[0].name == "m1" && chain.joints[5].child_link == "l6";
		right = right && (chain.joints[0].origin.translation() - Eigen::Vector3d(1, 0, 0)).norm() < 1e-9 &&
				chain.joints[0].origin.linear().isIdentity(0) &&
				chain.joints[1].origin.isApprox(Eigen::Isometry3d::Identity()) &&
				chain.tip_to_camera.isApprox(Eigen::Isometry3d::Identity());
		std::_Exit(right ? 0 : 1);
	}
	int status = 0;
	ASSERT_EQ(waitpid(child, &status, 0), child);
	EXPECT_FALSE(WIFSIGNALED(status)) << "signal " << WTERMSIG(status) << " (SIGXCPU: over 10 s of CPU)";
	EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << "the chain of 10^5 fixed joints is not the file's";
}

TEST(UrdfChainText, SpeedsAndEffortsOfZeroOrLessAreNoneGiven)
{
	// A published file writes velocity -1 (Halodi's Eve): no limit given, not
	// a bad file; the loader keeps what is written, [robot] dq_max decides.
	const robot::UrdfChain chain = robot::loadUrdfChain(kData + "urdf/no_speed_limit.urdf", "base_link", "camera_link");
	EXPECT_EQ(chain.joints[0].velocity, -1);
	EXPECT_EQ(chain.joints[0].effort, 0);
	EXPECT_EQ(chain.joints[1].velocity, 2);
	EXPECT_EQ(chain.joints[1].effort, 10);
}

TEST(UrdfChainMeshes, PathsResolveInsideTheUrdfsFolderOrPackage)
{
	// A ROS package: my_arm/package.xml, my_arm/urdf/arm.urdf, my_arm/meshes/.
	namespace fs = std::filesystem;
	const fs::path pkg = test::scratch("packages") / "my_arm";
	fs::create_directories(pkg / "urdf" / "meshes");
	fs::create_directories(pkg / "meshes");
	std::ofstream(pkg / "package.xml") << "<package><name>my_arm</name></package>\n";
	const auto meshOf = [&](const fs::path& urdf, const std::string& filename) {
		std::string text = files::longChain(0);
		const std::string link = "<link name=\"l2\"/>";
		text.replace(
			text.find(link), link.size(),
			"<link name=\"l2\"><visual><geometry><mesh filename=\"" + filename + "\"/></geometry></visual></link>");
		std::ofstream(urdf) << text;
		return robot::loadUrdfChain(urdf.string(), "base_link", "camera_link").visuals.at(0).geometry.mesh_path;
	};
	const fs::path urdf = pkg / "urdf" / "arm.urdf";
	const std::string root = fs::weakly_canonical(pkg).string();
	EXPECT_EQ(meshOf(urdf, "package://my_arm/meshes/l2.stl"), root + "/meshes/l2.stl");
	EXPECT_EQ(meshOf(urdf, "meshes/l2.stl"), root + "/urdf/meshes/l2.stl");
	EXPECT_EQ(meshOf(urdf, "file://" + (pkg / "urdf" / "l2.dae").string()), root + "/urdf/l2.dae");
	EXPECT_EQ(meshOf(urdf, "model://my_arm/l2.dae"), "");
	// Without a package.xml above it, package:// is the URDF's folder.
	const fs::path loose = test::scratch("loose_arm");
	fs::create_directories(loose);
	EXPECT_EQ(
		meshOf(loose / "arm.urdf", "package://loose_arm/meshes/l2.stl"),
		fs::weakly_canonical(loose).string() + "/meshes/l2.stl");

	// Out of what the URDF names: refused, naming the mesh and where it leads.
	fs::create_symlink("/etc/passwd", pkg / "urdf" / "meshes" / "link.stl");
	for (const std::string& outside :
		 {std::string("../../elsewhere.stl"), std::string("/etc/shadow"), std::string("file:///etc/shadow"),
		  std::string("package://my_arm/../../x.stl"), std::string("package://other/x.stl/../../../../../etc/passwd"),
		  std::string("meshes/link.stl")})
	{
		SCOPED_TRACE(outside);
		std::string message;
		try
		{
			meshOf(urdf, outside);
		}
		catch (const robot::UrdfError& e)
		{
			message = e.what();
		}
		EXPECT_NE(
			message.find(
				"arm.urdf: <link name=\"l2\"> <visual> <mesh> filename = '" + outside +
				"': expected a mesh file inside "),
			std::string::npos)
			<< message;
		EXPECT_EQ(message.find('\n'), std::string::npos);
	}
}
