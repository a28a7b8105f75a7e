"""The error paths: ConfigError's attributes, a run that fails, a callback
that raises, and Ctrl-C (a real SIGINT sent to a Python process) during a
run and during a campaign: KeyboardInterrupt, with what was recorded
complete."""

import json
import os
import signal
import subprocess
import sys
import textwrap
import time
import warnings

import numpy
import pytest

import tfservo
from conftest import DATA_DIR, read_json, read_runs_jsonl, read_trace


def test_a_config_error_is_a_value_error_naming_file_section_and_key():
    with pytest.raises(tfservo.ConfigError) as e:
        tfservo.run("paper/table1_thresholds.ini", set={"controller.secondary": "sideways"})
    error = e.value
    assert isinstance(error, ValueError)
    assert error.file.endswith("table1_thresholds.ini (--set controller.secondary=sideways)")
    assert (error.section, error.key, error.found) == ("controller", "secondary", "sideways")
    assert "thresholds" in error.expected
    assert str(error) == error.message and "secondary" in str(error)


def test_a_missing_file_and_an_unknown_key():
    with pytest.raises(tfservo.ConfigError) as e:
        tfservo.run("no/such/file.ini")
    assert e.value.file == "no/such/file.ini"
    with pytest.raises(tfservo.ConfigError) as e:
        tfservo.Session("paper/table1_thresholds.ini", set={"controller.rhoo": 0.1})
    assert (e.value.section, e.value.key) == ("controller", "rhoo")
    assert "rho" in str(e.value)  # did you mean


def test_a_bad_override_and_a_bad_out_write_nothing(tmp_path):
    with pytest.raises(ValueError):
        tfservo.run("paper/table1_thresholds.ini", set="controller.rho=0.1")
    with pytest.raises(tfservo.ConfigError):
        tfservo.run("paper/table1_thresholds.ini", set=["controller.rho"], out=tmp_path / "out")
    assert not (tmp_path / "out").exists()
    blocker = tmp_path / "file"
    blocker.write_text("")
    with pytest.raises(tfservo.ConfigError) as e:
        tfservo.run("paper/table1_thresholds.ini", out=blocker / "out")
    assert e.value.file == "out"


def test_a_perturbation_that_raises_raises_and_the_interpreter_goes_on():
    s = tfservo.Session("paper/table1_thresholds.ini", set={"features.source": "projection"})

    def perturb(px):
        raise ArithmeticError("mine")

    with pytest.raises(ArithmeticError, match="mine"):
        s.step(perturb=perturb)
    with pytest.raises(ValueError, match="perturb's result"):
        tfservo.Session("paper/table1_thresholds.ini", set={"features.source": "projection"}).step(
            perturb=lambda px: px[:, :1])
    assert tfservo.run("paper/table1_none.ini", set={"features.source": "projection"}).status == "joint_limit"


def test_a_frame_that_perturb_raised_in_is_not_taken():
    def perturb(px):
        raise ArithmeticError("mine")

    s = tfservo.Session("paper/table1_thresholds.ini", set={"features.source": "projection"})
    plain = tfservo.Session("paper/table1_thresholds.ini", set={"features.source": "projection"})
    for _ in range(2):
        s.step()
        plain.step()
    before = (s.frame, s.q.copy(), s.qdot.copy(), s.error.copy())
    with pytest.raises(ArithmeticError):
        s.step(perturb=perturb)
    # The last frame is still the one complete, and so is the trace.
    assert s.frame == before[0] == 1 and len(s.trace["frame"]) == 2
    assert numpy.array_equal(s.q, before[1]) and numpy.array_equal(s.qdot, before[2])
    assert numpy.array_equal(s.error, before[3])
    # The robot did not move: the next step is frame 2 of a run without the raise.
    s.step()
    plain.step()
    assert s.frame == plain.frame == 2
    assert numpy.array_equal(s.q, plain.q) and numpy.array_equal(s.qdot, plain.qdot)
    assert s.trace["frame"].tolist() == [0, 1, 2]


