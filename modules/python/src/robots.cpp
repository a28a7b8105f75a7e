/// tfservo.Robot: the [robot] of an experiment file (the Afma6 gantry, a
/// URDF arm), its kinematics at any q and its limits.

#include <tfservo/robot/Robot.h>

#include <memory>

#include "arrays.h"
#include "bindings.h"

namespace tfservo::python
{
namespace
{
struct Kinematics
{
	Eigen::Isometry3d fMc;
	robot::ArmJacobian J;
	double det_J, singularity;
	JointVectorX gradient;
};

class PyRobot
{
   public:
	explicit PyRobot(const experiment::ExperimentConfig& config)
		: options_(config.robot), robot_(robot::makeRobot(options_))
	{}

	int joints() const { return options_.joints(); }
	const robot::RobotOptions& options() const { return options_; }

	Kinematics kinematics(py::handle q, const std::string& measure_word)
	{
		const ArrayArg a = ArrayArg::vector(q, "q", joints());
		const JointVectorX qx = a.view();
		if (!qx.allFinite()) throw py::value_error("q: expected finite numbers");
		const auto measure = measureOf(measure_word);
		if (measure == SingularityMeasure::Det && joints() != 6)
			throw py::value_error(
				"measure: det needs 6 joints (J square); use manipulability for " + std::to_string(joints()));
		const robot::RobotKinematics k = robot_->kinematicsAt(qx, measure, true);
		return {k.fMc, k.J, k.det_J, k.singularity, k.dsingularity_dq};
	}

	SingularityMeasure defaultMeasure() const
	{
		return joints() == 6 ? SingularityMeasure::Det : SingularityMeasure::Manipulability;
	}

   private:
	SingularityMeasure measureOf(const std::string& word) const
	{
		if (word.empty()) return defaultMeasure();
		if (const auto m = fromString<SingularityMeasure>(word)) return *m;
		throw py::value_error("measure: expected det or manipulability, got " + word);
	}

	robot::RobotOptions options_;
	std::unique_ptr<robot::Robot> robot_;
};

std::vector<bool> prismaticOf(const robot::RobotOptions& o)
{
	std::vector<bool> p;
	for (int i = 0; i < o.joints(); ++i) p.push_back(o.units.isPrismatic(i));
	return p;
}
}  // namespace

void bindRobots(py::module_& m)
{
	py::class_<Kinematics>(m, "Kinematics", "A robot's kinematics at one joint position (SI: m, rad).")
		.def_property_readonly(
			"fMc", [](const Kinematics& k) { return toArray(k.fMc.matrix(), false); },
			"the base -> camera pose, 4 x 4 homogeneous")
		.def_property_readonly(
			"J", [](const Kinematics& k) { return toArray(k.J, false); },
			"the camera Jacobian, 6 x N: the camera twist (v, omega) in the camera frame per joint rate")
		.def_readonly("det_J", &Kinematics::det_J, "det J (6 joints; NaN otherwise)")
		.def_readonly("singularity", &Kinematics::singularity, "the singularity measure asked for")
		.def_property_readonly(
			"gradient", [](const Kinematics& k) { return toArray(k.gradient); },
			"the measure's gradient d(measure)/dq, per joint");

	py::class_<PyRobot>(m, "_Robot")
		.def(py::init([](const std::string& ini, const std::vector<std::string>& overrides) {
			return std::make_unique<PyRobot>(loadConfig(ini, overrides, "tfservo.Robot"));
		}))
		.def_property_readonly("joints", &PyRobot::joints)
		.def_property_readonly("q_min", [](const PyRobot& r) { return toArray(r.options().limits.q_min); })
		.def_property_readonly("q_max", [](const PyRobot& r) { return toArray(r.options().limits.q_max); })
		.def_property_readonly("dq_max", [](const PyRobot& r) { return toArray(r.options().dq_max); })
		.def_property_readonly("q_init", [](const PyRobot& r) { return toArray(r.options().q_init); })
		.def_property_readonly("prismatic", [](const PyRobot& r) { return prismaticOf(r.options()); })
		.def_property_readonly("model", [](const PyRobot& r) { return std::string(toString(r.options().model)); })
		.def_property_readonly(
			"default_measure", [](const PyRobot& r) { return std::string(toString(r.defaultMeasure())); })
		.def("kinematics", &PyRobot::kinematics, py::arg("q"), py::arg("measure") = "");
}

}  // namespace tfservo::python
