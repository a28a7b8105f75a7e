/// tfservo.run and tfservo.Session: one experiment, whole or frame by
/// frame, its summary as summary.json has it and its trace as trace.csv's
/// columns.

#include <tfservo/experiment/Experiment.h>
#include <tfservo/experiment/OutputFolder.h>
#include <tfservo/experiment/Plots.h>
#include <tfservo/experiment/SignalStop.h>

#include <nlohmann/json.hpp>

#include <atomic>
#include <memory>
#include <optional>

#include "arrays.h"
#include "bindings.h"

namespace tfservo::python
{
namespace
{
using namespace pybind11::literals;
using experiment::ExperimentConfig;
using experiment::RunSummary;

/// A run's trace in memory, column by column, from the table trace.csv is
/// written from: the same values, bit for bit.
class TraceCollector
{
   public:
	explicit TraceCollector(const record::TraceLayout& layout)
		: columns_(record::traceColumns(layout)), values_(columns_.size())
	{}

	void add(const FrameRecord& f)
	{
		for (std::size_t i = 0; i < columns_.size(); ++i)
			if (columns_[i].kind == record::TraceColumn::Kind::Status)
				statuses_.emplace_back(toString(f.status));
			else
				values_[i].push_back(columns_[i].value(f));
	}

	/// {column name: numpy array}, in trace.csv's order: frame int64, status
	/// str, the others float64.
	py::dict arrays() const
	{
		py::dict out;
		const py::module_ numpy = py::module_::import("numpy");
		for (std::size_t i = 0; i < columns_.size(); ++i)
		{
			const auto& c = columns_[i];
			if (c.kind == record::TraceColumn::Kind::Status)
				out[c.name.c_str()] = numpy.attr("array")(py::cast(statuses_), "dtype"_a = "U");
			else if (c.kind == record::TraceColumn::Kind::Integer)
			{
				py::array_t<std::int64_t> a(static_cast<py::ssize_t>(values_[i].size()));
				for (std::size_t k = 0; k < values_[i].size(); ++k)
					a.mutable_data()[k] = static_cast<std::int64_t>(values_[i][k]);
				out[c.name.c_str()] = a;
			}
			else
				out[c.name.c_str()] =
					py::array_t<double>(static_cast<py::ssize_t>(values_[i].size()), values_[i].data());
		}
		return out;
	}

   private:
	std::vector<record::TraceColumn> columns_;
	std::vector<std::vector<double>> values_;
	std::vector<std::string> statuses_;
};

/// summary.json's document as text, for the Python layer's json.loads.
std::string summaryText(const RunSummary& s, const ExperimentConfig& c) { return experiment::summaryJson(s, c).dump(); }

/// The logger of the package's runs: warnings and errors on stderr.
mrpt::system::COutputLogger& logger()
{
	struct WarningsOnly : mrpt::system::COutputLogger
	{
		WarningsOnly() : COutputLogger("tfservo") { setMinLoggingLevel(mrpt::system::LVL_WARN); }
	};
	static WarningsOnly log;
	return log;
}

/// The run's figures, as tfservo-run draws them ([output] plots); a
/// missing gnuplot only costs them, with a Python warning.
void drawPlots(const ExperimentConfig& c, const std::string& out)
{
	if (out.empty() || !c.output.plots) return;
	try
	{
		experiment::plotRun(out);
	}
	catch (const experiment::PlotError& e)
	{
		PyErr_WarnEx(PyExc_RuntimeWarning, (std::string("tfservo: no figures: ") + e.what()).c_str(), 1);
	}
}

py::tuple runOne(const std::string& ini, const std::vector<std::string>& overrides, const std::string& out)
{
	// Ctrl-C from here on ends the run after its frame (its first, when it
	// came while the run was set up), with a complete summary, as
	// tfservo-run's SIGINT.
	experiment::SignalStop stop;
	takePendingInterrupt(stop);
	const ExperimentConfig config = loadConfig(ini, overrides, "tfservo.run");
	if (!out.empty()) experiment::checkOutputFolder(out, "out");
	TraceCollector trace(experiment::traceLayout(config));
	RunSummary s;
	bool interrupted = false;
	{
		const py::gil_scoped_release unlocked;
		std::optional<experiment::OutputLock> lock;
		if (!out.empty()) lock.emplace(out, "out");
		s = experiment::Experiment(config).run(
			out, &stop.flag(), logger(), [&](const viz::FrameView& v) { trace.add(v.frame); });
		interrupted = stop.requested();
	}
	drawPlots(config, out);
	py::tuple result = py::make_tuple(summaryText(s, config), trace.arrays(), config.effectiveIni());
	if (interrupted) raiseInterrupted(result);
	return result;
}

/// An experiment stepped from Python. After its end, finish() or a failure
/// (RunError, its summary.json written with status error) it steps no more
/// and its trace stays the frames recorded, as trace.csv has them.
class Session
{
   public:
	Session(const std::string& ini, const std::vector<std::string>& overrides, const std::string& out)
		: config_(loadConfig(ini, overrides, "tfservo.Session")),
		  out_(out),
		  trace_(experiment::traceLayout(config_)),
		  controller_K_(config_.camera.controllerIntrinsics())
	{
		if (!out_.empty())
		{
			experiment::checkOutputFolder(out_, "out");
			lock_.emplace(out_, "out");
		}
		session_ = std::make_unique<experiment::ExperimentSession>(config_, out_, &stop_, logger());
	}

