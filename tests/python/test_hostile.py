"""Hostile arguments for every entry point that takes arrays or files,
generated from a fixed seed: dtypes (big-endian included), layouts
(strides, offsets, broadcasts), shapes, NaN and extremes, and objects that
are no arrays. Each call ends one of two ways: a ValueError, TypeError or
tfservo error (ConfigError, RunError) that names the argument, or the
result of the same numbers given as native float64 in C order, bit for bit;
never a crash (the cases run in this process), never other numbers with
status ok."""

import itertools
import json
import math
import traceback
import warnings

import numpy
import pytest

import tfservo

SEED = 38
ERRORS = (ValueError, TypeError, tfservo.ConfigError, tfservo.RunError)


class NoArray:
    """An object numpy cannot read numbers from."""

    def __array__(self, *args, **kwargs):
        raise RuntimeError("no array here")


def numbers_of(value):
    """The float64 numbers (C order, native) a value stands for, or None
    when it holds none that may be taken: no numeric dtype, ragged, not an
    array."""
    if isinstance(value, (str, bytes, dict, set, NoArray)) or value is None:
        return None
    try:
        array = numpy.asarray(value)
    except Exception:
        return None
    if array.dtype.kind not in "iuf":
        return None
    return numpy.array(array, dtype=numpy.float64, order="C")


def unaligned(a):
    """a's numbers in a buffer one byte off a double's alignment."""
    raw = bytearray(a.nbytes + 1)
    view = numpy.frombuffer(raw, dtype=a.dtype, offset=1, count=a.size).reshape(a.shape)
    view[...] = a
    return view


def odd_strides(a):
    """a as a field of a packed record of 9 bytes: strides no double divides."""
    records = numpy.zeros(a.shape, dtype=[("x", "<f8"), ("pad", "u1")])
    records["x"] = a
    return records["x"]


def forms(a, rng):
    """(label, value) hostile forms of the valid float64 array `a`."""
    out = [("native", a.copy())]
    for dtype in (">f8", "<f8", ">f4", "<f4", "<f2", ">f2", "<i8", ">i8", ">i4", "<u2", "i1", "g"):
        out.append((dtype, a.astype(dtype)))
    for dtype in ("c16", "?", "O", "U8", "M8[s]", "m8[s]", "S4"):
        try:
            out.append((dtype, a.astype(dtype)))
        except (TypeError, ValueError):
            pass
    out.append(("fortran", numpy.asfortranarray(a)))
    out.append(("every other", numpy.repeat(a, 2, axis=-1)[..., ::2]))
    out.append(("reversed twice", a[::-1].copy()[::-1] if a.ndim else a.copy()))
    out.append(("negative strides", a[::-1] if a.ndim else a.copy()))
    out.append(("broadcast", numpy.broadcast_to(a.ravel()[:1], a.shape) if a.size else a))
    out.append(("unaligned", unaligned(a)))
    out.append(("odd strides", odd_strides(a)))
    read_only = a.copy()
    read_only.flags.writeable = False
    out.append(("read-only", read_only))
    out.append(("list", a.tolist()))
    out.append(("tuple", tuple(a.tolist()) if a.ndim else a.tolist()))
    out.append(("memoryview", memoryview(a.copy())))
    if a.size:
        for special in (math.nan, math.inf, -math.inf, 1e308, -1e308, 5e-324, -0.0, 1e150):
            v = a.copy()
            v.flat[int(rng.integers(a.size))] = special
            out.append(("value %r" % special, v))
        out.append(("all nan", numpy.full(a.shape, math.nan)))
    # Shapes around the right one.
    if a.ndim:
        out.append(("one short", a[..., :-1]))
        out.append(("one more", numpy.concatenate([a, a[..., :1]], axis=-1)))
        out.append(("empty", a[..., :0]))
    out.append(("flat", a.ravel()))
    out.append(("column", a.reshape(-1, 1)))
    out.append(("row", a.reshape(1, -1)))
    out.append(("3-d", a[None, ...]))
    out.append(("0-d", numpy.float64(1.5)))
    out.append(("transposed", a.T))
    out.append(("ragged", [a.ravel().tolist(), [1.0]]))
    # Objects that are no arrays.
    for label, value in (("None", None), ("str", "1 2 3"), ("bytes", b"\x00" * 8), ("dict", {"q": 1}),
                         ("set", {1.0}), ("NoArray", NoArray()), ("int", 3), ("huge int", 10 ** 400),
                         ("generator", (x for x in a.ravel()))):
        out.append((label, value))
    return out


