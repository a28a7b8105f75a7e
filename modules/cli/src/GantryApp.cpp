#include "tfservo/cli/GantryApp.h"

#include <tfservo/config/ConfigText.h>
#include <tfservo/core/version.h>
#include <tfservo/experiment/ExperimentConfig.h>
#include <tfservo/robot/Gantry.h>
#include <tfservo/robot/GantrySchema.h>
#include <tfservo/robot/afma6_closed_form.h>

#include <mrpt/poses/CPose3D.h>

#include <cstdio>
#include <iostream>

#include "CommandLine.h"

namespace tfservo::cli
{
void GantryApp::initialize(int argc, const char** argv)
{
	TCLAP::CmdLine cmd("Print the Afma6 gantry camera pose and Jacobian at a joint position", ' ', kVersion);
	TCLAP::UnlabeledValueArg<std::string> ini(
		"ini", "INI file with a [robot] section (defaults: the paper's Table 1)", false, "", "FILE.ini", cmd);
	TCLAP::ValueArg<std::string> q_arg(
		"q", "q", "joint position \"[q1 q2 q3 q4 q5 q6]\" in m m m deg deg deg", false, "", "VECTOR", cmd);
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
	robot::Gantry gantry(options_);
	const Vector6d q = gantry.jointPositions();
	const Eigen::Isometry3d fMc = gantry.cameraPose();
	const Matrix6d J = gantry.cameraJacobian();

	const Vector6d q_display = toDisplayUnits(q);
	std::printf("tfservo-gantry: Afma6 gantry (Simbody model, servo = %s)\n", robot::toString(options_.servo));
	std::printf(
		"q (mm mm mm deg deg deg) = [%.3f %.3f %.3f %.3f %.3f %.3f]\n", q_display[0], q_display[1], q_display[2],
		q_display[3], q_display[4], q_display[5]);
	Eigen::Matrix4d m = fMc.matrix();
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
	std::cout << "camera Jacobian J (rows vx vy vz wx wy wz; columns q1..q6) =\n" << J << "\n";
	std::printf("det J = %.12f (closed form cos q5 = %.12f)\n", J.determinant(), robot::afma6::jacobianDeterminant(q));
	return 0;
}

}  // namespace tfservo::cli
