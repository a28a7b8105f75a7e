"""tfservo from Python: task-function visual servoing with joint-limit and
singularity avoidance (Marchand, Chaumette, Rizzo 1996, and its successors).

Everything the commands do, with numpy arrays in and out (SI units: m, rad,
s; pixels for image errors):

- run(ini, set=..., out=...)       one experiment: its summary and trace
- Session(ini, set=..., out=...)   an experiment stepped frame by frame
- Controller(joints, q_min, q_max, settings=...)   the controller alone
- Robot(ini, set=...)              a robot's kinematics and limits
- run_campaign(ini, out=..., jobs=..., progress=..., backend=...)   a campaign file
- plan_campaign(ini, out=...), run_planned(ini, name, out=...),
  write_reports(out)               a campaign driven by a scheduler of one's own
- load_runs(dir)                   a campaign's runs.jsonl as numpy arrays
- wilson_interval(successes, n), campaign_statistics(ini, out=...),
  paired_comparisons(ini, out=...)   report.md's statistics

Settings are the keys of an experiment file: set={"features.source":
"projection", "controller.secondary": "thresholds"} is the command line's
--set features.source=projection --set controller.secondary=thresholds, with
the file's units (mm and deg for the gantry's joints, as the INI writes
them). Bad input raises ConfigError (a ValueError) naming the file, section
and key; Ctrl-C during a run or campaign raises KeyboardInterrupt once what
was recorded is complete, its `result` attribute holding it. docs/python.md
has the whole guide.
"""

import collections as _collections
import json as _json
import os as _os

from . import _tfservo
from ._tfservo import ConfigError, ConfigWarning, Kinematics, RunError, StepReport, wilson_interval

__version__ = _tfservo.__version__
__all__ = [
    "ConfigError", "ConfigWarning", "RunError", "StepReport", "Kinematics", "Run", "Session", "Controller", "Robot",
    "CampaignResult", "Runs", "PlannedRun", "Submission", "run", "run_campaign", "plan_campaign", "run_planned",
    "write_reports", "backends", "load_runs", "wilson_interval", "campaign_statistics", "paired_comparisons",
    "share_dir",
]

#: The folder of tfservo's shared files (ini/, robots/, gnuplot/).
share_dir = _tfservo.share_dir


def _value_text(value):
    """A Python value as an INI file writes it."""
    if isinstance(value, bool):
        return "true" if value else "false"
    if isinstance(value, str):
        return value
    if hasattr(value, "tolist"):
        value = value.tolist()
    if isinstance(value, (list, tuple)):
        return "[" + " ".join(_value_text(v) for v in value) + "]"
    if isinstance(value, float):
        return repr(value)
    return str(value)


def _overrides(settings, section=None):
    """{"section.key": value} (or {"key": value} within `section`), or a
    list of "section.key=value" strings, as --set overrides."""
    if settings is None:
        return []
    if isinstance(settings, (list, tuple)):
        return [str(s) for s in settings]
    if not isinstance(settings, dict):
        raise ValueError("set: expected a dict {'section.key': value} or a list of 'section.key=value' strings, "
                         "got " + type(settings).__name__)
    out = []
    for key, value in settings.items():
        name = key if section is None or "." in key else section + "." + key
        out.append(name + "=" + _value_text(value))
    return out


def _path(path, name):
    """A path argument as text ("" for None); a NUL byte would end it early
    in the C++ below, so it is refused, as Python's open() refuses it."""
    if path is None:
        return ""
    text = _os.fspath(path)
    if ("\0" if isinstance(text, str) else b"\0") in text:
        raise ValueError(name + ": embedded null byte in " + repr(text))
    return text


# _unborn: an instance whose C++ part failed to be made is no object; the
# frame of its __init__ drops it before the error goes up, since a traceback
# keeps that frame's locals (pytest's report, a debugger) and pybind11 would
# run a method called on it on memory never initialized (SIGSEGV).


def _pandas():
    try:
        import pandas
    except ImportError as e:
        raise ImportError("to_pandas() needs pandas (Debian: python3-pandas)") from e
    return pandas


def _structured(columns):
    """A dict of equal-length 1-D arrays as one numpy structured array."""
    import numpy
    names = [n for n, a in columns.items() if a.ndim == 1]
    out = numpy.empty(len(columns[names[0]]) if names else 0,
                      dtype=[(n, columns[n].dtype) for n in names])
    for n in names:
        out[n] = columns[n]
    return out