	/// One frame, `perturb` (may be None) changing the measured pixels.
	bool step(py::object perturb)
	{
		refuseInsideStep("step");
		if (ended_) return false;
		if (!perturb.is_none())
		{
			if (config_.target.type == vision::TargetType::Line)
				throw py::value_error(
					"perturb: a line target has no pixels to perturb (a point or corners target does)");
			session_->setMeasurementFilter([&](vision::FeatureMeasurement& m) { perturbPixels(perturb, m); });
		}
		bool running = false;
		in_step_ = true;
		try
		{
			running = session_->step();
		}
		catch (const experiment::RunError&)
		{
			ended_ = failed_ = true;
			endStep();
			throw;
		}
		catch (...)
		{
			endStep();
			throw;
		}
		endStep();
		// A copy: a frame that perturb raised in leaves the session's own record half written.
		last_ = session_->lastFrame().frame;
		trace_.add(*last_);
		ended_ = !running;
		return running;
	}

	/// Ends the run at the next step with status interrupted: a stop rule of the caller's own.
	void stop() { stop_ = true; }

	py::tuple finish()
	{
		refuseInsideStep("finish");
		if (!finished_)
		{
			finished_ = ended_ = true;
			try
			{
				summary_ = session_->finish();
			}
			catch (const experiment::RunError&)
			{
				summary_ = session_->summary();
				lock_.reset();
				throw;
			}
			lock_.reset();
			if (summary_.status != RunStatus::Error) drawPlots(config_, out_);
		}
		return py::make_tuple(summaryText(summary_, config_), trace_.arrays(), config_.effectiveIni());
	}

	const FrameRecord& frame() const
	{
		if (!last_) throw py::value_error("no frame yet: call step() first");
		return *last_;
	}
	/// running, or how the run ended: error once it failed, the summary's after finish().
	std::string status() const
	{
		if (finished_) return toString(summary_.status);
		if (failed_) return toString(RunStatus::Error);
		return toString(frame().status);
	}
	py::dict trace() const { return trace_.arrays(); }
	std::string effectiveIni() const { return config_.effectiveIni(); }

   private:
	/// perturb runs inside step(): a step or finish from there would record
	/// into the frame under way, or into files already closed.
	void refuseInsideStep(const char* method) const
	{
		if (in_step_)
			throw experiment::RunError(
				std::string("Session.") + method + "() called from perturb, inside step(): call it once step() " +
				"has returned (stop() may be called from there)");
	}

	void endStep()
	{
		session_->setMeasurementFilter({});
		in_step_ = false;
	}

