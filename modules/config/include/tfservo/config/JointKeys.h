#pragma once
/// Joint-space keys: one number per joint of the robot, each in the unit of
/// its joint's kind (m or deg, m/s or deg/s, ...), as many as the robot has
/// joints. The options type holds the robot's joints as `units` (a
/// JointUnits), known before the key is read: [robot] from its model,
/// [controller] from [robot].

#include <tfservo/config/Schema.h>
#include <tfservo/core/joints.h>

#include <string>
#include <vector>

namespace tfservo::config
{
/// How a joint-space key writes its numbers: each in the unit of its joint's
/// kind.
struct JointQuantity
{
	Unit prismatic, revolute;
	const char* per_joint;	///< the unit column of the docs
	const char* afma6;	///< the gantry's units, q1..q6

	Unit of(const JointUnits& units, int joint) const { return units.isPrismatic(joint) ? prismatic : revolute; }
	/// Every joint's unit, in order: "m m m deg deg deg".
	std::string names(const JointUnits& units) const
	{
		std::string t;
		for (int i = 0; i < units.joints; ++i) t += (i ? " " : "") + std::string(of(units, i).name);
		return t;
	}
};

inline const JointQuantity kJointPosition{units::m, units::deg, "m or deg per joint", "m m m deg deg deg"};
inline const JointQuantity kJointRate{
	units::m_per_s, units::deg_per_s, "m/s or deg/s per joint", "m/s m/s m/s deg/s deg/s deg/s"};
inline const JointQuantity kJointAcceleration{
	units::m_per_s2, units::deg_per_s2, "m/s^2 or deg/s^2 per joint", "m/s^2 m/s^2 m/s^2 deg/s^2 deg/s^2 deg/s^2"};
inline const JointQuantity kJointBandwidth{units::hz, units::hz, "Hz per joint", "Hz Hz Hz Hz Hz Hz"};
inline const JointQuantity kJointEffort{Unit{"N"}, Unit{"N.m"}, "N or N.m per joint", "N N N N.m N.m N.m"};

/// What a joint vector's elements may be.
enum class JointSign
{
	Any,
	Positive,
	NonNegative
};

/// Adds the joint-space key `key` to `s`: `get(options)` is a JointVectorX of
/// the options' `units.joints` values, in SI.
template <class T, class Get>
void jointVector(
	Schema<T>& s, const std::string& key, Get get, const std::string& doc, const JointQuantity& quantity,
	JointSign sign)
{
	const char* rule = sign == JointSign::Positive ? ", > 0" : sign == JointSign::NonNegative ? ", >= 0" : "";
	const char* kind = sign == JointSign::Positive		? " positive"
					   : sign == JointSign::NonNegative ? " non-negative"
														: "";
	s.custom(
		key, quantity.per_joint, std::string("one number per joint") + rule + " (afma6: " + quantity.afma6 + ")", doc,
		[=](T& o, const std::string& text) {
			const int n = o.units.joints;
			const auto v = parseVector(text, static_cast<std::size_t>(n));
			const std::string expected = std::to_string(n) + kind + " numbers (" + quantity.names(o.units) + ")";
			if (!v) throw typename Schema<T>::InvalidValue{expected};
			JointVectorX& out = get(o);
			out.resize(n);
			for (int i = 0; i < n; ++i)
			{
				const double x = (*v)[static_cast<std::size_t>(i)];
				if ((sign == JointSign::Positive && !(x > 0)) || (sign == JointSign::NonNegative && !(x >= 0)))
					throw typename Schema<T>::InvalidValue{expected};
				out[i] = quantity.of(o.units, i).toSI(x);
			}
		},
		[=](const T& o) {
			const JointVectorX& v = get(o);
			std::vector<double> file(static_cast<std::size_t>(v.size()));
			for (int i = 0; i < v.size(); ++i) file[static_cast<std::size_t>(i)] = quantity.of(o.units, i).fromSI(v[i]);
			return formatVector(file.data(), file.size());
		});
}

}  // namespace tfservo::config