class Run:
    """One experiment's outcome, as tfservo-run writes it.

    summary       dict: the fields of summary.json (status, frames, final_err_px,
                  q_init and q_final in "si" and "mm_deg", min_limit_margin, ...)
    trace         dict: one numpy array per trace.csv column, in its order
                  (frame int64, status str, the others float64, SI)
    effective_ini str: every key of the configuration; tfservo-run reruns it
    out           the output folder, or None when nothing was written
    """

    def __init__(self, summary_text, trace, effective_ini, out):
        self.summary = _json.loads(summary_text)
        self.trace = trace
        self.effective_ini = effective_ini
        self.out = out

    @property
    def status(self):
        """How the run ended: converged, joint_limit, target_lost, max_frames, interrupted or error."""
        return self.summary["status"]

    def trace_array(self):
        """The trace as one numpy structured array, a field per column."""
        return _structured(self.trace)

    def to_pandas(self):
        """The trace as a pandas DataFrame (needs pandas)."""
        return _pandas().DataFrame(self.trace)

    def __repr__(self):
        return "<tfservo.Run %s: %s after %d frames>" % (
            self.summary.get("name"), self.status, self.summary.get("frames", 0))


def run(ini, set=None, out=None):
    """Runs one experiment file and returns its Run (summary and trace).

    ini   an experiment file; a relative path not found from here is looked
          up in the shipped ini/ folder ("paper/table1_thresholds.ini")
    set   overrides, {"section.key": value} or ["section.key=value", ...]
    out   the output folder (effective.ini, trace.csv, the rawlog,
          summary.json, as the file's [output] says), or None to write nothing

    The trace and summary equal what tfservo-run writes for the same file
    (the trace bit for bit). The GIL is released while the run runs. Ctrl-C
    ends the run after its frame and raises KeyboardInterrupt; its `result`
    attribute is the Run, status interrupted, whose files are complete.
    Raises ConfigError for bad input, RunError for a run that failed.
    """
    out_text = _path(out, "out")
    try:
        return Run(*_tfservo._run(_path(ini, "ini"), _overrides(set), out_text), out)
    except KeyboardInterrupt as e:
        if isinstance(getattr(e, "result", None), tuple):
            e.result = Run(*e.result, out)
        raise


class Session(_tfservo._Session):
    """An experiment stepped frame by frame, for a loop of one's own.

        s = tfservo.Session("paper/table1_thresholds.ini",
                            set={"features.source": "projection"})
        while s.step(perturb=lambda px: px + numpy.random.normal(0, 0.5, px.shape)):
            if s.err_px < 0.5: s.stop()          # a stop rule of one's own
        result = s.finish()                       # a Run

    step(perturb=None) runs one frame and returns False once the run has
    ended (then, and after finish(), it records nothing more). perturb, when
    given, is called with the pixels the controller is about to read (n x 2:
    a point's centre, or a tag's four corners) and returns the pixels it
    reads instead, or None to lose the target in this frame; it may call
    stop(), not step() or finish() (RunError). After a step: frame, t, q,
    qdot, features, desired, error, err_px, h_s, found, fMc and status
    describe it; trace holds the frames so far, as trace.csv does.
    stop() ends the run at the next step (status interrupted); finish()
    writes summary.json (with out) and returns the Run, status interrupted
    before the run's end. A failure once started (a write error) raises
    RunError and ends the run with status error, its summary.json written.
    """

    def __init__(self, ini=None, set=None, out=None):
        try:
            super().__init__(_path(ini, "ini"), _overrides(set), _path(out, "out"))
        except BaseException:
            del self  # see _unborn
            raise
        self._out = out

    def finish(self):
        """Ends the run (summary.json written with out) and returns its Run."""
        return Run(*super().finish(), self._out)

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        self.finish()
        return False


