/// tfservo.Controller: the task-function controller alone, for 6 or 7
/// joints, its parameters the [controller] and [kalman] keys of an
/// experiment file; step() from numpy arrays.

#include <tfservo/config/ConfigText.h>
#include <tfservo/control/ControllerSchema.h>
#include <tfservo/control/TaskFunctionController.h>
#include <tfservo/experiment/KeyConditions.h>

#include <algorithm>
#include <memory>
#include <optional>

#include "arrays.h"
#include "bindings.h"

namespace tfservo::python
{
namespace
{
using control::Feature;
using control::Task;

/// The parameters of `overrides` ("controller.key=value", "kalman.key=value"),
/// the joint-space keys in the units of `joints`.
struct Settings
{
	control::ControllerOptions controller;
	control::KalmanParams kalman;
};

Settings loadSettings(const std::vector<std::string>& overrides, const JointUnits& joints)
{
	config::ConfigText text = config::ConfigText::fromText("[controller]\n[kalman]\n", "tfservo.Controller");
	for (const auto& o : overrides)
	{
		const std::string section = o.substr(0, o.find('.'));
		if (section != "controller" && section != "kalman")
			throw config::ConfigError(
				"tfservo.Controller", section, "", o, "a key of [controller] or [kalman] (controller.KEY=VALUE)");
		text.applyOverride(o);
	}
	Settings s{control::ControllerOptions(joints), {}};
	control::controllerSchema().load(s.controller, text, "controller");
	control::kalmanSchema().load(s.kalman, text, "kalman");
	// A setting where it has no effect, as in a file.
	experiment::ExperimentConfig c;
	c.robot.units = joints;
	c.controller = s.controller;
	c.kalman = s.kalman;
	std::vector<std::string> lines;
	for (const auto& w : experiment::inertKeyWarnings(c, text, overrides)) lines.push_back(w.text);
	warnOfKeys(lines);
	return s;
}

/// A step's report as Python reads it: a copy, its arrays made on demand.
struct Report
{
	int joints = 0;
	int rows = 0, rank = 0;
	control::TaskVector error;
	JointVectorX primary, e, q2, qdot, g_s, dg_dt;
	Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, kMaxJoints, kMaxJoints> projector;
	double h_s = 0, lambda = 0, sigma = 0, task_scale = 1, secondary_scale = 1, condition_number = 0,
		   singularity_scale = 1, rate_scale = 1;
	int saturated = 0, halted = 0;
	std::string status, failure;
};

template <int N>
Report reportOf(const control::StepReportTpl<N>& r)
{
	Report o;
	o.joints = N;
	o.rows = r.rows;
	o.rank = r.rank;
	o.error = r.error;
	o.primary = r.primary;
	o.e = r.e;
	o.q2 = r.q2;
	o.qdot = r.qdot;
	o.g_s = r.cost.g;
	o.dg_dt = r.cost.dg_dt;
	o.projector = r.P;
	o.h_s = r.cost.h;
	o.lambda = r.lambda;
	o.sigma = r.sigma;
	o.task_scale = r.task_scale;
	o.secondary_scale = r.secondary_scale;
	o.condition_number = r.condition_number;
	o.singularity_scale = r.singularity_scale;
	o.rate_scale = r.rate_scale;
	o.saturated = r.saturated;
	o.halted = r.halted;
	o.status = toString(r.status);
	o.failure = r.failure;
	return o;
}

/// The inputs of one step, checked against the joint count.
struct StepInputs
{
	py::handle features, desired, J, q, depth, desired_depth, kinds, planes, desired_planes, qdot, ddet_dq;
	double t = 0, det_J = 1;
};

std::string typeName(py::handle object) { return py::str(py::type::handle_of(object).attr("__name__")); }

/// The `count` items of a sequence argument (list, tuple, array), never a
/// str or bytes (sequences of letters); ValueError naming the argument and
/// `expected` otherwise.
std::vector<py::object> itemsOf(py::handle object, const char* name, Py_ssize_t count, const std::string& expected)
{
	const auto refuse = [&](const std::string& got) {
		throw py::value_error(std::string(name) + ": expected " + expected + ", got " + got);
	};
	if (py::isinstance<py::str>(object) || py::isinstance<py::bytes>(object) || !PySequence_Check(object.ptr()))
		refuse(typeName(object));
	const Py_ssize_t n = PySequence_Size(object.ptr());
	if (n < 0)
	{
		PyErr_Clear();	// a 0-d array: a sequence without a length
		refuse(typeName(object));
	}
	if (n != count) refuse(std::to_string(n) + " items");
	std::vector<py::object> items;
	for (Py_ssize_t i = 0; i < n; ++i)
	{
		items.push_back(py::reinterpret_steal<py::object>(PySequence_GetItem(object.ptr(), i)));
		if (!items.back()) throw py::error_already_set();
	}
	return items;
}

/// `prismatic` as a joint mask: `joints` booleans (True, False or numpy's).
std::uint8_t prismaticMask(py::handle prismatic, int joints)
{
	const std::string expected =
		"a sequence of " + std::to_string(joints) + " booleans (True where the joint is prismatic)";
	const auto items = itemsOf(prismatic, "prismatic", joints, expected);
	std::uint8_t mask = 0;
	for (std::size_t i = 0; i < items.size(); ++i)
	{
		py::detail::make_caster<bool> flag;
		if (!flag.load(items[i], false))
			throw py::value_error(
				"prismatic[" + std::to_string(i) + "]: expected a boolean, got " + typeName(items[i]) + " (" +
				expected + ")");
		if (static_cast<bool>(flag)) mask |= static_cast<std::uint8_t>(1u << i);
	}
	return mask;
}

/// `kinds`: a word per feature, point or line.
std::vector<std::string> kindsOf(py::handle kinds, Eigen::Index n)
{
	const auto items = itemsOf(kinds, "kinds", n, std::to_string(n) + " words (point or line, one per feature)");
	std::vector<std::string> words;
	for (std::size_t i = 0; i < items.size(); ++i)
	{
		const std::string word = py::isinstance<py::str>(items[i]) ? items[i].cast<std::string>() : std::string();
		if (word != "point" && word != "line")
			throw py::value_error(
				"kinds[" + std::to_string(i) + "]: expected point or line, got " +
				(py::isinstance<py::str>(items[i]) ? word : typeName(items[i])));
		words.push_back(word);
	}
	return words;
}

/// depth or desired_depth: one number for every feature (a Python or numpy
/// scalar, a 0-d array), or one each.
double depthOf(const py::handle object, const char* name, Eigen::Index i, Eigen::Index count)
{
	const py::array a = py::array::ensure(object);
	if (a && a.ndim() == 0) return ArrayArg::vector(a.attr("reshape")(1), name, 1)(0);
	return ArrayArg::vector(object, name, count)(i);
}

/// The depths a step is given that no feature takes: refused, never ignored
/// in silence (a NaN depth included). With depth_source = config the
/// controller assumes depth_m for every point and the plane Z = depth_m for
/// every line; with true, depth and desired_depth are the points', planes
/// and desired_planes the lines'.
void refuseUnusedDepths(const StepInputs& in, bool true_depths, bool points, bool lines)
{
	const struct
	{
		py::handle value;
		const char* name;
		bool used;
	} given[] = {
		{in.depth, "depth", true_depths && points},
		{in.desired_depth, "desired_depth", true_depths && points},
		{in.planes, "planes", true_depths && lines},
		{in.desired_planes, "desired_planes", true_depths && lines}};
	for (const auto& g : given)
		if (!g.used && !g.value.is_none())
			throw py::value_error(
				std::string(g.name) +
				(true_depths ? ": not used by these features (depth and desired_depth are a point's, planes and "
							   "desired_planes a line's)"
							 : ": not used with depth_source = config (the controller assumes depth_m for every point "
							   "and the plane Z = depth_m for every line): leave it out, or set depth_source = true "
							   "to give the scene's depths"));
}

/// The task of one step; `true_depths`: depth_source = true, the caller
/// gives each point's depth and each line's plane.
Task taskOf(const StepInputs& in, bool true_depths, double depth_m)
{
	const ArrayArg s = ArrayArg::pairs(in.features, "features", kAny);
	const Eigen::Index n = s.rows();
	if (n < 1 || n > control::kMaxFeatures)
		throw py::value_error(
			"features: expected 1 to " + std::to_string(control::kMaxFeatures) + " features (rows), got " +
			std::to_string(n));
	const ArrayArg s_star = ArrayArg::pairs(in.desired, "desired", n);
	const std::vector<std::string> kinds =
		in.kinds.is_none() ? std::vector<std::string>(static_cast<std::size_t>(n), "point") : kindsOf(in.kinds, n);
	const bool points = std::find(kinds.begin(), kinds.end(), "point") != kinds.end();
	const bool lines = std::find(kinds.begin(), kinds.end(), "line") != kinds.end();
	std::optional<ArrayArg> planes, planes_star;
	refuseUnusedDepths(in, true_depths, points, lines);
	if (true_depths)
	{
		if (points && in.depth.is_none())
			throw py::value_error(
				"depth: expected the points' depths Z with depth_source = true (one number, or one per feature)");
		if (lines && in.planes.is_none())
			throw py::value_error(
				"planes: expected shape (" + std::to_string(n) + ", 4) for a line with depth_source = true");
		if (lines)
		{
			planes.emplace(ArrayArg::matrix(in.planes, "planes", n, 4));
			planes_star.emplace(
				ArrayArg::matrix(in.desired_planes.is_none() ? in.planes : in.desired_planes, "desired_planes", n, 4));
		}
	}
	const Eigen::Vector4d assumed_plane(0, 0, 1, -depth_m);
	Task task;
	for (Eigen::Index i = 0; i < n; ++i)
	{
		const Eigen::Vector2d si(s(i, 0), s(i, 1)), si_star(s_star(i, 0), s_star(i, 1));
		if (kinds[static_cast<std::size_t>(i)] == "point")
		{
			const double Z = true_depths ? depthOf(in.depth, "depth", i, n) : depth_m;
			const double Z_star =
				!true_depths || in.desired_depth.is_none() ? Z : depthOf(in.desired_depth, "desired_depth", i, n);
			task.add(Feature::point(si, si_star, Z, Z_star));
		}
		else if (true_depths)
			task.add(
				Feature::line(si, si_star, planes->view().row(i).transpose(), planes_star->view().row(i).transpose()));
		else
			task.add(Feature::line(si, si_star, assumed_plane, assumed_plane));
	}
	return task;
}

class ControllerBase
{
   public:
	virtual ~ControllerBase() = default;
	virtual int joints() const = 0;
	virtual void reset(py::handle q0, double t0) = 0;
	virtual py::tuple step(const StepInputs& in) = 0;
	virtual std::string strategy() const = 0;
};

template <int N>
class ControllerOf final : public ControllerBase
{
   public:
	using Vector = JointVector<N>;