	/// The pixels the task reads (a point's centre, or the corners, n x 2)
	/// through `perturb`; the controller normalizes what it returns with the
	/// intrinsics it believes. None: the target lost in this frame.
	void perturbPixels(const py::object& perturb, vision::FeatureMeasurement& m) const
	{
		const bool corners = config_.target.type == vision::TargetType::Corners;
		Eigen::Matrix<double, Eigen::Dynamic, 2, 0, 4, 2> px(corners ? 4 : 1, 2);
		if (corners)
			for (int i = 0; i < 4; ++i) px.row(i) = m.corners_px[static_cast<std::size_t>(i)].transpose();
		else
			px.row(0) = m.s_px.transpose();
		const py::object returned = perturb(toArray(px, false));
		if (returned.is_none())
		{
			m.found = false;
			return;
		}
		const ArrayArg out = ArrayArg::matrix(returned, "perturb's result", px.rows(), 2);
		if (!out.view().allFinite()) throw py::value_error("perturb's result: expected finite pixels");
		// A pixel given back unchanged keeps its normalized value as it was.
		const auto read = [&](Eigen::Index row, Eigen::Vector2d& px_of, Eigen::Vector2d& normalized_of) {
			const Eigen::Vector2d given(out(row, 0), out(row, 1));
			if (given == px_of) return;
			px_of = given;
			normalized_of = controller_K_.normalized(given);
		};
		if (corners)
			for (std::size_t i = 0; i < 4; ++i) read(static_cast<Eigen::Index>(i), m.corners_px[i], m.corners[i]);
		else
			read(0, m.s_px, m.s);
	}

	ExperimentConfig config_;
	std::string out_;
	TraceCollector trace_;
	vision::Intrinsics controller_K_;
	std::atomic<bool> stop_{false};
	std::optional<experiment::OutputLock> lock_;
	std::unique_ptr<experiment::ExperimentSession> session_;
	RunSummary summary_;
	std::optional<FrameRecord> last_;  ///< the last frame complete
	bool in_step_ = false;	///< perturb is being called
	bool ended_ = false;  ///< the run's last frame is recorded, or it failed, or finish() was called
	bool failed_ = false;  ///< a step raised RunError
	bool finished_ = false;
};

py::array_t<double> featureArray(const FeatureVector& v) { return toArray(v); }
}  // namespace

void bindRuns(py::module_& m)
{
	m.def(
		"_run",
		[](const std::string& ini, const std::vector<std::string>& overrides, const std::string& out) {
			return runOne(ini, overrides, out);
		},
		py::arg("ini"), py::arg("overrides"), py::arg("out"));

	py::class_<Session>(m, "_Session")
		.def(
			py::init<const std::string&, const std::vector<std::string>&, const std::string&>(), py::arg("ini"),
			py::arg("overrides"), py::arg("out"))
		.def(
			"step", &Session::step, py::arg("perturb") = py::none(),
			"One frame, perturb(pixels) -> pixels or None changing what the controller reads; False once the "
			"run has ended.")
		.def("stop", &Session::stop, "Ends the run at the next step, with status interrupted.")
		.def("finish", &Session::finish)
		.def_property_readonly("trace", &Session::trace, "the frames so far, a numpy array per trace.csv column")
		.def_property_readonly("effective_ini", &Session::effectiveIni, "every key of the configuration")
		.def_property_readonly(
			"frame", [](const Session& s) { return s.frame().k; }, "the last frame's index, from 0")
		.def_property_readonly(
			"t", [](const Session& s) { return s.frame().t; }, "its time (s)")
		.def_property_readonly(
			"q", [](const Session& s) { return toArray(s.frame().q); }, "the joints (SI)")
		.def_property_readonly(
			"qdot", [](const Session& s) { return toArray(s.frame().qdot); }, "the rates commanded (SI)")
		.def_property_readonly(
			"features", [](const Session& s) { return featureArray(s.frame().s); },
			"the measured features (normalized; corners stacked)")
		.def_property_readonly(
			"desired", [](const Session& s) { return featureArray(s.frame().s_star); }, "the desired features")
		.def_property_readonly(
			"error", [](const Session& s) { return featureArray(s.frame().error); }, "s - s* (NaN when lost)")
		.def_property_readonly(
			"err_px", [](const Session& s) { return s.frame().err_px; }, "the stop test's image error (px)")
		.def_property_readonly(
			"h_s", [](const Session& s) { return s.frame().h_s; }, "the secondary cost")
		.def_property_readonly(
			"found", [](const Session& s) { return s.frame().found; }, "the target was measured")
		.def_property_readonly(
			"fMc", [](const Session& s) { return toArray(s.frame().fMc.matrix(), false); },
			"the base -> camera pose (4 x 4)")
		.def_property_readonly(
			"status", &Session::status,
			"running, or how the run ended (error once a step raised RunError; after finish(), the summary's)");
}

}  // namespace tfservo::python