def test_the_gil_is_released_while_a_run_runs():
    import threading
    ticks = []
    done = threading.Event()

    def count():
        while not done.is_set():
            ticks.append(1)
            time.sleep(0.001)

    thread = threading.Thread(target=count)
    thread.start()
    start = time.perf_counter()
    tfservo.run("paper/table1_thresholds.ini")  # rendered images: about a second
    wall = time.perf_counter() - start
    done.set()
    thread.join()
    # A thread that waited for the GIL would tick once or twice; this one ticks every few ms.
    assert len(ticks) > 0.1 * wall / 0.001


def interrupted(script, tmp_path, after_s):
    """Runs `script` in a Python process of its own, sends it SIGINT once it
    has printed 'started' and after_s seconds more, and returns what it printed last."""
    path = tmp_path / "script.py"
    path.write_text(textwrap.dedent(script))
    process = subprocess.Popen([sys.executable, str(path)], stdout=subprocess.PIPE, text=True, cwd=tmp_path)
    assert process.stdout.readline().strip() == "started"
    time.sleep(after_s)
    process.send_signal(signal.SIGINT)
    out, _ = process.communicate(timeout=120)
    assert process.returncode == 0, out
    return json.loads(out.strip().splitlines()[-1])


def test_ctrl_c_in_a_run_raises_keyboard_interrupt_with_its_outputs_complete(tmp_path):
    said = interrupted("""
        import json, tfservo
        print("started", flush=True)
        try:
            tfservo.run("paper/table1_thresholds.ini", out="run",
                        set={"experiment.max_frames": 1000000, "experiment.stop_error_px": 1e-9})
            print(json.dumps({"raised": False}))
        except KeyboardInterrupt as e:
            print(json.dumps({"raised": True, "status": e.result.status, "frames": e.result.summary["frames"],
                              "trace": len(e.result.trace["frame"])}))
        """, tmp_path, 2.0)
    assert said["raised"] and said["status"] == "interrupted"
    assert said["frames"] == said["trace"] > 10
    summary = read_json(tmp_path / "run" / "summary.json")
    assert summary["status"] == "interrupted" and summary["frames"] == said["frames"]
    assert len(read_trace(tmp_path / "run" / "trace.csv")["frame"]) == said["frames"]


def test_ctrl_c_in_a_campaign_raises_keyboard_interrupt_with_its_tables(tmp_path):
    said = interrupted("""
        import json, tfservo
        # Once a run has ended: the plan (near_limits starts, drawn by short
        # runs) takes seconds on a loaded machine, before Ctrl-C is the campaign's.
        def progress(done, total, name, status):
            if done == 1:
                print("started", flush=True)
        try:
            tfservo.run_campaign(%r, out="campaign", jobs=2, progress=progress,
                                 set={"campaign.set": "[features.source=image output.images=none]"})
            print(json.dumps({"raised": False}))
        except KeyboardInterrupt as e:
            print(json.dumps({"raised": True, "groups": len(e.result.groups), "out": e.result.out}))
        """ % os.path.join(DATA_DIR, "small_campaign.ini"), tmp_path, 1.0)
    assert said["raised"] and said["groups"] == 3
    lines = read_runs_jsonl(tmp_path / "campaign" / "runs.jsonl")
    assert 0 < len(lines) < 120
    assert (tmp_path / "campaign" / "report.md").exists()
    assert (tmp_path / "campaign" / "campaign.csv").exists()


def in_child(script, tmp_path, timeout=300):
    """Runs `script` in a Python process of its own, so that a crash is this
    test's failure and not the end of pytest, and returns what it printed
    last (JSON)."""
    path = tmp_path / "child.py"
    path.write_text(textwrap.dedent(script))
    result = subprocess.run([sys.executable, str(path)], capture_output=True, text=True, cwd=tmp_path,
                            timeout=timeout)
    assert result.returncode == 0, "exit code %d: %s" % (result.returncode, result.stderr[-3000:])
    return json.loads(result.stdout.strip().splitlines()[-1])


