#pragma once
/// tfservo-gantry as a class: the robot of a [robot] section (the Afma6
/// gantry by default, or a URDF arm) at a joint position: its camera pose
/// fMc, camera Jacobian, det J and manipulability, joint limits and speed
/// limits; with no --q, at the [robot] q_init of the file (or the defaults).
///   tfservo-gantry [FILE.ini] [--q "[q1 ... qN]"]

#include <tfservo/robot/RobotOptions.h>

namespace tfservo::cli
{
class GantryApp
{
   public:
	/// Throws config::ConfigError (exit code 2) and ExitRequest (App.h).
	void initialize(int argc, const char** argv);
	/// Prints the model at q; 0.
	int run();

   private:
	robot::RobotOptions options_;
};

}  // namespace tfservo::cli
