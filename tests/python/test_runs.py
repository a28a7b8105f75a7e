"""tfservo.run and tfservo.Session against tfservo-run's own files: the
trace bit for bit, the summary field by field."""

import glob
import math
import os
import subprocess

import numpy
import pytest

import tfservo
from conftest import SOURCE_DIR, command, read_json, read_trace, run_cli

PAPER = sorted(glob.glob(os.path.join(SOURCE_DIR, "ini", "paper", "*.ini")))


def same_bits(a, b):
    """Equal as IEEE doubles, NaN equal to NaN."""
    a = numpy.asarray(a, dtype=float)
    b = numpy.asarray(b, dtype=float)
    return a.shape == b.shape and numpy.array_equal(a.view(numpy.int64), b.view(numpy.int64))


def assert_trace_equal(trace, csv_columns):
    assert list(trace) == list(csv_columns)
    for name, cells in csv_columns.items():
        if name == "status":
            assert trace[name].tolist() == cells
        else:
            assert same_bits(trace[name], cells), name


def assert_summary_equal(summary, reference):
    assert list(summary) == list(reference)
    for key, value in reference.items():
        if key == "wall_time_s":
            continue
        got = summary[key]
        if isinstance(value, float) and math.isnan(value):
            assert math.isnan(got), key
        else:
            assert got == value, key


def test_the_paper_experiments_are_found():
    assert len(PAPER) == 10


@pytest.mark.parametrize("ini", PAPER, ids=[os.path.basename(p)[:-4] for p in PAPER])
def test_run_returns_what_tfservo_run_writes(ini, tmp_path):
    cli = tmp_path / "cli"
    run_cli([command("TFSERVO_RUN"), ini, "--out", str(cli), "--quiet"])
    result = tfservo.run(ini)
    assert result.out is None
    assert_trace_equal(result.trace, read_trace(cli / "trace.csv"))
    assert_summary_equal(result.summary, read_json(cli / "summary.json"))
    assert result.effective_ini == (cli / "effective.ini").read_text()


def test_run_with_out_writes_the_files_tfservo_run_writes(tmp_path):
    ini = os.path.join(SOURCE_DIR, "ini", "paper", "table1_thresholds.ini")
    overrides = {"features.source": "projection", "output.images": "none"}
    cli = tmp_path / "cli"
    run_cli([command("TFSERVO_RUN"), ini, "--out", str(cli), "--quiet", "--set", "features.source=projection",
             "--set", "output.images=none"])
    result = tfservo.run(ini, set=overrides, out=tmp_path / "py")
    py = tmp_path / "py"
    assert sorted(os.listdir(py)) == sorted(os.listdir(cli))
    assert (py / "trace.csv").read_bytes() == (cli / "trace.csv").read_bytes()
    assert (py / "effective.ini").read_bytes() == (cli / "effective.ini").read_bytes()
    assert_summary_equal(read_json(py / "summary.json"), read_json(cli / "summary.json"))
    assert_trace_equal(result.trace, read_trace(py / "trace.csv"))


def test_a_shipped_file_is_found_by_its_path_under_ini():
    result = tfservo.run("paper/table1_none.ini", set={"features.source": "projection"})
    assert result.summary["name"] == "table1_none"
    assert result.trace["frame"].dtype == numpy.int64
    assert result.trace["q1"].dtype == numpy.float64
    structured = result.trace_array()
    assert structured["err_px"].tolist() == result.trace["err_px"].tolist()


def projection_session(**kwargs):
    return tfservo.Session("paper/table1_thresholds.ini", set={"features.source": "projection"}, **kwargs)


def test_a_session_stepped_to_its_end_is_the_run():
    reference = tfservo.run("paper/table1_thresholds.ini", set={"features.source": "projection"})
    s = projection_session()
    frames = 0
    while s.step():
        frames += 1
        assert s.frame == frames - 1
        assert s.status == "running"
    assert s.status == reference.status
    result = s.finish()
    for name, values in reference.trace.items():
        if name == "status":
            assert result.trace[name].tolist() == values.tolist()
        else:
            assert same_bits(result.trace[name], values), name
    assert_summary_equal(result.summary, reference.summary)
    # The last frame's state is the trace's last row.
    assert s.q.tolist() == [reference.trace["q%d" % i][-1] for i in range(1, 7)]
    assert s.err_px == reference.trace["err_px"][-1]


def test_an_identity_perturbation_changes_nothing():
    reference = projection_session()
    while reference.step():
        pass
    s = projection_session()
    while s.step(perturb=lambda px: px.copy()):
        pass
    assert same_bits(s.trace["err_px"], reference.trace["err_px"])


def last_true_pixels(shift):
    """The run's true pixels at its last frame when the controller reads them shifted by `shift`."""
    s = projection_session()
    seen = []

    def perturb(px):
        seen.append(px.copy())
        return px + shift

    while s.step(perturb=perturb):
        pass
    assert s.status == "converged"
    assert len(seen) == s.frame + 1 and seen[0].shape == (1, 2)
    return seen[-1][0]


