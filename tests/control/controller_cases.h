#pragma once
/// The cross-check cases as data, for the Python package's test
/// (tests/python/test_controller.py): with TFSERVO_CONTROLLER_CASES set to a
/// file, each case is appended to it as a JSON line: the controller's
/// [controller] keys as the schema writes them, the limits, the task, the
/// robot's state, the time, q0 of the reset, the C++ joint rates of a
/// controller built from those keys reloaded (as the Python package builds
/// it) and ViSP's.

#include <tfservo/control/ControllerSchema.h>
#include <tfservo/control/TaskFunctionController.h>

#include <mrpt/config/CConfigFileMemory.h>
#include <nlohmann/json.hpp>

#include <cstdlib>
#include <fstream>
#include <string>
#include <vector>

namespace tfservo::control::test
{
inline const char* controllerCasesFile() { return std::getenv("TFSERVO_CONTROLLER_CASES"); }

template <class V>
nlohmann::json numbers(const V& v)
{
	nlohmann::json a = nlohmann::json::array();
	for (Eigen::Index i = 0; i < v.size(); ++i) a.push_back(v[i]);
	return a;
}

template <int N>
void writeControllerCase(
	const ControllerParamsTpl<N>& p, const JointLimitsTpl<N>& limits, const Task& task, const RobotStateTpl<N>& robot,
	double t, const JointVector<N>& q0, const std::vector<double>& qdot_visp)
{
	// The joints' units tfservo.Controller assumes without `prismatic`.
	const JointUnits units = defaultJointUnits(N);
	ControllerOptions options(units);
	static_cast<ControllerParamsX&>(options) = ControllerParamsX(p);
	mrpt::config::CConfigFileMemory ini;
	controllerSchema().save(options, ini, "controller");
	ControllerOptions reloaded(units);
	controllerSchema().load(reloaded, ini, "controller");
	TaskFunctionControllerTpl<N> c(reloaded.forJoints<N>(), limits);
	c.reset(q0, 0.0);
	const auto& r = c.step(task, robot, t);

	nlohmann::json j;
	std::vector<std::string> keys;
	ini.getAllKeys("controller", keys);
	for (const auto& k : keys) j["settings"][k] = ini.read_string("controller", k, "");
	j["joints"] = N;
	j["q_min"] = numbers(limits.q_min);
	j["q_max"] = numbers(limits.q_max);
	for (int i = 0; i < task.size(); ++i)
	{
		const Feature& f = task[i];
		const bool line = f.kind == FeatureKind::Line;
		j["kinds"].push_back(line ? "line" : "point");
		j["features"].push_back(numbers(f.s));
		j["desired"].push_back(numbers(f.s_star));
		j["depth"].push_back(f.Z);
		j["desired_depth"].push_back(f.Z_star);
		j["planes"].push_back(numbers(f.plane));
		j["desired_planes"].push_back(numbers(f.plane_star));
	}
	for (int row = 0; row < 6; ++row) j["J"].push_back(numbers(robot.J.row(row)));
	j["q"] = numbers(robot.q);
	j["det_J"] = robot.det_J;
	j["ddet_dq"] = numbers(robot.ddet_dq);
	j["t"] = t;
	j["q0"] = numbers(q0);
	j["qdot_cpp"] = numbers(r.qdot);
	j["status_cpp"] = toString(r.status);
	j["qdot_visp"] = qdot_visp;
	std::ofstream(controllerCasesFile(), std::ios::app) << j.dump() << '\n';
}

}  // namespace tfservo::control::test