def outcome(call):
    """('error', type, message) or ('ok', the result)."""
    try:
        return ("ok", call())
    except ERRORS as e:
        return ("error", type(e).__name__, str(e))


def check(argument, label, got, reference, failures):
    """The contract of one call: `got` its outcome, `reference` the outcome
    of the same numbers as native float64 in C order (None: the form holds
    no numbers, and must be refused naming the argument)."""
    where = "%s = %s" % (argument, label)
    if reference is None:
        if got[0] != "error":
            failures.append("%s: accepted a form that holds no numbers" % where)
        elif argument not in got[2]:
            failures.append("%s: %s does not name the argument: %s" % (where, got[1], got[2]))
    elif got != reference:
        failures.append("%s: %r, the native numbers give %r" % (where, got[1:], reference[1:]))


def assert_contract(argument, a, call, rng, failures, optional=False):
    """Every form of `a` through `call(value)`, against the same numbers as
    native float64 (results compared with ==); `optional`: None is a value
    of its own there (the argument left out)."""
    native = outcome(lambda: call(a))
    assert native[0] == "ok", (argument, native)  # else every form would be refused alike, and prove nothing
    for label, value in forms(a, rng):
        if optional and value is None:
            continue
        numbers = numbers_of(value)
        got = outcome(lambda: call(value))
        reference = None if numbers is None else outcome(lambda: call(numbers))
        check(argument, label, got, reference, failures)


def report(failures):
    return "\n".join(failures[:40]) + "\n(%d in all)" % len(failures)


def step_result(c, args):
    """A controller step's comparable result, checking its own contract:
    status ok only with finite rates, zero rates otherwise."""
    qdot, report = c.step(**args)
    assert report.status != "ok" or numpy.isfinite(qdot).all(), "status ok with rates %s" % qdot
    assert report.status == "ok" or not qdot.any(), "status %s with rates %s" % (report.status, qdot)
    return (report.status, report.failure, qdot.view(numpy.int64).tolist())


def gantry_problem():
    robot = tfservo.Robot()
    k = robot.kinematics(robot.q_init)
    return robot, dict(features=numpy.array([[0.1, -0.05]]), desired=numpy.array([[0.02, 0.01]]), J=k.J,
                       q=robot.q_init, qdot=numpy.linspace(-0.01, 0.01, 6), ddet_dq=k.gradient, depth=1.2,
                       desired_depth=1.1)


def test_controller_step_takes_numbers_or_names_the_argument():
    robot, args = gantry_problem()
    rng = numpy.random.default_rng(SEED)
    failures = []
    for settings in ({"secondary": "thresholds", "depth_source": "true"},
                     {"secondary": "none", "limits": "sns", "depth_source": "true"}):
        c = tfservo.Controller(6, robot.q_min, robot.q_max, settings=settings, dq_max=robot.dq_max)

        def step(given, **changed):
            c.reset(robot.q_init)
            return step_result(c, dict(given, **changed))

        for argument in ("features", "desired", "J", "q", "qdot", "ddet_dq"):
            assert_contract(argument, numpy.asarray(args[argument], dtype=float),
                            lambda v: step(args, **{argument: v}), rng, failures,
                            optional=argument in ("qdot", "ddet_dq"))
        for argument in ("depth", "desired_depth"):
            assert_contract(argument, numpy.array([args[argument]]), lambda v: step(args, **{argument: v}), rng,
                            failures, optional=argument == "desired_depth")
        for argument in ("t", "det_J"):
            for value in (math.nan, math.inf, -1e308, 0.0, 1e-300, "1", None, [1.0], numpy.float32(0.5)):
                got = outcome(lambda: step(args, **{argument: value}))
                if got[0] == "error" and argument not in got[2]:
                    failures.append("%s = %r: %s does not name it" % (argument, value, got))
        # A line's planes (depth_source = true), and kinds of every sort.
        line = dict(args, features=numpy.array([0.1, 0.3]), desired=numpy.array([0.12, 0.35]), kinds=["line"],
                    planes=numpy.array([[0.0, 0.1, 1.0, -1.2]]))
        del line["depth"], line["desired_depth"]
        for argument in ("planes", "desired_planes"):
            assert_contract(argument, line["planes"], lambda v: step(line, **{argument: v}), rng, failures,
                            optional=argument == "desired_planes")
        for kinds in ("line", b"line", ["curve"], [1], ["line", "line"], [], ("line",), numpy.array(["line"]),
                      [None], 7, NoArray()):
            got = outcome(lambda: step(line, kinds=kinds))
            if got[0] == "error" and "kinds" not in got[2]:
                failures.append("kinds = %r: %s does not name it" % (kinds, got))
    assert not failures, report(failures)


