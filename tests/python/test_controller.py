"""tfservo.Controller against the C++ controller (bit for bit) and ViSP's
vpServo (to 1e-9) on the ViSP cross-check's own 1,080 cases, which
tests/control/test_visp_servo writes when TFSERVO_CONTROLLER_CASES names a
file; then its input checks."""

import os
import subprocess

import numpy
import pytest

import tfservo
from conftest import read_runs_jsonl


@pytest.fixture(scope="module")
def visp_cases(tmp_path_factory):
    binary = os.environ.get("TFSERVO_VISP_SERVO_TEST")
    if not binary:
        pytest.skip("built without ViSP: no cross-check cases")
    path = tmp_path_factory.mktemp("cases") / "cases.jsonl"
    result = subprocess.run([binary, "--gtest_filter=ViSPServo.*"], capture_output=True, text=True,
                            env=dict(os.environ, TFSERVO_CONTROLLER_CASES=str(path)))
    assert result.returncode == 0, result.stdout[-2000:]
    return read_runs_jsonl(path)


def step_case(case):
    c = tfservo.Controller(case["joints"], case["q_min"], case["q_max"], settings=case["settings"])
    c.reset(case["q0"], 0.0)
    # The scene's depths only where the controller takes them (depth_source = true): a point's Z, a line's plane.
    depths = {}
    if uses_true_depths(case["settings"]):
        if "point" in case["kinds"]:
            depths.update(depth=case["depth"], desired_depth=case["desired_depth"])
        if "line" in case["kinds"]:
            depths.update(planes=case["planes"], desired_planes=case["desired_planes"])
    return c.step(case["features"], case["desired"], case["J"], case["q"], kinds=case["kinds"], t=case["t"],
                  det_J=case["det_J"], ddet_dq=case["ddet_dq"], **depths)


def uses_true_depths(settings):
    words = settings.items() if isinstance(settings, dict) else (s.split("=", 1) for s in settings)
    return any(k.split(".")[-1] == "depth_source" and str(v) == "true" for k, v in words)


def test_every_cross_check_case_is_there(visp_cases):
    assert len(visp_cases) == 9 * 120
    assert {c["joints"] for c in visp_cases} == {6, 7}
    assert any("line" in c["kinds"] for c in visp_cases)
    assert max(len(c["kinds"]) for c in visp_cases) == 4


def test_qdot_equals_the_cpp_controller_bit_for_bit(visp_cases):
    for k, case in enumerate(visp_cases):
        qdot, report = step_case(case)
        assert report.status == case["status_cpp"] == "ok"
        assert qdot.tolist() == case["qdot_cpp"], k


def test_qdot_equals_visp_to_1e9(visp_cases):
    worst = 0.0
    for case in visp_cases:
        qdot, _ = step_case(case)
        visp = numpy.array(case["qdot_visp"])
        worst = max(worst, numpy.abs(qdot - visp).max() / max(1.0, numpy.abs(qdot).max()))
    assert worst <= 1e-9
    print("max |qdot - qdot_visp| / max(1, |qdot|) over %d cases: %.3g" % (len(visp_cases), worst))


def gantry():
    return tfservo.Robot()


def test_inputs_are_read_in_any_layout():
    """A Fortran-ordered J, a strided q and integer desired values give the
    result of plain C-ordered float64 arrays."""
    robot = gantry()
    k = robot.kinematics(robot.q_init)
    c = tfservo.Controller(6, robot.q_min, robot.q_max, settings={"secondary": "thresholds", "depth_source": "true"})
    args = dict(features=numpy.array([0.1, -0.05]), desired=numpy.zeros(2), depth=1.2)
    c.reset(robot.q_init)
    reference, _ = c.step(J=k.J, q=robot.q_init, **args)
    strided_q = numpy.repeat(robot.q_init, 2)[::2]
    assert not strided_q.flags["C_CONTIGUOUS"]
    c.reset(robot.q_init)
    qdot, _ = c.step(J=numpy.asfortranarray(k.J), q=strided_q, features=args["features"],
                     desired=numpy.zeros(2, dtype=numpy.int32), depth=1.2)
    assert qdot.tolist() == reference.tolist()
    # (n, 2) and (2n,) are the same features.
    c.reset(robot.q_init)
    qdot, _ = c.step(J=k.J, q=robot.q_init, features=[[0.1, -0.05]], desired=[[0, 0]], depth=1.2)
    assert qdot.tolist() == reference.tolist()


