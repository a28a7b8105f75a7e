/// The extension tfservo._tfservo: the errors, the shared data folder, and
/// the parts of bindings.h. The pure-Python package tfservo/ over it is the
/// API (docs/python.md); names with a leading underscore are its own.

#include <tfservo/config/ConfigError.h>
#include <tfservo/config/paths.h>
#include <tfservo/core/version.h>
#include <tfservo/experiment/Experiment.h>

#include <dlfcn.h>

#include <cstdlib>

#include "bindings.h"

namespace tfservo::python
{
namespace
{
/// tfservo.ConfigError and tfservo.RunError, made once, never freed (the
/// interpreter keeps the module).
PyObject* config_error = nullptr;
PyObject* run_error = nullptr;
PyObject* config_warning = nullptr;

/// The folder of this extension's own file.
std::filesystem::path extensionFile()
{
	Dl_info info{};
	if (dladdr(reinterpret_cast<const void*>(&extensionFile), &info) == 0 || !info.dli_fname) return {};
	return info.dli_fname;
}

void raiseConfigError(const config::ConfigError& e)
{
	const py::gil_scoped_acquire locked;
	py::object error = py::reinterpret_borrow<py::object>(config_error)(e.what());
	error.attr("file") = e.file();
	error.attr("section") = e.section();
	error.attr("key") = e.key();
	error.attr("found") = e.found();
	error.attr("expected") = e.expected();
	error.attr("message") = std::string(e.what());
	PyErr_SetObject(config_error, error.ptr());
}
}  // namespace

experiment::ExperimentConfig loadConfig(
	const std::string& ini, const std::vector<std::string>& overrides, const std::string& name)
{
	experiment::ExperimentConfig c =
		ini.empty() ? experiment::ExperimentConfig::fromText("[experiment]\nname = python\n", name, overrides)
					: experiment::ExperimentConfig::load(config::resolveIniFile(ini).string(), overrides);
	std::vector<std::string> lines;
	for (const auto& w : c.warnings) lines.push_back(w.text);
	warnOfKeys(lines);
	return c;
}

void warnOfKeys(const std::vector<std::string>& lines)
{
	for (const std::string& line : lines)
		if (PyErr_WarnEx(config_warning, line.c_str(), 2) != 0) throw py::error_already_set();
}

void takePendingInterrupt(experiment::SignalStop& stop)
{
	if (PyErr_CheckSignals() == 0) return;
	if (!PyErr_ExceptionMatches(PyExc_KeyboardInterrupt)) throw py::error_already_set();
	PyErr_Clear();
	stop.request();
}

[[noreturn]] void raiseInterrupted(const py::object& result)
{
	py::object error = py::reinterpret_borrow<py::object>(PyExc_KeyboardInterrupt)();
	error.attr("result") = result;
	PyErr_SetObject(PyExc_KeyboardInterrupt, error.ptr());
	throw py::error_already_set();
}

}  // namespace tfservo::python

PYBIND11_MODULE(_tfservo, m)
{
	namespace py = pybind11;
	using namespace tfservo;
	m.doc() = "tfservo's C++ core (the package tfservo is its API)";
	m.attr("__version__") = kVersion;

	// The build tree's extension finds ini/ and share/tfservo/ as its
	// commands do; an installed one finds the install prefix's. The runs
	// it forks inherit the choice.
	if (!std::getenv("TFSERVO_SHARE_DIR"))
	{
		const auto dir = config::findSharedDataDir(python::extensionFile(), nullptr);
		setenv("TFSERVO_SHARE_DIR", dir.c_str(), 0);
	}
	m.attr("share_dir") = config::sharedDataDir().string();

	python::config_error = PyErr_NewExceptionWithDoc(
		"tfservo.ConfigError",
		"Bad input (an experiment or campaign file, an override, a setting): file, section, key, found "
		"and expected say where and what; message is the whole sentence. The command line's exit code 2.",
		PyExc_ValueError, nullptr);
	python::run_error = PyErr_NewExceptionWithDoc(
		"tfservo.RunError",
		"A run that failed once started (a write error, the model's own error); its summary.json says so.",
		PyExc_RuntimeError, nullptr);
	python::config_warning = PyErr_NewExceptionWithDoc(
		"tfservo.ConfigWarning",
		"A key set where it has no effect (sns_ddq_max without limits = sns, ...): the run goes on without it, "
		"as the commands' warning says on stderr.",
		PyExc_UserWarning, nullptr);
	m.attr("ConfigError") = py::handle(python::config_error);
	m.attr("ConfigWarning") = py::handle(python::config_warning);
	m.attr("RunError") = py::handle(python::run_error);
	py::register_exception_translator([](std::exception_ptr p) {
		try
		{
			if (p) std::rethrow_exception(p);
		}
		catch (const config::ConfigError& e)
		{
			python::raiseConfigError(e);
		}
		catch (const experiment::RunError& e)
		{
			PyErr_SetString(python::run_error, e.what());
		}
	});

	python::bindController(m);
	python::bindRobots(m);
	python::bindRuns(m);
	python::bindCampaigns(m);
}