class Controller(_tfservo._Controller):
    """The task-function controller alone, for a robot of 6 or 7 joints.

        c = tfservo.Controller(6, q_min, q_max, settings={"secondary": "thresholds"})
        c.reset(q0)
        qdot, report = c.step(features, desired, J, q)

    q_min, q_max  the joint limits (SI: m and rad), N values each
    settings      [controller] keys ({"secondary": "thresholds", "rho": 0.1,
                  "limits": "sns"}) and "kalman.KEY" keys, in the INI's words
    dq_max        the rate limits (N values), or None for none
    period        the control period T (s)
    prismatic     N booleans (default: the gantry's q1-q3 for 6 joints, none
                  for 7): the units of the joint-space settings
                  (sns_ddq_max, moveit_joint_limit_margins: N values, m/s^2
                  or deg/s^2, m or deg, per joint) and of their defaults

    step(features, desired, J, q, depth=None, desired_depth=None, kinds=None,
    planes=None, desired_planes=None, qdot=None, t=0.0, det_J=1.0,
    ddet_dq=None) returns (qdot, StepReport):
      features, desired  (n, 2) or (2n,): each feature's (x, y) normalized, or
                         a line's (rho, theta); 1 to 4 features
      J                  the camera Jacobian, 6 x N
      q                  the joint position (N); qdot the rate executed last
      depth              the point depths Z (one number, or n), desired_depth Z*:
                         with depth_source = true only (required there); the
                         default depth_source = config assumes depth_m and
                         refuses them
      kinds              "point" or "line" per feature (default: all points)
      planes             (n, 4): a line's plane A X + B Y + C Z + D = 0
                         (depth_source = true, as depth)
      det_J, ddet_dq     the singularity measure at q and its gradient
    Inputs are read without a copy when they hold native float64 (other
    numbers, big-endian included, are converted); a wrong shape or dtype
    raises ValueError naming the argument. A NaN or infinite input is
    no error: the controller answers qdot = 0 with report.status
    "invalid_input" and report.failure naming it, as in C++.
    """

    def __init__(self, joints, q_min, q_max, settings=None, dq_max=None, period=0.04, prismatic=None):
        try:
            super().__init__(joints, q_min, q_max, _overrides(settings, "controller"), dq_max, period, prismatic)
        except BaseException:
            del self  # see _unborn
            raise

    def __repr__(self):
        return "<tfservo.Controller %d joints, %s>" % (self.joints, self.strategy)


class Robot(_tfservo._Robot):
    """The robot of an experiment file's [robot] section: the Afma6 gantry
    (the default) or a URDF arm ({"robot.model": "urdf", "robot.urdf":
    "ur5e.urdf", ...}, or an arm's file such as "arms/ur5e.ini").

    kinematics(q, measure=None) -> Kinematics: fMc (4 x 4, base -> camera),
    J (6 x N camera Jacobian), det_J, singularity and gradient (the measure,
    "det" for 6 joints by default or "manipulability", and d/dq). The model
    at q, where the robot is not: q need not be within the limits.
    q_min, q_max, dq_max, q_init (SI), prismatic, joints, model.
    """

    def __init__(self, ini=None, set=None):
        try:
            super().__init__(_path(ini, "ini"), _overrides(set))
        except BaseException:
            del self  # see _unborn
            raise

    def kinematics(self, q, measure=None):
        """The Kinematics at q (N values, SI); measure "det" (6 joints) or
        "manipulability", by default the robot's (default_measure)."""
        return super().kinematics(q, measure or "")

    def __repr__(self):
        return "<tfservo.Robot %s, %d joints>" % (self.model, self.joints)


class Runs:
    """A campaign's records (runs.jsonl) as columns: name, group, status,
    overrides, joints_at_limit, error, config (arrays of str, dtype object,
    as pandas keeps text); frames (int64);
    final_err_px, min_limit_margin, task_scale_min, wall_time_s (float64,
    NaN when unknown); q_init (runs x joints, SI)."""

    def __init__(self, columns):
        self.columns = columns

    def __len__(self):
        return len(self.columns["name"])

    def __getitem__(self, name):
        return self.columns[name]

    def keys(self):
        return self.columns.keys()

    def solved(self):
        """Converged with no joint ever at a hard stop (the reports' success)."""
        return (self.columns["status"] == "converged") & (self.columns["min_limit_margin"] > 0)

    def to_array(self):
        """The 1-D columns as one numpy structured array."""
        return _structured(self.columns)

    def to_pandas(self):
        """A pandas DataFrame, a row per run; q_init as columns q_init1..N (needs pandas)."""
        pandas = _pandas()
        data = {n: a for n, a in self.columns.items() if a.ndim == 1}
        q = self.columns["q_init"]
        for j in range(q.shape[1]):
            data["q_init%d" % (j + 1)] = q[:, j]
        return pandas.DataFrame(data)

    def __repr__(self):
        return "<tfservo.Runs %d runs>" % len(self)


