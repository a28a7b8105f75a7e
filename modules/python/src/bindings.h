#pragma once
/// The parts of the extension tfservo._tfservo, one function each that adds
/// its classes and functions to the module (module.cpp calls them), and
/// what they share.

#include <tfservo/experiment/ExperimentConfig.h>
#include <tfservo/experiment/SignalStop.h>

#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <string>
#include <vector>

namespace tfservo::python
{
namespace py = pybind11;

void bindController(py::module_& m);
void bindRobots(py::module_& m);
void bindRuns(py::module_& m);
void bindCampaigns(py::module_& m);

/// An experiment file with `--set` overrides; with an empty `ini`, the
/// defaults (the gantry of the paper, the run named "python") with the
/// overrides, `name` standing for the file in errors.
experiment::ExperimentConfig loadConfig(
	const std::string& ini, const std::vector<std::string>& overrides, const std::string& name);

/// Each line a tfservo.ConfigWarning (a key set where it has no effect: the
/// work goes on without it); raises when the warnings filter makes it an
/// error.
void warnOfKeys(const std::vector<std::string>& lines);

/// A SIGINT that Python's own handler took, after the caller's last
/// bytecode and before `stop`'s handler, is `stop`'s: Python would raise it
/// only once the work had ended, without its result.
void takePendingInterrupt(experiment::SignalStop& stop);

/// Raises KeyboardInterrupt with `result`, what the work that a SIGINT
/// stopped completed (its outputs are complete), as its `result` attribute.
[[noreturn]] void raiseInterrupted(const py::object& result);

}  // namespace tfservo::python