def test_a_perturbation_moves_what_the_controller_reads():
    """The controller brings the pixels it reads to its goal: shifted by
    (3, -4) px, the true point ends that shift away from where it ends
    unshifted (each within the 1 px stop threshold)."""
    shift = numpy.array([3.0, -4.0])
    unshifted = last_true_pixels(numpy.zeros(2))
    shifted = last_true_pixels(shift)
    assert numpy.linalg.norm(shifted - (unshifted - shift)) < 2.0
    assert numpy.linalg.norm(shifted - unshifted) > 3.0


def test_returning_none_loses_the_target():
    s = tfservo.Session("paper/table1_thresholds.ini",
                        set={"features.source": "projection", "experiment.lost_frames_max": 3})
    calls = []

    def perturb(px):
        calls.append(1)
        return px if len(calls) <= 10 else None

    while s.step(perturb=perturb):
        pass
    assert s.status == "target_lost"
    err = s.trace["err_px"]
    assert numpy.isfinite(err[:10]).all() and numpy.isnan(err[10:]).all()
    assert len(err) == 10 + 4


def test_stop_ends_the_run_interrupted_at_the_next_step(tmp_path):
    s = projection_session(out=tmp_path)
    while s.step():
        if s.frame == 20:
            s.stop()
    result = s.finish()
    assert result.status == "interrupted" and result.summary["frames"] == 22
    assert read_json(tmp_path / "summary.json")["status"] == "interrupted"
    assert len(read_trace(tmp_path / "trace.csv")["frame"]) == 22


def test_a_corners_target_perturbs_four_corners():
    shapes = []
    s = tfservo.Session("strategies/corners_classic_thresholds.ini", set={"features.source": "projection"})
    s.step(perturb=lambda px: shapes.append(px.shape) or px)
    assert shapes == [(4, 2)]
    assert s.features.shape == (8,)


def assert_trace_is_the_file(s, out):
    """The trace in memory is trace.csv, row for row, bit for bit."""
    assert_trace_equal(s.trace, read_trace(out / "trace.csv"))


def test_steps_after_the_end_add_no_row(tmp_path):
    # Before: each step() after the end appended the last row again (500 rows against 495 on disk).
    s = projection_session(out=tmp_path)
    while s.step():
        pass
    frames = s.frame + 1
    assert [s.step() for _ in range(5)] == [False] * 5
    assert len(s.trace["frame"]) == frames and s.frame == frames - 1
    result = s.finish()
    assert result.summary["frames"] == len(result.trace["frame"]) == frames
    assert_trace_is_the_file(s, tmp_path)


def test_steps_after_stop_add_no_row(tmp_path):
    s = projection_session(out=tmp_path)
    for _ in range(10):
        s.step()
    s.stop()
    assert s.step() is False and s.status == "interrupted"
    assert [s.step() for _ in range(5)] == [False] * 5
    s.finish()
    assert s.trace["frame"].tolist() == list(range(11))
    assert_trace_is_the_file(s, tmp_path)


def test_a_session_finished_before_its_end_is_interrupted(tmp_path):
    # Before: summary.json said "running", a status no finished run has.
    s = projection_session(out=tmp_path / "early")
    for _ in range(3):
        assert s.step()
    result = s.finish()
    assert result.status == s.status == "interrupted" and result.summary["frames"] == 3
    assert read_json(tmp_path / "early" / "summary.json")["status"] == "interrupted"
    assert s.step() is False and len(s.trace["frame"]) == 3
    # A with block left early (an exception, Ctrl-C) finishes the same way.
    with pytest.raises(KeyboardInterrupt):
        with projection_session(out=tmp_path / "with") as s:
            s.step()
            raise KeyboardInterrupt
    assert read_json(tmp_path / "with" / "summary.json")["status"] == "interrupted"
    # Finished before any frame: interrupted after 0 frames.
    assert projection_session(out=tmp_path / "none").finish().summary["frames"] == 0
    assert read_json(tmp_path / "none" / "summary.json")["status"] == "interrupted"


def test_a_second_writer_into_a_sessions_folder_is_refused_and_the_first_keeps_its_lock(tmp_path):
    """The folder's lock is the open file's: a second Session, or run(), of
    this same process into the folder is refused, naming this process, and
    its refusal leaves the first's lock in place against another process."""
    out = tmp_path / "run"
    first = projection_session(out=out)
    first.step()
    holds = "process %d holds" % os.getpid()
    with pytest.raises(tfservo.ConfigError, match=holds):
        projection_session(out=out)
    with pytest.raises(tfservo.ConfigError, match=holds):
        tfservo.run("paper/table1_none.ini", set={"features.source": "projection"}, out=out)
    outside = subprocess.run([command("TFSERVO_RUN"), os.path.join(SOURCE_DIR, "ini", "paper", "table1_none.ini"),
                              "--quiet", "--set", "features.source=projection", "--out", str(out)],
                             capture_output=True, text=True)
    assert outside.returncode == 2 and holds in outside.stderr, outside.stderr
    assert first.step()
    first.finish()
    # Released: the folder takes a writer again.
    assert tfservo.run("paper/table1_none.ini", set={"features.source": "projection"}, out=out).status == "joint_limit"