FAILING_SESSION = """
    import json, resource, signal, tfservo
    # A file-size limit, SIGXFSZ ignored: the trace's write fails with EFBIG, as on a full disk.
    signal.signal(signal.SIGXFSZ, signal.SIG_IGN)
    resource.setrlimit(resource.RLIMIT_FSIZE, (30000, 30000))
    s = tfservo.Session("paper/table1_thresholds.ini", out="run",
                        set={"features.source": "projection", "output.rawlog": False})
    said = {"frames": 0}

    def call(name, f):
        try:
            said[name] = f()
        except Exception as e:
            said[name] = {"type": type(e).__name__, "message": str(e)}

    def steps():
        while s.step():
            said["frames"] += 1

    call("error", steps)
    """


def write_error_session(tmp_path, calls):
    """A Session whose trace.csv meets a file-size limit, then `calls`: what each gave."""
    return in_child(textwrap.dedent(FAILING_SESSION) + textwrap.dedent(calls) + "print(json.dumps(said))\n", tmp_path)


def test_a_write_error_is_one_run_error_with_the_real_reason(tmp_path):
    said = write_error_session(tmp_path, """
        call("status", lambda: s.status)
        call("step", s.step)
        call("finish", lambda: (lambda r: {"status": r.status, "error": r.summary.get("error")})(s.finish()))
        """)
    assert said["error"]["type"] == "RunError", said
    message = said["error"]["message"]
    assert "\n" not in message and "trace.csv: write error (File too large)" in message
    assert "Success" not in message
    # The run ended there, status error, as tfservo-run's does: summary.json says why.
    assert said["status"] == "error" and said["step"] is False
    assert said["finish"] == {"status": "error", "error": message}
    summary = read_json(tmp_path / "run" / "summary.json")
    assert summary["status"] == "error" and summary["error"] == message


def test_a_session_finished_after_a_write_error_steps_no_more_and_lives(tmp_path):
    # Before: finish() failed closing the files, and step() then wrote through the trace's closed FILE*: SIGSEGV.
    said = write_error_session(tmp_path, """
        call("finish", lambda: s.finish().status)
        call("steps", lambda: [s.step(), s.step()])
        call("again", lambda: s.finish().status)
        call("trace", lambda: len(s.trace["frame"]))
        """)
    assert said["finish"] == said["again"] == "error" and said["steps"] == [False, False], said
    # The trace in memory is trace.csv's complete rows (the row that failed is cut short on disk).
    rows = (tmp_path / "run" / "trace.csv").read_text().count("\n") - 1
    assert said["trace"] == said["frames"] == rows > 10


def test_a_perturbation_that_calls_finish_or_step_is_refused_and_the_run_goes_on(tmp_path):
    said = in_child("""
        import json, tfservo
        s = tfservo.Session("paper/table1_thresholds.ini", out="run", set={"features.source": "projection"})
        s.step()
        s.step()
        said = {}
        for name, call in (("finish", lambda: s.finish()), ("step", lambda: s.step())):
            def perturb(px):
                call()
                return px
            try:
                s.step(perturb=perturb)
            except tfservo.RunError as e:
                said[name] = str(e)
        for _ in range(3):
            s.step()
        r = s.finish()
        said.update(frame=s.frame, frames=r.summary["frames"], trace=r.trace["frame"].tolist(), status=r.status)
        print(json.dumps(said))
        """, tmp_path)
    assert "Session.finish() called from perturb, inside step()" in said["finish"]
    assert "Session.step() called from perturb, inside step()" in said["step"]
    # Neither frame was taken; the run went on from frame 2, and finish() before its end is interrupted.
    assert said["trace"] == [0, 1, 2, 3, 4] and said["frame"] == 4 and said["frames"] == 5
    assert said["status"] == "interrupted"
    assert len(read_trace(tmp_path / "run" / "trace.csv")["frame"]) == 5


