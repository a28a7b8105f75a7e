#pragma once
/// The [robot] INI section (target tfservo::robot_config, kept apart so that
/// the robots themselves never depend on MRPT's config classes).

#include <tfservo/config/Schema.h>
#include <tfservo/robot/RobotOptions.h>

#include <filesystem>

namespace tfservo::robot
{
const config::Schema<RobotOptions>& robotSchema();

/// For config::Loadable<RobotOptions>.
inline const config::Schema<RobotOptions>& sectionSchema(const RobotOptions*) { return robotSchema(); }

/// Where `urdf_file` of the INI file `ini` is: relative to the INI's
/// folder, then in <shared data>/robots/ (the shipped arms); the first
/// candidate when neither exists (its error names it).
std::filesystem::path resolveUrdfFile(const std::string& urdf_file, const std::string& ini);

}  // namespace tfservo::robot