def load_runs(dir):
    """The records of a campaign folder's runs.jsonl (and its Slurm tasks'
    files), the last record of each run, as Runs. A line that is no record
    is dropped and a value out of range read as unknown, with a
    RuntimeWarning naming the file and the line; files without any record
    are a ConfigError."""
    text = _path(dir, "dir")
    if not text:
        raise ValueError("dir: expected a campaign folder, got %r" % (dir,))
    return Runs(_tfservo._load_runs(text))


class CampaignResult:
    """A campaign run: out (its folder: report.md, campaign.csv, the
    records), groups (per group the statistics of report.md: success_rate,
    success_interval (Wilson, 95 %), frames and margin quantiles, statuses),
    pairs (its paired comparisons, as paired_comparisons gives them),
    wall_time_s (NaN when unknown); runs() loads its runs.jsonl; submission,
    for a cluster backend, what was submitted (a Submission; None otherwise)."""

    def __init__(self, out, groups, wall_time_s, pairs, submission=None):
        self.out = out
        self.groups = groups
        self.wall_time_s = wall_time_s
        self.pairs = pairs
        self.submission = submission

    def runs(self):
        return load_runs(self.out)

    def __repr__(self):
        return "<tfservo.CampaignResult %s: %d groups, %d pairs>" % (self.out, len(self.groups), len(self.pairs))


#: What a cluster backend submitted: its folder (DIR/<backend>), the
#: submission's number (1, then one more per resume), how many runs and
#: array tasks, and the two jobs' ids.
Submission = _collections.namedtuple("Submission", "dir number runs array_size array_job collect_job")

#: A run of a campaign's plan (plan_campaign): name (its folder, unique),
#: group (campaign.csv's group), section ("experiments", "sweep.NAME",
#: "random.NAME"), overrides (its section.key=value settings, in order,
#: its experiment.name=NAME last; runs.jsonl records them without it),
#: config_hash (of its effective configuration, as runs.jsonl and --resume
#: name it; "" for a run whose configuration is bad), error (why its
#: configuration is bad, else None) and done (with resume, its folder holds
#: a final record of this configuration that --resume would keep).
PlannedRun = _collections.namedtuple("PlannedRun", "name group section overrides config_hash error done")


def _backend_options(options):
    """{"slurm-partition": "short", "wait": True, "slurm-sbatch-arg": [...]}
    as the command line's values of each option."""
    if options is None:
        return {}
    if not isinstance(options, dict):
        raise ValueError("options: expected a dict {'option': value} of the backend's options, got "
                         + type(options).__name__)
    out = {}
    for name, value in options.items():
        if isinstance(value, (list, tuple)):
            out[str(name)] = [_value_text(v) for v in value]
        else:
            out[str(name)] = [_value_text(value)]
    return out


def _campaign_command():
    """The tfservo-campaign a cluster's jobs run: PATH's, absolute ("" if none)."""
    import shutil
    found = shutil.which("tfservo-campaign")
    return _os.path.abspath(found) if found else ""


def backends():
    """The names of the campaign backends run_campaign(backend=) and
    tfservo-campaign --backend choose from: local, workers, slurm."""
    return list(_tfservo._backends())


def run_campaign(ini, out=None, jobs=1, set=None, resume=False, resume_changed=False, quiet=True, progress=None,
                 backend="local", options=None):
    """Runs a campaign file as tfservo-campaign does (the same folders,
    runs.jsonl, campaign.csv and report.md), and returns its CampaignResult.
    A relative path not found from here is looked up in the shipped ini/
    folder ("campaigns/methods.ini").

    out       the output folder (default out/<campaign name>)
    jobs      runs at a time (processes)
    set       campaign overrides, {"random.starts.count": 100} ("SECTION.KEY")
    resume    keep the runs already complete in out (--resume);
              resume_changed also accepts an edited plan (--resume-changed)
    quiet     no progress display on stderr
    progress  called as progress(done, total, name, status) after each run;
              an exception it raises stops the campaign and is raised again
    backend   where it runs (--backend; backends()): "local" (this machine,
              the default), "workers" (run_outputs = summary only), "slurm"
    options   the backend's options, the command line's without "--":
              {"slurm-partition": "short", "slurm-array-size": 4, "wait": True}
    The GIL is released while it runs. Ctrl-C stops it (runs under way end
    interrupted, the tables are written) and raises KeyboardInterrupt, its
    `result` the CampaignResult; while the plan is drawn, at once, `result`
    None and nothing written. A cluster backend returns once its jobs are
    submitted (with "wait", once its collect job has ended): the result's
    submission says what, its groups the records so far; its jobs run the
    tfservo-campaign found on PATH.
    """
    def result_of(outcome):
        stats, submitted = outcome
        return CampaignResult(*stats, submission=Submission(*submitted) if submitted else None)

    try:
        return result_of(_tfservo._run_campaign(_path(ini, "ini"), _overrides(set), _path(out, "out"), int(jobs),
                                                bool(resume), bool(resume_changed), bool(quiet), progress,
                                                str(backend), _backend_options(options), _campaign_command()))
    except KeyboardInterrupt as e:
        if isinstance(getattr(e, "result", None), tuple):
            e.result = result_of(e.result)
        raise


