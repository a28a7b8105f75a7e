"""tfservo.run_campaign against tfservo-campaign (the same runs.jsonl but
for wall times), load_runs against the file's lines, and the statistics
against their closed forms."""

import json
import math
import os
import subprocess

import numpy
import pytest

import tfservo
from conftest import DATA_DIR, SOURCE_DIR, command, read_runs_jsonl, run_cli

SMALL = os.path.join(DATA_DIR, "small_campaign.ini")


def without_wall_time(lines):
    return {line["name"]: {k: v for k, v in line.items() if k != "wall_time_s"} for line in lines}


@pytest.fixture(scope="module")
def campaigns(tmp_path_factory):
    root = tmp_path_factory.mktemp("campaigns")
    run_cli([command("TFSERVO_CAMPAIGN"), SMALL, "--out", str(root / "cli"), "-j", "2", "--quiet"])
    calls = []
    result = tfservo.run_campaign(SMALL, out=root / "py", jobs=2,
                                  progress=lambda done, total, name, status: calls.append((done, total, name, status)))
    return root, result, calls


def test_the_same_runs_jsonl_as_tfservo_campaign(campaigns):
    root, result, _ = campaigns
    cli = read_runs_jsonl(root / "cli" / "runs.jsonl")
    py = read_runs_jsonl(root / "py" / "runs.jsonl")
    assert len(py) == len(cli) == 120
    assert without_wall_time(py) == without_wall_time(cli)
    assert sorted(os.listdir(root / "py")) == sorted(os.listdir(root / "cli"))


def test_progress_is_called_once_per_run(campaigns):
    _, _, calls = campaigns
    assert [c[0] for c in calls] == list(range(1, 121))
    assert {c[1] for c in calls} == {120}
    assert len({c[2] for c in calls}) == 120
    assert {c[3] for c in calls} <= {"converged", "joint_limit", "target_lost", "max_frames"}


def test_load_runs_holds_the_lines(campaigns):
    root, result, _ = campaigns
    lines = read_runs_jsonl(root / "py" / "runs.jsonl")
    runs = result.runs()
    assert len(runs) == len(lines)
    by_name = {line["name"]: line for line in lines}
    for i, name in enumerate(runs["name"]):
        line = by_name[name]
        assert runs["status"][i] == line["status"]
        assert runs["frames"][i] == line["frames"]
        assert runs["group"][i] == line["group"]
        assert runs["min_limit_margin"][i] == line["min_limit_margin"]
        assert runs["q_init"][i].tolist() == line["q_init"]["si"]
        assert runs["overrides"][i] == " ".join(line["overrides"])
        assert runs["joints_at_limit"][i] == " ".join(str(j) for j in line["joints_at_limit"])
    assert runs["q_init"].shape == (120, 6)
    assert runs.to_array()["frames"].tolist() == runs["frames"].tolist()


def test_to_pandas(campaigns):
    pandas = pytest.importorskip("pandas")
    root, result, _ = campaigns
    frame = result.runs().to_pandas()
    assert isinstance(frame, pandas.DataFrame)
    assert len(frame) == 120 and "q_init6" in frame.columns
    assert frame.groupby("group").size().tolist() == [40, 40, 40]


def wilson(k, n, z=1.959963984540054):
    p = k / n
    centre = p + z * z / (2 * n)
    half = z * math.sqrt(p * (1 - p) / n + z * z / (4 * n * n))
    return (centre - half) / (1 + z * z / n), (centre + half) / (1 + z * z / n)


def test_group_statistics_from_the_records(campaigns):
    root, result, _ = campaigns
    runs = result.runs()
    assert [g["group"] for g in result.groups] == sorted(set(runs["group"]), key=list(runs["group"]).index)
    for g in result.groups:
        mine = runs["group"] == g["group"]
        solved = runs.solved() & mine
        assert g["runs"] == mine.sum() == 40
        assert g["successes"] == solved.sum()
        assert g["success_rate"] == pytest.approx(solved.sum() / g["finished"])
        assert g["success_interval"] == pytest.approx(wilson(int(solved.sum()), g["finished"]), abs=1e-12)
        frames = runs["frames"][mine & (runs["status"] == "converged")]
        assert g["frames_median"] == pytest.approx(numpy.quantile(frames, 0.5))
        assert g["frames_p90"] == pytest.approx(numpy.quantile(frames, 0.9))
        assert sum(g["statuses"].values()) == 40
    # repr: NaN (no task scale) is equal to itself there.
    assert repr(tfservo.campaign_statistics(SMALL, out=root / "py")) == repr(result.groups)
    # The report's table says the same.
    report = (root / "py" / "report.md").read_text()
    for g in result.groups:
        assert "%.1f %%" % (100 * g["success_rate"]) in report