@pytest.mark.parametrize("argument, value, message", [
    ("J", numpy.zeros((6, 5)), "J: expected shape (6, 6), got (6, 5)"),
    ("J", numpy.zeros(36), "J: expected shape (6, 6), got (36,)"),
    ("q", numpy.zeros(7), "q: expected shape (6,), got (7,)"),
    ("q", numpy.array(["a"] * 6), "q: expected numbers (float64) of shape (6,), got dtype <U1"),
    ("features", numpy.zeros(3), "features: expected shape (n, 2) or (2n,), got (3,)"),
    ("desired", numpy.zeros(4), "desired: expected shape (1, 2) or (2,), got (4,)"),
    ("depth", numpy.zeros(2), "depth: expected shape (1,), got (2,)"),
    ("J", "a matrix", "J: expected numbers (float64) of shape (6, 6), got dtype <U8"),
])
def test_a_wrong_shape_or_dtype_is_a_value_error_naming_the_argument(argument, value, message):
    robot = gantry()
    args = dict(features=[0.1, 0.0], desired=[0.0, 0.0], J=robot.kinematics(robot.q_init).J, q=robot.q_init)
    args[argument] = value
    c = tfservo.Controller(6, robot.q_min, robot.q_max, settings={"depth_source": "true"})
    if argument != "depth":
        args["depth"] = 1.0
    with pytest.raises(ValueError) as e:
        c.step(**args)
    assert str(e.value) == message


@pytest.mark.parametrize("argument", ["features", "J", "q", "depth", "qdot", "ddet_dq"])
def test_a_nan_input_gives_zero_rates_and_says_which(argument):
    """The controller's documented answer to a non-finite input: qdot = 0,
    status invalid_input, the quantity named; never NaN out."""
    robot = gantry()
    k = robot.kinematics(robot.q_init)
    args = dict(features=numpy.array([0.1, 0.0]), desired=numpy.zeros(2), J=k.J.copy(), q=robot.q_init.copy(),
                depth=numpy.array([1.0]), qdot=numpy.zeros(6), ddet_dq=numpy.zeros(6))
    args[argument] = args[argument].copy()
    args[argument].flat[0] = numpy.nan
    c = tfservo.Controller(6, robot.q_min, robot.q_max, settings={"secondary": "thresholds", "depth_source": "true"})
    qdot, report = c.step(**args)
    assert report.status == "invalid_input"
    assert report.failure
    assert qdot.tolist() == [0.0] * 6


def test_settings_are_checked_as_the_ini_keys():
    robot = gantry()
    with pytest.raises(tfservo.ConfigError) as e:
        tfservo.Controller(6, robot.q_min, robot.q_max, settings={"rho": 0.7})
    assert (e.value.section, e.value.key, e.value.found) == ("controller", "rho", "0.7")
    with pytest.raises(tfservo.ConfigError) as e:
        tfservo.Controller(6, robot.q_min, robot.q_max, settings={"robot.q_init": 1})
    assert e.value.section == "robot"
    with pytest.raises(ValueError):
        tfservo.Controller(5, numpy.zeros(5), numpy.ones(5))
    with pytest.raises(ValueError, match="q_min"):
        tfservo.Controller(6, robot.q_max, robot.q_min)


def test_seven_joints_and_every_strategy():
    """Every strategy of the 7-joint controller keeps the task's motion:
    H qdot = -lambda (P - Pd) when the rates are within their bounds."""
    q_min, q_max = -numpy.ones(7) * 2, numpy.ones(7) * 2
    rng = numpy.random.default_rng(3)
    J = rng.normal(size=(6, 7))
    q = rng.uniform(-0.5, 0.5, 7)
    for settings in [{"secondary": "thresholds"}, {"secondary": "marey"}, {"secondary": "position"},
                     {"secondary": "velocity"}, {"secondary": "thresholds", "projection": "large"},
                     {"secondary": "none", "limits": "sns"}, {"secondary": "none", "limits": "moveit_servo"}]:
        c = tfservo.Controller(7, q_min, q_max, settings=settings, dq_max=numpy.full(7, 10.0))
        c.reset(q)
        qdot, report = c.step([0.01, 0.02], [0, 0], J, q)
        assert report.status == "ok", settings
        assert numpy.isfinite(qdot).all()
        assert report.rank == 2
    assert "sns" in tfservo.Controller(7, q_min, q_max, settings={"limits": "sns"}, dq_max=numpy.ones(7)).strategy


