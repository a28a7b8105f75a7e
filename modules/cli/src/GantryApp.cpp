#include "tfservo/cli/GantryApp.h"

#include <tfservo/config/ConfigText.h>
#include <tfservo/core/version.h>
#include <tfservo/experiment/ExperimentConfig.h>
#include <tfservo/robot/Robot.h>
#include <tfservo/robot/RobotSchema.h>

#include <mrpt/poses/CPose3D.h>

#include <cstdio>
#include <iostream>

#include "CommandLine.h"

namespace tfservo::cli
{
void GantryApp::initialize(int argc, const char** argv)
{
	TCLAP::CmdLine cmd(
		"Print a robot's camera pose, Jacobian, singularity measures and limits at a joint position (the Afma6 "
		"gantry, or the URDF arm of [robot] model = urdf)",
		' ', kVersion);
	TCLAP::UnlabeledValueArg<std::string> ini(
		"ini", "INI file with a [robot] section (defaults: the paper's Table 1)", false, "", "FILE.ini", cmd);
	TCLAP::ValueArg<std::string> q_arg(
		"q", "q",
		"joint position \"[q1 ... qN]\" in the robot's units (afma6: m m m deg deg deg; arms: deg per revolute "
		"joint)",
		false, "", "VECTOR", cmd);
	parseCommandLine(cmd, argc, argv);

	auto file =
		ini.getValue().empty() ? config::ConfigText::fromText("", "--q") : config::ConfigText::fromFile(ini.getValue());
	// --q goes through the same validation as q_init in a file.
	if (q_arg.isSet()) file.applyOverride("robot.q_init=" + q_arg.getValue());
	// An experiment file is welcome (its [robot] is read), a misspelt
	// [robot] is not: it would give the defaults.
	experiment::ExperimentConfig::checkSections(file);
	robot::robotSchema().load(options_, file);
}

int GantryApp::run()
{
	const std::unique_ptr<robot::Robot> robot = robot::makeRobot(options_);
	const JointVectorX q = robot->jointPositions();
	const robot::RobotKinematics kin = robot->kinematics(SingularityMeasure::Manipulability, false);
	const JointUnits& units = options_.units;

	std::printf(
		"tfservo-gantry: %s (Simbody model, servo = %s)\n", options_.description().c_str(),
		robot::toString(options_.servo));
	const JointVectorX q_display = units.toDisplay(q);
	std::string unit_names, values;
	for (int i = 0; i < q.size(); ++i)
	{
		unit_names += (i ? " " : "") + std::string(units.isPrismatic(i) ? "mm" : "deg");
		char v[32];
		std::snprintf(v, sizeof(v), "%s%.3f", i ? " " : "", q_display[i]);
		values += v;
	}
	std::printf("q (%s) = [%s]\n", unit_names.c_str(), values.c_str());
	Eigen::Matrix4d m = kin.fMc.matrix();
	mrpt::math::CMatrixDouble44 hm;
	for (int r = 0; r < 4; ++r)
		for (int c = 0; c < 4; ++c) hm(r, c) = m(r, c);
	const mrpt::poses::CPose3D pose(hm);
	std::printf(
		"camera pose fMc: x y z = %.6f %.6f %.6f m, yaw pitch roll = %.4f "
		"%.4f %.4f deg\n",
		pose.x(), pose.y(), pose.z(), mrpt::RAD2DEG(pose.yaw()), mrpt::RAD2DEG(pose.pitch()),
		mrpt::RAD2DEG(pose.roll()));
	std::cout << "fMc =\n" << m << "\n";
	std::cout << "camera Jacobian J (rows vx vy vz wx wy wz; columns q1..q" << q.size() << ") =\n" << kin.J << "\n";
	if (const auto closed = options_.closedFormDeterminant(q))
		std::printf("det J = %.12f (closed form %s = %.12f)\n", kin.det_J, closed->formula.c_str(), closed->value);
	else if (options_.jacobianIsSquare())
		std::printf("det J = %.12f\n", kin.det_J);
	std::printf("manipulability sqrt(det(J J^T)) = %.12f\n", kin.singularity);
	std::printf("joint limits and speed limits:\n");
	for (int i = 0; i < q.size(); ++i)
		std::printf(
			"  q%d %-24s [%.3f, %.3f] %s, dq_max %.3f %s/s\n", i + 1, options_.jointName(i).c_str(),
			units.toDisplay(i, options_.limits.q_min[i]), units.toDisplay(i, options_.limits.q_max[i]),
			units.displayName(i), units.toDisplay(i, options_.dq_max[i]), units.displayName(i));
	return 0;
}

}  // namespace tfservo::cli