def test_paired_comparisons_from_the_records(campaigns):
    root, result, _ = campaigns
    runs = result.runs()
    solved = runs.solved()
    groups = [g["group"] for g in result.groups]
    # A group's starts in its runs' order (names end in the start's number);
    # two groups' runs of one start begin from the same q_init.
    members = {g: sorted((i for i in range(len(runs)) if runs["group"][i] == g), key=lambda i: runs["name"][i])
               for g in groups}
    assert [(p["a"], p["b"]) for p in result.pairs] == [(a, b) for k, a in enumerate(groups) for b in groups[k + 1:]]
    for p in result.pairs:
        a, b = members[p["a"]], members[p["b"]]
        b_of_start = {tuple(runs["q_init"][j]): j for j in b}
        starts = [(i, b_of_start[tuple(runs["q_init"][i])]) for i in a]
        assert p["starts"] == len(starts) == 40
        for side, one, other in (("a", 0, 1), ("b", 1, 0)):
            only = [s for s, pair in enumerate(starts) if solved[pair[one]] and not solved[pair[other]]]
            assert p[side + "_only_starts"] == only
            assert p[side + "_only_runs"] == [(runs["name"][starts[s][0]], runs["name"][starts[s][1]]) for s in only]
        assert (p["a_not_b"], p["b_not_a"]) == (len(p["a_only_starts"]), len(p["b_only_starts"]))
    assert sum(p["a_not_b"] + p["b_not_a"] for p in result.pairs) > 0  # the methods differ on these starts
    assert repr(tfservo.paired_comparisons(SMALL, out=root / "py")) == repr(result.pairs)
    report = (root / "py" / "report.md").read_text()
    for p in result.pairs:
        assert "| %s | %s | %d | %d | %d |" % (p["a"], p["b"], p["starts"], p["a_not_b"], p["b_not_a"]) in report


@pytest.mark.parametrize("k, n", [(0, 1), (1, 1), (3, 10), (57, 100), (990, 1000)])
def test_wilson_interval_closed_form(k, n):
    assert tfservo.wilson_interval(k, n) == pytest.approx(wilson(k, n), abs=1e-15)
    assert tfservo.wilson_interval(k, n, z=1.0) == pytest.approx(wilson(k, n, 1.0), abs=1e-15)
    with pytest.raises(ValueError):
        tfservo.wilson_interval(2, 1)


@pytest.mark.parametrize("z", [-1.0, 0.0, -0.0, float("nan"), float("inf"), -float("inf")])
def test_wilson_interval_refuses_a_quantile_that_is_no_interval(z):
    # Before: z = -1 gave lower > upper, z = inf (nan, nan).
    with pytest.raises(ValueError, match="z: expected a finite normal quantile > 0"):
        tfservo.wilson_interval(3, 10, z=z)


def test_an_exception_in_progress_stops_the_campaign(tmp_path):
    def progress(done, total, name, status):
        if done == 5:
            raise RuntimeError("enough")

    with pytest.raises(RuntimeError, match="enough"):
        tfservo.run_campaign(SMALL, out=tmp_path, jobs=2, progress=progress)
    lines = read_runs_jsonl(tmp_path / "runs.jsonl")
    assert 5 <= len(lines) < 120
    # What it recorded is there to resume from.
    result = tfservo.run_campaign(SMALL, out=tmp_path, jobs=2, resume=True)
    assert len(read_runs_jsonl(tmp_path / "runs.jsonl")) == 120
    assert sum(g["runs"] for g in result.groups) == 120


def test_bad_campaign_input(tmp_path):
    with pytest.raises(tfservo.ConfigError) as e:
        tfservo.run_campaign(SMALL, out=tmp_path, set={"random.near_limits.count": "many"})
    assert (e.value.section, e.value.key) == ("random.near_limits", "count")
    assert e.value.file.endswith("small_campaign.ini")
    with pytest.raises(tfservo.ConfigError, match="jobs"):
        tfservo.run_campaign(SMALL, out=tmp_path, jobs=0)
    with pytest.raises(tfservo.ConfigError, match="runs.jsonl"):
        tfservo.load_runs(tmp_path)
    assert not (tmp_path / "runs.jsonl").exists()


