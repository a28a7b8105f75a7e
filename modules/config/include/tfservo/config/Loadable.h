#pragma once
/// MRPT's CLoadableOptions interface for any plain option struct T that has
/// a schema: Loadable<T> is a T (its members as they are) that loads, saves
/// and dumps itself through `sectionSchema(const T*)`, the function each
/// option module declares next to its schema (found by argument-dependent
/// lookup). The cores keep plain structs; MRPT-style callers use this.
///
///   tfservo::config::Loadable<tfservo::robot::RobotOptions> robot;
///   robot.loadFromConfigFile(ini, "robot");
///   tfservo::robot::Gantry gantry(robot);

#include <tfservo/config/Schema.h>

#include <mrpt/config/CLoadableOptions.h>

#include <ostream>

namespace tfservo::config
{
template <class T>
class Loadable : public T, public mrpt::config::CLoadableOptions
{
   public:
	Loadable() = default;
	Loadable(const T& options) : T(options) {}

	static const Schema<T>& schema() { return sectionSchema(static_cast<const T*>(nullptr)); }

	/// Strict: unknown keys, bad values and broken rules throw ConfigError
	/// (file, section, key, value, expectation); *this is unchanged then.
	void loadFromConfigFile(const mrpt::config::CConfigFileBase& source, const std::string& section) override
	{
		schema().load(*this, source, section);
	}
	/// Every key, defaults included: the file reloads to identical options.
	void saveToConfigFile(mrpt::config::CConfigFileBase& target, const std::string& section) const override
	{
		schema().save(*this, target, section);
	}
	void dumpToTextStream(std::ostream& out) const override { out << schema().text(*this); }
};

}  // namespace tfservo::config