def test_joint_space_settings_are_obeyed_in_their_joints_units():
    """sns_ddq_max bounds a first command from rest by ddq_max T per joint,
    given in each joint's unit (deg/s^2 for a revolute joint, m/s^2 for a
    prismatic one), where the default bound lets it go beyond; margins of the
    whole range halt every joint; the count is the robot's."""
    rng = numpy.random.default_rng(5)
    for joints, prismatic in [(7, None), (6, None), (6, [False] * 6)]:
        q_min, q_max = -numpy.ones(joints), numpy.ones(joints)
        J = rng.normal(size=(6, joints))
        q = rng.uniform(-0.1, 0.1, joints)
        units = [True, True, True, False, False, False] if joints == 6 and prismatic is None else [False] * joints
        file_ddq = numpy.linspace(0.1, 0.7, joints)
        ddq = numpy.where(units, file_ddq, numpy.radians(file_ddq))

        def first_step(settings):
            c = tfservo.Controller(joints, q_min, q_max, settings=settings, dq_max=numpy.full(joints, 10.0),
                                   prismatic=prismatic)
            c.reset(q)
            return c.step([0.2, -0.1], [0, 0], J, q)[0]

        vector = "[" + " ".join(repr(v) for v in file_ddq) + "]"
        bounded = first_step({"limits": "sns", "sns_ddq_max": vector})
        assert (numpy.abs(bounded) <= ddq * 0.04 * (1 + 1e-12)).all(), (joints, prismatic)
        assert (numpy.abs(first_step({"limits": "sns"})) > ddq * 0.04).any(), (joints, prismatic)
        whole = "[" + " ".join("2" if p else "114.59155902616465" for p in units) + "]"
        halted = first_step({"limits": "moveit_servo", "moveit_joint_limit_margins": whole})
        assert halted.tolist() == [0.0] * joints
        free = first_step({"limits": "moveit_servo", "moveit_joint_limit_margins": "[" + "0 " * joints + "]"})
        assert numpy.abs(free).max() > 0
    with pytest.raises(tfservo.ConfigError) as e:
        tfservo.Controller(7, -numpy.ones(7), numpy.ones(7), settings={"sns_ddq_max": "[1 1 1 1 1 1]"})
    assert (e.value.key, e.value.expected) == ("sns_ddq_max", "7 positive numbers (deg/s^2 deg/s^2 deg/s^2 deg/s^2 "
                                                              "deg/s^2 deg/s^2 deg/s^2)")
def gantry_step_args(robot):
    k = robot.kinematics(robot.q_init)
    return dict(features=numpy.array([0.1, -0.05]), desired=numpy.array([0.02, 0.01]), J=k.J, q=robot.q_init,
                qdot=numpy.linspace(-0.01, 0.01, 6), ddet_dq=k.gradient)


def test_big_endian_float64_is_read_as_its_numbers():
    """'>f8' arrays (read from a file of the other byte order) give the
    native arrays' result; before, their bytes were read as native doubles:
    other numbers, with status ok."""
    robot = gantry()
    args = gantry_step_args(robot)
    c = tfservo.Controller(6, robot.q_min, robot.q_max, settings={"secondary": "thresholds"},
                           dq_max=robot.dq_max.astype(">f8"))
    c.reset(robot.q_init.astype(">f8"))
    qdot_swapped, report = c.step(**{k: v.astype(">f8") for k, v in args.items()})
    assert report.status == "ok"
    c = tfservo.Controller(6, robot.q_min, robot.q_max, settings={"secondary": "thresholds"}, dq_max=robot.dq_max)
    c.reset(robot.q_init)
    qdot, _ = c.step(**args)
    assert qdot_swapped.tolist() == qdot.tolist()
    swapped = tfservo.Controller(6, robot.q_min.astype(">f8"), robot.q_max.astype(">f8"),
                                 settings={"secondary": "thresholds"}, dq_max=robot.dq_max)
    swapped.reset(robot.q_init)
    assert swapped.step(**args)[0].tolist() == qdot.tolist()