	ControllerOf(const Settings& s, py::handle q_min, py::handle q_max, py::handle dq_max, double period)
		: controller_(s.controller.forJoints<N>(), limitsOf(q_min, q_max), s.kalman, boundsOf(dq_max, period))
	{}

	int joints() const override { return N; }

	void reset(py::handle q0, double t0) override { controller_.reset(vectorOf(q0, "q0"), t0); }

	py::tuple step(const StepInputs& in) override
	{
		const auto& p = controller_.params();
		const Task task = taskOf(in, p.depth_source == control::DepthSource::True, p.depth_m);
		const ArrayArg J = ArrayArg::matrix(in.J, "J", 6, N);
		state_.J = J.view();
		state_.q = vectorOf(in.q, "q");
		state_.qdot = in.qdot.is_none() ? Vector::Zero().eval() : vectorOf(in.qdot, "qdot");
		state_.det_J = in.det_J;
		state_.ddet_dq = in.ddet_dq.is_none() ? Vector::Zero().eval() : vectorOf(in.ddet_dq, "ddet_dq");
		const auto& r = controller_.step(task, state_, in.t);
		return py::make_tuple(toArray(r.qdot), reportOf(r));
	}

	std::string strategy() const override { return control::strategyName(controller_.params()); }

   private:
	static Vector vectorOf(py::handle object, const char* name)
	{
		const ArrayArg a = ArrayArg::vector(object, name, N);
		return a.view();
	}
	static JointLimitsTpl<N> limitsOf(py::handle q_min, py::handle q_max)
	{
		JointLimitsTpl<N> l;
		l.q_min = vectorOf(q_min, "q_min");
		l.q_max = vectorOf(q_max, "q_max");
		return l;
	}
	static control::MotionBoundsTpl<N> boundsOf(py::handle dq_max, double period)
	{
		control::MotionBoundsTpl<N> b;
		if (!dq_max.is_none()) b.dq_max = vectorOf(dq_max, "dq_max");
		b.period_s = period;
		return b;
	}