def test_controller_construction_takes_numbers_or_names_the_argument():
    robot, args = gantry_problem()
    rng = numpy.random.default_rng(SEED + 1)
    failures = []
    given = dict(q_min=robot.q_min, q_max=robot.q_max, dq_max=robot.dq_max)
    plain = {k: v for k, v in args.items() if "depth" not in k}

    def build_and_step(**changed):
        kwargs = dict(given, **changed)
        c = tfservo.Controller(6, kwargs["q_min"], kwargs["q_max"], dq_max=kwargs["dq_max"],
                               settings={"secondary": "thresholds", "limits": "sns"})
        c.reset(robot.q_init)
        return step_result(c, plain)

    for argument in given:
        assert_contract(argument, numpy.asarray(given[argument], dtype=float),
                        lambda v: build_and_step(**{argument: v}), rng, failures, optional=argument == "dq_max")

    def reset(q0):
        tfservo.Controller(6, robot.q_min, robot.q_max).reset(q0)
        return True

    assert_contract("q0", robot.q_init, reset, rng, failures)
    for prismatic in ("abcdef", [1] * 6, [True] * 7, numpy.zeros(6), numpy.zeros((2, 3), dtype=bool), 6, NoArray(),
                      [None] * 6, {True: 1}, numpy.bool_(True)):
        got = outcome(lambda: tfservo.Controller(6, robot.q_min, robot.q_max, prismatic=prismatic))
        if got[0] != "error" or "prismatic" not in got[2]:
            failures.append("prismatic = %r: %s" % (prismatic, got))
    for period in (math.nan, -1.0, 0.0, math.inf, "0.04"):
        got = outcome(lambda: tfservo.Controller(6, robot.q_min, robot.q_max, period=period))
        if got[0] != "error" or "period" not in got[2]:
            failures.append("period = %r: %s" % (period, got))
    assert not failures, report(failures)


@pytest.mark.parametrize("ini", [None, "robot/ur5e_point.ini"], ids=["afma6", "ur5e"])
def test_kinematics_take_numbers_or_name_the_argument(ini):
    robot = tfservo.Robot(ini)
    rng = numpy.random.default_rng(SEED + 2)
    failures = []

    def kinematics(q, measure=None):
        k = robot.kinematics(q, measure)
        return [getattr(k, name).view(numpy.int64).tolist() for name in ("fMc", "J", "gradient")] + [
            numpy.float64(k.singularity).view(numpy.int64)]

    q = robot.q_min + (robot.q_max - robot.q_min) * rng.uniform(0.2, 0.8, robot.joints)
    assert_contract("q", q, kinematics, rng, failures)
    for measure in ("det", "manipulability", "DET", "", 3, b"det", NoArray()):
        got = outcome(lambda: kinematics(q, measure))
        if got[0] == "error" and "measure" not in got[2]:
            failures.append("measure = %r: %s" % (measure, got))
    assert not failures, report(failures)


def test_perturb_results_are_numbers_or_name_the_argument():
    """Each frame a hostile form of the pixels shifted a little: the session
    that reads it and a session given the same numbers as native float64
    step alike, bit for bit; a form refused leaves the frame not taken (the
    other session then refuses the same numbers, or is not stepped)."""
    rng = numpy.random.default_rng(SEED + 3)
    hostile, native = [tfservo.Session("paper/table1_thresholds.ini",
                                       set={"features.source": "projection", "experiment.max_frames": 2000})
                       for _ in range(2)]
    failures = []
    # None is an answer of its own there: the target lost in that frame.
    labels = [label for label, value in forms(numpy.zeros((1, 2)), numpy.random.default_rng(0)) if value is not None]
    for label in itertools.islice(itertools.cycle(labels), 400):
        shift = rng.normal(0, 0.3, 2)
        seen = {}

        def perturb(px):
            seen["value"] = dict(forms(px + shift, numpy.random.default_rng(0)))[label]
            return seen["value"]

        got = outcome(lambda: hostile.step(perturb=perturb))
        if label == "native":
            assert got[0] == "ok", got  # the native form is taken, or this proves nothing
        numbers = numbers_of(seen["value"])
        reference = None if numbers is None else outcome(lambda: native.step(perturb=lambda px: numbers))
        check("perturb's result", label, got, reference, failures)
        if reference is not None and got != reference:
            break  # the two sessions are no longer in step
        if len(hostile.trace["frame"]) != len(native.trace["frame"]) or (
                len(hostile.trace["frame"]) and hostile.q.tolist() != native.q.tolist()):
            failures.append("%s: other joints than the native numbers give" % label)
            break
        if got == ("ok", False):
            break
    assert not failures, report(failures)
    assert len(hostile.trace["frame"]) > 50