def test_load_runs_reads_any_json_line_and_skips_torn_ones(tmp_path):
    """Lines RunStore would not write still read as JSON says (an escape,
    other spacing, unknown members); a torn line is skipped; a later line of
    the same name replaces the earlier one in its place."""
    lines = [
        {"name": "a", "status": "converged", "frames": 10, "min_limit_margin": 0.1, "q_init": {"si": [1, 2]}},
        {"name": "b", "status": "error", "error": "bad \"quote\" \u00e9\n", "frames": 0, "extra": {"x": [1, {}]}},
        {"name": "a", "status": "max_frames", "frames": 20, "final_err_px": None, "q_init": {"mm_deg": [], "si": [3, 4]}},
    ]
    text = "\n".join(json.dumps(l, indent=None, separators=(",", ":") if i else (", ", ": "))
                     for i, l in enumerate(lines))
    (tmp_path / "runs.jsonl").write_text(text.replace('"frames":0', '"frames" : 0') + '\n{"name": "c", "stat')
    with pytest.warns(RuntimeWarning, match=r"runs.jsonl: line 4 not a run's record"):
        runs = tfservo.load_runs(tmp_path)
    assert runs["name"].tolist() == ["a", "b"]
    assert runs["status"].tolist() == ["max_frames", "error"]
    assert runs["frames"].tolist() == [20, 0]
    assert runs["error"].tolist() == ["", "bad \"quote\" \u00e9\n"]
    assert numpy.isnan(runs["final_err_px"]).all()
    assert runs["q_init"][0].tolist() == [3, 4] and numpy.isnan(runs["q_init"][1]).all()


def test_a_shipped_campaign_is_found_by_its_path_under_ini(tmp_path):
    result = tfservo.run_campaign("campaigns/methods.ini", out=tmp_path, jobs=2)
    # A sweep is one group: its 12 runs, each in its own folder.
    assert [(g["group"], g["runs"], g["finished"]) for g in result.groups] == [("sweep.methods", 12, 12)]
    assert len([d for d in tmp_path.iterdir() if (d / "summary.json").exists()]) == 12
    assert (tmp_path / "report.md").exists()
    assert repr(tfservo.campaign_statistics("campaigns/methods.ini", out=tmp_path)) == repr(result.groups)


def test_load_runs_warns_of_values_out_of_range_naming_file_and_line(tmp_path):
    """Before: frames 1e30 read as -9223372036854775808, a joint 1e30 as
    another number, a bad line dropped in silence."""
    lines = ['{"name": "a", "status": "converged", "frames": 12, "joints_at_limit": [2]}',
             'not json at all',
             '{"name": "b", "status": "converged", "frames": 1e30, "joints_at_limit": [1e30, 3]}',
             '{"name": "c", "status": "converged", "frames": 2.5}',
             '{"name": "d", "status": "converged", "frames": -1, "joints_at_limit": [8]}',
             '{"name": "e", "frames": "many"}']
    (tmp_path / "runs.jsonl").write_text("\n".join(lines) + "\n")
    with pytest.warns(RuntimeWarning) as caught:
        runs = tfservo.load_runs(tmp_path)
    said = [str(w.message) for w in caught]
    file = str(tmp_path / "runs.jsonl")
    assert any(m.startswith("tfservo.load_runs: " + file + ": line 3: run b: frames = 1e+30 is no count") and
               "joints_at_limit holds 1e+30" in m for m in said), said
    assert any(file + ": line 4: run c: frames = 2.5 is no count" in m for m in said), said
    assert any(file + ": line 5: run d: frames = -1 is no count" in m and "holds 8" in m for m in said), said
    assert any(file + ": line 6: run e: frames is no number" in m for m in said), said
    assert any(file + ": line 2 not a run's record" in m for m in said), said
    assert runs["name"].tolist() == ["a", "b", "c", "d", "e"]
    assert runs["frames"].tolist() == [12, -1, -1, -1, -1]
    assert runs["joints_at_limit"].tolist() == ["2", "3", "", "", ""]