@pytest.mark.parametrize("call", ["run_campaign", "campaign_statistics"])
def test_ctrl_c_while_a_campaign_is_planned_stops_it_at_once(call, tmp_path):
    """Before: a SIGINT while the plan was drawn (400 near_limits starts:
    half a minute here) was held by Python until every run had ended, then
    raised with result None. Now the plan stops between two starts:
    KeyboardInterrupt within a second or so, result None, nothing written."""
    said = interrupted("""
        import json, os, time, tfservo
        os.mkdir("campaign")  # campaign_statistics checks the folder before it plans
        print("started", flush=True)
        start = time.monotonic()
        try:
            tfservo.%s(%r, out="campaign", set={"random.near_limits.count": 400})
            print(json.dumps({"raised": False}))
        except KeyboardInterrupt as e:
            print(json.dumps({"raised": True, "result": repr(e.result), "s": time.monotonic() - start}))
        except Exception as e:
            print(json.dumps({"raised": type(e).__name__, "message": str(e)}))
        """ % (call, os.path.join(DATA_DIR, "small_campaign.ini")), tmp_path, 1.0)
    assert said["raised"] is True and said["result"] == "None", said
    assert said["s"] < 6.0, said
    assert os.listdir(tmp_path / "campaign") == []


def test_a_key_set_where_it_has_no_effect_is_a_config_warning(tmp_path):
    """Each entry point that reads settings warns, as the commands print,
    of a key whose value cannot act (sns_ddq_max without limits = sns), and
    of none where it acts or stands at its default."""
    quick = {"features.source": "projection", "experiment.max_frames": 3, "output.rawlog": "false"}
    with pytest.warns(tfservo.ConfigWarning, match=r"\[controller\] sns_ddq_max = '\[2 2 2 90 90 90\]' has no effect "
                                                    r"with limits = soft \(it acts with limits = sns\)"):
        tfservo.run("paper/table1_thresholds.ini", set=dict(quick, **{"controller.sns_ddq_max": "[2 2 2 90 90 90]"}))
    with warnings.catch_warnings():
        warnings.simplefilter("error", tfservo.ConfigWarning)
        tfservo.run("paper/table1_thresholds.ini",
                    set=dict(quick, **{"controller.limits": "sns", "controller.sns_ddq_max": "[2 2 2 90 90 90]"}))
        tfservo.run("paper/table1_thresholds.ini", set=dict(quick, **{"controller.sns_ddq_max": "[1 1 1 180 180 180]"}))
        tfservo.Controller(7, -numpy.ones(7), numpy.ones(7), settings={"limits": "sns", "sns_ddq_max": "[9 9 9 9 9 9 9]"},
                           dq_max=numpy.ones(7))
    with pytest.warns(tfservo.ConfigWarning, match=r"\[kalman\] process_noise = '0\.2' has no effect with "
                                                    r"\[controller\] target_motion = none"):
        tfservo.Controller(6, -numpy.ones(6), numpy.ones(6), settings={"kalman.process_noise": 0.2})
    with warnings.catch_warnings():
        warnings.simplefilter("error", tfservo.ConfigWarning)
        with pytest.raises(tfservo.ConfigWarning):
            tfservo.Session("paper/table1_thresholds.ini", set=dict(quick, **{"controller.alpha": 2}))
    campaign = tmp_path / "inert.ini"
    campaign.write_text("[campaign]\nname = inert\n[random.starts]\nbase = %s\ncount = 3\ncontroller.sns_margin = 0.2\n"
                        "set = [features.source=projection output.rawlog=false output.scene3d=false "
                        "experiment.max_frames=3]\n" % os.path.join(tfservo.share_dir, "ini", "paper",
                                                                    "table1_thresholds.ini"))
    with pytest.warns(tfservo.ConfigWarning, match=r"sns_margin = '0\.2' has no effect with limits = soft .* \(3 runs\)"):
        tfservo.run_campaign(str(campaign), out=str(tmp_path / "out"))