def test_load_runs_takes_any_bytes_and_names_the_file_and_line(tmp_path):
    """Good lines among hostile ones read as they read alone; each hostile
    line is a warning naming the file and its line; a folder argument that
    is none is an error."""
    rng = numpy.random.default_rng(SEED + 4)
    good = [json.dumps({"name": "r%d" % i, "status": "converged", "frames": int(rng.integers(1, 500)),
                        "final_err_px": float(rng.uniform(0, 1)), "joints_at_limit": [int(rng.integers(1, 7))],
                        "q_init": {"si": rng.uniform(-1, 1, 6).tolist()}, "overrides": ["a=1", "b=2"]})
            for i in range(40)]
    (tmp_path / "good").mkdir()
    (tmp_path / "good" / "runs.jsonl").write_text("\n".join(good) + "\n")
    reference = tfservo.load_runs(tmp_path / "good")
    hostile = [
        b"\x00" * 100, bytes(rng.integers(0, 256, 3000, dtype=numpy.uint8)).replace(b"\n", b" "), b"{" * 100000,
        b'{"name": "deep", "x": ' + b"[" * 100000 + b"]" * 100000 + b"}",
        b'{"name": "deep2", "x": ' + b'{"a":' * 50000 + b"1" + b"}" * 50000 + b"}",
        b'{"name": 5}', b"[]", b"null", b'"text"', b'{"name": "\xff\xfe"}', '{"name": "\u00e9"}'.encode(),
        b'{"name": "a' + b"b" * 1000000 + b'"}', b'{"name": "big", "frames": 1e400}',
        b'{"name": "neg", "frames": -5, "q_init": {"si": [1e400, "x", null]}}',
        b'{"name": "", "frames": 1}', b"\r", b" " * 10, b'{"name": "x", "frames": 9223372036854775808}',
    ]
    lines = [line.encode() for line in good]
    for line in hostile:
        lines.insert(int(rng.integers(0, len(lines) + 1)), line)
    (tmp_path / "runs.jsonl").write_bytes(b"\n".join(lines) + b"\n")
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        runs = tfservo.load_runs(tmp_path)
    said = [str(w.message) for w in caught]
    assert said and all(str(tmp_path / "runs.jsonl") + ": " in m for m in said), said
    # The good runs read as alone, in their order, whatever stands between them.
    names = runs["name"].tolist()
    kept = [names.index(n) for n in reference["name"]]
    assert kept == sorted(kept)
    for column in ("status", "frames", "final_err_px", "joints_at_limit", "overrides"):
        assert runs[column][kept].tolist() == reference[column].tolist(), column
    assert runs["q_init"][kept].tolist() == reference["q_init"].tolist()
    # A hostile line is a record (unknowns where it said nonsense) or a line dropped, never a crash.
    # (A number beyond a double's range is no JSON nlohmann reads, as RunStore reads it: dropped.)
    assert set(names) - set(reference["name"]) == {"deep", "deep2", "\u00e9", "x", "a" + "b" * 1000000, "\ufffd\ufffd"}
    assert runs["frames"][names.index("x")] == -1
    for argument in (None, 5, str(tmp_path) + "\x00/etc", tmp_path / "missing", tmp_path / "runs.jsonl", ""):
        got = outcome(lambda: tfservo.load_runs(argument))
        assert got[0] == "error", (argument, got)


def test_an_object_whose_construction_failed_is_not_left_in_the_traceback():
    """Before: the frame of Controller.__init__ (and Robot's, Session's) kept
    `self` after the C++ part failed, and a method called on it from the
    traceback (pytest's report of the arguments, a debugger) ran on memory
    pybind11 never initialized: SIGSEGV."""
    robot = tfservo.Robot()
    for make in (lambda: tfservo.Controller(6, robot.q_min, robot.q_max, prismatic="abcdef"),
                 lambda: tfservo.Controller(6, robot.q_max, robot.q_min), lambda: tfservo.Robot("no/such.ini"),
                 lambda: tfservo.Session("no/such.ini"), lambda: tfservo.Session(set={"controller.rho": 7})):
        with pytest.raises(ERRORS) as e:
            make()
        kept = [frame.f_locals["self"] for frame, _ in traceback.walk_tb(e.value.__traceback__)
                if "self" in frame.f_locals]
        assert kept == []