def test_load_runs_of_a_file_without_a_record_is_an_error(tmp_path):
    # Before: random bytes read as 0 runs, no word said.
    rng = numpy.random.default_rng(5)
    (tmp_path / "runs.jsonl").write_bytes(rng.integers(0, 256, 20000, dtype=numpy.uint8).tobytes())
    with pytest.raises(tfservo.ConfigError, match="none of its .* lines is one") as e:
        tfservo.load_runs(tmp_path)
    assert e.value.file == str(tmp_path / "runs.jsonl")
    # An empty file holds no run, and says nothing wrong.
    (tmp_path / "runs.jsonl").write_text("")
    assert len(tfservo.load_runs(tmp_path)) == 0


def test_statistics_of_a_folder_that_is_not_the_campaigns_are_refused(campaigns, tmp_path):
    """Before: every run not_run, no error."""
    root, _, _ = campaigns
    with pytest.raises(tfservo.ConfigError, match="no such folder") as e:
        tfservo.campaign_statistics(SMALL, out=tmp_path / "missing")
    assert e.value.file == str(tmp_path / "missing")
    with pytest.raises(tfservo.ConfigError, match=r"holds the \.tfservo-plan\.json") as e:
        tfservo.paired_comparisons(SMALL, out=tmp_path)
    assert e.value.file == str(tmp_path)
    # The folder of this campaign with other runs planned (another count, another method).
    for change in ({"random.near_limits.count": 30}, {"random.near_limits.controller.secondary": "none marey"}):
        with pytest.raises(tfservo.ConfigError, match="not this campaign's folder, or the file changed") as e:
            tfservo.campaign_statistics(SMALL, out=root / "py", set=change)
        assert e.value.file == str(root / "py" / ".tfservo-plan.json")
    # Another campaign's folder.
    with pytest.raises(tfservo.ConfigError, match="not this campaign's folder"):
        tfservo.campaign_statistics("campaigns/methods.ini", out=root / "py")


def test_a_run_inside_a_progress_callback_into_the_campaigns_folder_is_refused(tmp_path):
    """Before: accepted, and when that run's lock file closed the campaign's
    lock went with it: an outside tfservo-run into the folder was then accepted."""
    out = tmp_path / "campaign"
    base = os.path.join(SOURCE_DIR, "ini", "paper", "table1_none.ini")
    seen = []

    def progress(done, total, name, status):
        if done != 1:
            return
        try:
            tfservo.run(base, set={"features.source": "projection"}, out=out)
            seen.append("accepted")
        except tfservo.ConfigError as e:
            seen.append(str(e))
        outside = subprocess.run([command("TFSERVO_RUN"), base, "--quiet", "--set", "features.source=projection",
                                  "--out", str(out)], capture_output=True, text=True)
        seen.append((outside.returncode, outside.stderr))

    result = tfservo.run_campaign(SMALL, out=out, progress=progress,
                                  set={"random.near_limits.count": 2, "campaign.set": "[features.source=projection "
                                       "output.images=none experiment.max_frames=20]"})
    holds = "process %d holds" % os.getpid()
    assert holds in seen[0], seen
    assert seen[1][0] == 2 and holds in seen[1][1], seen
    assert sum(g["runs"] for g in result.groups) == 6 == len(read_runs_jsonl(out / "runs.jsonl"))


def test_plan_campaign_lists_what_tfservo_campaign_runs(campaigns):
    """Each planned run as the local backend records it: name, group,
    overrides and configuration hash of its runs.jsonl line."""
    root, _, _ = campaigns
    lines = {line["name"]: line for line in read_runs_jsonl(root / "cli" / "runs.jsonl")}
    plan = tfservo.plan_campaign(SMALL)
    assert len(plan) == len(lines) == 120
    assert len({run.name for run in plan}) == 120
    for run in plan:
        line = lines[run.name]
        # runs.jsonl leaves out the name, which the run's overrides set last.
        assert run.overrides[-1] == "experiment.name=" + run.name
        assert (run.group, run.overrides[:-1], run.config_hash) == (line["group"], line["overrides"], line["config"])
        assert run.section == "random.near_limits" and run.error is None and not run.done
    # A bad value of a sweep fails its runs, not the plan: their error, no hash.
    swept = tfservo.plan_campaign(os.path.join(DATA_DIR, "futures_full.ini"),
                                  set={"sweep.methods.controller.rho": "0.1 7"})
    bad = [run for run in swept if "controller.rho=7" in run.overrides]
    assert len(bad) == 2 and len(swept) == 4
    assert all("rho = '7': expected a number in (0, 0.5)" in run.error and run.config_hash == "" for run in bad)
    assert all(run.error is None and len(run.config_hash) == 16 for run in swept if run not in bad)