def plan_campaign(ini, set=None, out=None, resume=False):
    """The runs a campaign file plans, in plan order, as PlannedRuns: what a
    scheduler of one's own (concurrent.futures, Dask, Ray) hands out, one
    run_planned call each, before write_reports writes the tables.

    out     when given, the campaign starts there as tfservo-campaign starts
            it: its plan recorded (write_reports and --resume read it; a
            plan that changed since the folder started is a ConfigError
            with resume), and, without resume, a summary-only campaign's
            runs.jsonl emptied; done then says which runs resume keeps
    resume  keep the records out holds (--resume): done is True for them
    """
    return [PlannedRun(*r) for r in _tfservo._plan_campaign(_path(ini, "ini"), _overrides(set), _path(out, "out"),
                                                            bool(resume))]


def run_planned(ini, name, out=None, set=None):
    """Runs the planned run `name` of a campaign file (its plan drawn again
    from ini and set, which must be plan_campaign's, once per process while
    the file is unedited) and writes exactly what
    the local backend writes for it: with run_outputs = full its folder
    out/<name>/ (from a process of its own: a crash is its record's error),
    with run_outputs = summary its line of out/runs.jsonl (appended, from a
    worker process of its own). Returns its record as a runs.jsonl line
    holds it (a dict: name, group, status, frames, final_err_px, ...),
    whatever the campaign's run_outputs. Safe to call from many processes
    at once into the same out; a run is done again from an empty folder.
    Ctrl-C ends the run after its frame and raises KeyboardInterrupt, its
    `result` the record (status interrupted)."""
    try:
        return _json.loads(_tfservo._run_planned(_path(ini, "ini"), str(name), _overrides(set), _path(out, "out")))
    except KeyboardInterrupt as e:
        if isinstance(getattr(e, "result", None), str):
            e.result = _json.loads(e.result)
        raise


def write_reports(out):
    """campaign.csv, report.md and report.html of the campaign folder out,
    from its records (tfservo-campaign --report-only: the campaign planned
    again from the file and set its plan record names; a folder without one,
    or whose file now plans other runs, is a ConfigError). Returns the
    CampaignResult of its records (wall_time_s NaN)."""
    text = _path(out, "out")
    if not text:
        raise ValueError("out: expected a campaign folder, got %r" % (out,))
    return CampaignResult(*_tfservo._write_reports(text))


def campaign_statistics(ini, out=None, set=None):
    """The statistics of report.md per group, from a campaign file and its
    output folder's records (default out/<campaign name>; ConfigError when it
    is not that campaign's folder, with the same runs planned): a list of dicts
    (group, runs, finished, successes, success_rate, success_interval,
    frames_median, frames_p90, frames_max, margin_min, margin_p5,
    margin_median, task_scale_*, statuses)."""
    return _tfservo._campaign_statistics(_path(ini, "ini"), _overrides(set), _path(out, "out"))[0]


def paired_comparisons(ini, out=None, set=None):
    """The paired comparisons of report.md, from a campaign file and its
    output folder's records: for every two groups drawn from the same random
    starts (at most 1000 pairs), a dict of a and b (the groups), starts (the
    starts finished in both), a_not_b and b_not_a (how many starts one
    solves and the other does not), a_only_starts and b_only_starts (those
    starts, 0-based in the groups' order) and a_only_runs and b_only_runs
    (each such start's two run names, (a's, b's))."""
    return _tfservo._campaign_statistics(_path(ini, "ini"), _overrides(set), _path(out, "out"))[1]