	control::TaskFunctionControllerTpl<N> controller_;
	control::RobotStateTpl<N> state_;
};

std::unique_ptr<ControllerBase> makeController(
	int joints, py::handle q_min, py::handle q_max, const std::vector<std::string>& overrides, py::handle dq_max,
	double period, py::handle prismatic)
{
	if (joints != 6 && joints != 7) throw py::value_error("joints: expected 6 or 7, got " + std::to_string(joints));
	JointUnits units = control::defaultJointUnits(joints);
	if (!prismatic.is_none()) units.prismatic_mask = prismaticMask(prismatic, joints);
	const Settings s = loadSettings(overrides, units);
	// The controller's own checks (limits, bounds, ranges) are std::invalid_argument: ValueError.
	if (joints == 6) return std::make_unique<ControllerOf<6>>(s, q_min, q_max, dq_max, period);
	return std::make_unique<ControllerOf<7>>(s, q_min, q_max, dq_max, period);
}
}  // namespace

void bindController(py::module_& m)
{
	py::class_<Report>(m, "StepReport", R"doc(What one controller step computed (a copy; arrays are new numpy arrays).

status is "ok", "invalid_input" (an input is not finite or makes no sense) or
"numerical_failure"; only with "ok" is qdot the control law's, otherwise it is
zero and failure names the offending quantity.)doc")
		.def_readonly("status", &Report::status, "ok, invalid_input or numerical_failure")
		.def_readonly("failure", &Report::failure, "what was wrong, when status is not ok")
		.def_readonly("rows", &Report::rows, "feature rows of the task")
		.def_readonly("rank", &Report::rank, "rank of H = L J")
		.def_property_readonly(
			"error", [](const Report& r) { return toArray(r.error); }, "P - Pd (theta wrapped)")
		.def_property_readonly(
			"primary", [](const Report& r) { return toArray(r.primary); }, "W+ e1 = H+ (P - Pd), per joint")
		.def_property_readonly(
			"e", [](const Report& r) { return toArray(r.e); }, "the task function, eq. (5)")
		.def_property_readonly(
			"qdot", [](const Report& r) { return toArray(r.qdot); }, "the joint rates, eq. (6)")
		.def_property_readonly(
			"g_s", [](const Report& r) { return toArray(r.g_s); }, "the secondary cost's gradient")
		.def_property_readonly(
			"dg_dt", [](const Report& r) { return toArray(r.dg_dt); }, "d(g_s)/dt, the cost's explicit time derivative")
		.def_property_readonly(
			"q2", [](const Report& r) { return toArray(r.q2); }, "secondary = marey: Marey's term")
		.def_property_readonly(
			"projector", [](const Report& r) { return toArray(r.projector, false); },
			"P, the projector of the secondary terms (N x N)")
		.def_readonly("h_s", &Report::h_s, "the secondary cost")
		.def_readonly("gain", &Report::lambda, "the gain lambda of this step")
		.def_readonly("sigma", &Report::sigma, "the large projection operator's switch (0: classic)")
		.def_readonly("task_scale", &Report::task_scale, "limits = sns: the task's scale (1: whole)")
		.def_readonly("secondary_scale", &Report::secondary_scale, "limits = sns: the secondary motion's scale")
		.def_readonly("condition_number", &Report::condition_number, "limits = moveit_servo: J's condition number")
		.def_readonly("singularity_scale", &Report::singularity_scale, "limits = moveit_servo: its scale of qdot")
		.def_readonly("rate_scale", &Report::rate_scale, "the factor that brought qdot within dq_max (1: it was)")
		.def_readonly("saturated", &Report::saturated, "limits = sns: bit i, joint i at a bound")
		.def_readonly("halted", &Report::halted, "limits = moveit_servo: bit i, joint i halted")
		.def("__repr__", [](const Report& r) {
			return "<tfservo.StepReport status=" + r.status + " rank=" + std::to_string(r.rank) + ">";
		});

	py::class_<ControllerBase>(m, "_Controller")
		.def(
			py::init([](int joints, py::handle q_min, py::handle q_max, const std::vector<std::string>& overrides,
						py::handle dq_max, double period, py::handle prismatic) {
				return makeController(joints, q_min, q_max, overrides, dq_max, period, prismatic);
			}),
			py::arg("joints"), py::arg("q_min"), py::arg("q_max"), py::arg("overrides"), py::arg("dq_max"),
			py::arg("period"), py::arg("prismatic"))
		.def_property_readonly("joints", &ControllerBase::joints, "6 or 7")
		.def_property_readonly(
			"strategy", &ControllerBase::strategy, "the redundancy strategy in words (\"thresholds\", \"none + sns\")")
		.def(
			"reset", &ControllerBase::reset, py::arg("q0"), py::arg("t0") = 0.0,
			"Start of a run at q0 (N values) and time t0: the velocity specification's origin, a fresh "
			"target-motion filter.")
		.def(
			"step",
			[](ControllerBase& c, py::handle features, py::handle desired, py::handle J, py::handle q, py::handle depth,
			   py::handle desired_depth, py::handle kinds, py::handle planes, py::handle desired_planes,
			   py::handle qdot, double t, double det_J, py::handle ddet_dq) {
				StepInputs in{features, desired,		J,	  q,	   depth, desired_depth, kinds,
							  planes,	desired_planes, qdot, ddet_dq, t,	  det_J};
				return c.step(in);
			},
			py::arg("features"), py::arg("desired"), py::arg("J"), py::arg("q"), py::arg("depth") = py::none(),
			py::arg("desired_depth") = py::none(), py::arg("kinds") = py::none(), py::arg("planes") = py::none(),
			py::arg("desired_planes") = py::none(), py::arg("qdot") = py::none(), py::arg("t") = 0.0,
			py::arg("det_J") = 1.0, py::arg("ddet_dq") = py::none(),
			"One control step at time t: (qdot, StepReport). See help(tfservo.Controller) for the arguments.");
}

}  // namespace tfservo::python