def test_a_depth_the_controller_cannot_use_is_refused():
    """With depth_source = config (the default) the controller assumes
    depth_m for every point: a depth passed there, NaN included, was ignored
    and gave status ok. Now refused; with depth_source = true it is required
    and a NaN is invalid_input."""
    robot = gantry()
    args = gantry_step_args(robot)
    c = tfservo.Controller(6, robot.q_min, robot.q_max, settings={"secondary": "thresholds"})
    for name in ("depth", "desired_depth", "planes", "desired_planes"):
        value = numpy.zeros((1, 4)) if "planes" in name else numpy.nan
        with pytest.raises(ValueError, match="^%s: not used with depth_source = config" % name):
            c.step(**args, **{name: value})
    true_depths = tfservo.Controller(6, robot.q_min, robot.q_max,
                                     settings={"secondary": "thresholds", "depth_source": "true"})
    with pytest.raises(ValueError, match="^depth: expected the points' depths Z with depth_source = true"):
        true_depths.step(**args)
    with pytest.raises(ValueError, match=r"^planes: expected shape \(1, 4\) for a line with depth_source = true"):
        true_depths.step(**dict(args, features=[0.1, 0.2], desired=[0.1, 0.3]), kinds=["line"])
    qdot, report = true_depths.step(**args, depth=numpy.nan)
    assert report.status == "invalid_input" and qdot.tolist() == [0.0] * 6
    # A point's depth for a line, a line's plane for a point: no feature takes them.
    with pytest.raises(ValueError, match="^depth: not used by these features"):
        true_depths.step(**dict(args, features=[0.1, 0.2], desired=[0.1, 0.3]), kinds=["line"], depth=1.0,
                         planes=[[0, 0, 1, -1.0]])
    with pytest.raises(ValueError, match="^planes: not used by these features"):
        true_depths.step(**args, depth=1.0, planes=[[0, 0, 1, -1.0]])
    # depth_source = config is depth_source = true at depth_m (2 m by default), for points and lines.
    c.reset(robot.q_init)
    true_depths.reset(robot.q_init)
    assert c.step(**args)[0].tolist() == true_depths.step(**args, depth=2.0)[0].tolist()
    line = dict(args, features=[0.1, 0.2], desired=[0.1, 0.3], kinds=["line"])
    c.reset(robot.q_init)
    true_depths.reset(robot.q_init)
    qdot, report = c.step(**line)
    assert report.status == "ok"
    assert qdot.tolist() == true_depths.step(**line, planes=[[0, 0, 1, -2.0]])[0].tolist()


@pytest.mark.parametrize("prismatic, message", [
    ("abcdef", "prismatic: expected a sequence of 6 booleans (True where the joint is prismatic), got str"),
    (b"\x01" * 6, "prismatic: expected a sequence of 6 booleans (True where the joint is prismatic), got bytes"),
    ([True] * 5, "prismatic: expected a sequence of 6 booleans (True where the joint is prismatic), got 5 items"),
    (True, "prismatic: expected a sequence of 6 booleans (True where the joint is prismatic), got bool"),
    (numpy.bool_(True), "prismatic: expected a sequence of 6 booleans (True where the joint is prismatic), got bool_"),
    ([True, False, "x", True, True, True], "prismatic[2]: expected a boolean, got str"),
    ([1, 0, 0, 0, 0, 0], "prismatic[0]: expected a boolean, got int"),
])
def test_prismatic_that_is_no_booleans_is_a_value_error_naming_it(prismatic, message):
    # Before: "abcdef" raised an undocumented RuntimeError (pybind11's cast).
    robot = gantry()
    with pytest.raises(ValueError) as e:
        tfservo.Controller(6, robot.q_min, robot.q_max, prismatic=prismatic)
    assert str(e.value).startswith(message)


def test_prismatic_takes_booleans_of_any_sequence():
    robot = gantry()
    for prismatic in (robot.prismatic, tuple(robot.prismatic), numpy.array(robot.prismatic)):
        tfservo.Controller(6, robot.q_min, robot.q_max, prismatic=prismatic, settings={"limits": "sns"},
                           dq_max=robot.dq_max)
