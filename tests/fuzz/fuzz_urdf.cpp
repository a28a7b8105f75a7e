/// libFuzzer target over URDF text -> loadUrdfChain -> UrdfArm -> kinematics
/// at the middle of the limits (0 for a continuous joint), and, when every
/// body has its inertial, a few drive periods of servo = dynamic from rest
/// there. A finding is an exception other than robot::UrdfError from the
/// loader, any exception from a chain it accepted (but the dynamic step's
/// divergence error, its refusal to output a NaN), non-finite kinematics or
/// joint state at a finite q, a sanitizer report, or a parse that does not
/// return (libFuzzer's -timeout).
/// The loader reads files: each input is written to one file in /dev/shm.

#include <tfservo/robot/UrdfArm.h>

#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <fstream>
#include <string>

namespace
{
[[noreturn]] void finding(const char* what)
{
	std::fprintf(stderr, "fuzz_urdf: %s\n", what);
	std::abort();
}

const std::string& inputFile()
{
	static const std::string file = "/dev/shm/tfservo-fuzz-urdf-" + std::to_string(getpid()) + ".urdf";
	return file;
}
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
	using namespace tfservo::robot;
	{
		std::ofstream out(inputFile(), std::ios::binary | std::ios::trunc);
		out.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
	}
	UrdfChain chain;
	try
	{
		chain = loadUrdfChain(inputFile(), "base_link", "camera_link");
	}
	catch (const UrdfError&)
	{
		return 0;  // bad input, told as such
	}
	catch (const std::exception& e)
	{
		finding((std::string("the loader threw something else than UrdfError: ") + e.what()).c_str());
	}
	try
	{
		const int n = chain.jointCount();
		ArmVector q(n);
		tfservo::JointLimitsX limits;
		limits.q_min.resize(n);
		limits.q_max.resize(n);
		DriveSettings<Eigen::Dynamic> drive{ArmVector::Constant(n, 8.0), ArmVector(n), 0.001};
		for (int i = 0; i < n; ++i)
		{
			const UrdfJoint& j = chain.joints[static_cast<std::size_t>(i)];
			q[i] = j.type == UrdfJointType::Continuous ? 0.0 : 0.5 * (j.lower + j.upper);
			limits.q_min[i] = std::isfinite(j.lower) ? j.lower : -M_PI;
			limits.q_max[i] = std::isfinite(j.upper) ? j.upper : M_PI;
			drive.effort_max[i] = j.effort > 0 ? j.effort : 100.0;
		}
		const bool dynamic = missingInertial(chain).empty();
		UrdfArm arm(std::move(chain));
		const ArmKinematics k = arm.kinematics(q);
		if (!k.fMc.matrix().allFinite() || !k.J.allFinite() || !std::isfinite(k.manipulability) ||
			!k.dmanipulability_dq.allFinite())
			finding("non-finite kinematics of an accepted chain at a finite q");
		if (dynamic)
		{
			arm.placeAtRest(q);
			HardStops stops;
			StepReportX report;
			try
			{
				arm.stepDynamic(
					drive, limits, JointLimitPolicy::Clamp, stops, ArmVector::Constant(q.size(), 0.1), 0.003, report);
			}
			catch (const std::runtime_error& e)
			{
				if (std::string(e.what()).find("the simulation diverged") == std::string::npos) throw;
			}
			if (!arm.drivenPositions().allFinite() || !arm.drivenVelocities().allFinite() ||
				!limits.contains(arm.drivenPositions()))
				finding("servo = dynamic left a non-finite joint state or the limits");
		}
	}
	catch (const std::exception& e)
	{
		finding((std::string("an accepted chain threw: ") + e.what()).c_str());
	}
	return 0;
}