def test_run_planned_writes_what_the_local_backend_writes(campaigns, tmp_path):
    root, _, _ = campaigns
    lines = {line["name"]: line for line in read_runs_jsonl(root / "cli" / "runs.jsonl")}
    plan = tfservo.plan_campaign(SMALL, out=tmp_path)
    chosen = [plan[0].name, plan[41].name, plan[119].name]
    records = [tfservo.run_planned(SMALL, name, out=tmp_path) for name in chosen]
    written = read_runs_jsonl(tmp_path / "runs.jsonl")
    assert [line["name"] for line in written] == chosen
    assert without_wall_time(written) == without_wall_time(lines[name] for name in chosen)
    assert records == written
    # The tables from the records: the runs not run yet are not_run.
    result = tfservo.write_reports(tmp_path)
    assert sum(g["runs"] for g in result.groups) == 120
    assert sum(g["statuses"].get("not_run", 0) for g in result.groups) == 117
    with open(tmp_path / "campaign.csv") as f:
        assert len(f.readlines()) == 121
    # With resume, the runs recorded are done; without it the log starts again.
    done = [run.name for run in tfservo.plan_campaign(SMALL, out=tmp_path, resume=True) if run.done]
    assert sorted(done) == sorted(chosen)
    assert not any(run.done for run in tfservo.plan_campaign(SMALL, out=tmp_path))
    assert read_runs_jsonl(tmp_path / "runs.jsonl") == []


def test_run_planned_of_a_full_campaign_writes_the_runs_folder(tmp_path):
    full = os.path.join(DATA_DIR, "futures_full.ini")
    run_cli([command("TFSERVO_CAMPAIGN"), full, "--out", str(tmp_path / "cli"), "-j", "2", "--quiet"])
    name = tfservo.plan_campaign(full, out=tmp_path / "py")[1].name
    record = tfservo.run_planned(full, name, out=tmp_path / "py")
    assert sorted(os.listdir(tmp_path / "py" / name)) == sorted(os.listdir(tmp_path / "cli" / name))
    assert (tmp_path / "py" / name / "trace.csv").read_bytes() == (tmp_path / "cli" / name / "trace.csv").read_bytes()
    cli = json.loads((tmp_path / "cli" / name / "summary.json").read_text())
    assert (record["status"], record["frames"], record["final_err_px"]) == (cli["status"], cli["frames"],
                                                                             cli["final_err_px"])


def test_run_planned_and_backends_refuse_bad_input(tmp_path):
    with pytest.raises(tfservo.ConfigError, match=r"expected the name of a run of campaign python_small "
                                                  r"\(did you mean near_limits-001-001\?\)") as e:
        tfservo.run_planned(SMALL, "near_limit-001-001", out=tmp_path)
    assert e.value.found == "near_limit-001-001"
    assert tfservo.backends() == ["local", "workers", "slurm"]
    with pytest.raises(tfservo.ConfigError, match=r"--backend: 'pbs': expected one of local\|workers\|slurm"):
        tfservo.run_campaign(SMALL, out=tmp_path / "a", backend="pbs")
    with pytest.raises(tfservo.ConfigError, match="--wait: expected with --backend slurm only"):
        tfservo.run_campaign(SMALL, out=tmp_path / "b", options={"wait": True})
    with pytest.raises(tfservo.ConfigError, match="--backend: 'workers': expected a campaign with run_outputs"):
        tfservo.run_campaign(os.path.join(DATA_DIR, "futures_full.ini"), out=tmp_path / "c", backend="workers")
    assert not any((tmp_path / d).exists() for d in "abc")
    with pytest.raises(tfservo.ConfigError, match="no such folder"):
        tfservo.write_reports(tmp_path / "d")


def test_the_workers_backend_writes_the_local_backends_records(campaigns, tmp_path):
    root, _, _ = campaigns
    result = tfservo.run_campaign(SMALL, out=tmp_path, jobs=2, backend="workers")
    assert result.submission is None
    assert without_wall_time(read_runs_jsonl(tmp_path / "runs.jsonl")) == \
        without_wall_time(read_runs_jsonl(root / "cli" / "runs.jsonl"))
