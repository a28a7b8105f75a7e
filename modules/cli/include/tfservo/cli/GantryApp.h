#pragma once
/// tfservo-gantry as a class: the robot of a [robot] section (the Afma6
/// gantry by default, or a URDF arm) at a joint position: its camera pose
/// fMc, camera Jacobian, det J and manipulability, joint limits and speed
/// limits; with no --q, at the [robot] q_init of the file (or the defaults).
///   tfservo-gantry [FILE.ini] [--q "[q1 ... qN]"]

#include <tfservo/cli/App.h>
#include <tfservo/robot/RobotOptions.h>

namespace tfservo::cli
{
class GantryApp : public Command
{
   public:
	void initialize(int argc, const char** argv) override;
	/// Prints the model at q; 0.
	int run() override;

   private:
	robot::RobotOptions options_;
};

}  // namespace tfservo::cli
