"""examples/python/ as a user runs them: each script ends well, prints its
table and writes its figure (a PNG that is no blank image); the campaign
driven through concurrent.futures writes the local backend's tables."""

import csv
import os
import subprocess
import sys

import pytest

from conftest import DATA_DIR, SOURCE_DIR, command

EXAMPLES = os.path.join(SOURCE_DIR, "examples", "python")


def run_example(name, args, cwd):
    result = subprocess.run([sys.executable, os.path.join(EXAMPLES, name)] + args, cwd=cwd, capture_output=True,
                            text=True, timeout=600)
    assert result.returncode == 0, result.stderr
    return result.stdout


def png_is_drawn(path):
    import matplotlib.image
    image = matplotlib.image.imread(str(path))
    return image.shape[0] > 100 and image.std() > 0.05


def test_compare_strategies(tmp_path):
    out = run_example("compare_strategies.py", ["--count", "40", "--out", "cmp"], tmp_path)
    rates = {line.split()[0]: float(line.split()[1]) for line in out.splitlines()
             if line.split() and line.split()[0] in ("none", "thresholds", "marey", "sns")}
    assert set(rates) == {"none", "thresholds", "marey", "sns"}
    # From starts near the limits (docs/strategies.md): Marey's avoidance
    # beats none, and SNS, which never lets a joint reach its stop, beats all.
    assert rates["none"] < rates["marey"] <= rates["sns"]
    assert rates["sns"] == max(rates.values())
    # Paired: sns's successes less marey's are the starts sns alone solves
    # less those marey alone solves.
    said = next(line for line in out.splitlines() if line.startswith("starts sns solves and marey does not:"))
    sns_only, of = (int(w) for w in said.split(":")[1].split(",")[0].split(" of "))
    assert of == 40 and sns_only >= round(0.4 * (rates["sns"] - rates["marey"]))
    assert png_is_drawn(tmp_path / "cmp" / "success_rate.png")
    assert (tmp_path / "cmp" / "campaign" / "runs.jsonl").exists()


def test_custom_loop(tmp_path):
    out = run_example("custom_loop.py", ["--noise", "1.0", "--out", "loop"], tmp_path)
    assert out.startswith("interrupted after")  # its own stop rule ended it
    assert png_is_drawn(tmp_path / "loop" / "error.png")


def campaign_rows(path):
    """campaign.csv's rows without the wall_time_s column, sorted (the
    runs end in any order)."""
    with open(path, newline="") as f:
        rows = list(csv.reader(f))
    wall = rows[0].index("wall_time_s")
    return rows[0], sorted(row[:wall] + row[wall + 1:] for row in rows[1:])


@pytest.mark.parametrize("campaign", ["small_campaign.ini", "futures_full.ini"])
def test_campaign_futures(tmp_path, campaign):
    """A campaign through concurrent.futures: the local backend's
    campaign.csv, and for a campaign with run folders the same files in
    each, trace.csv byte for byte."""
    ini = os.path.join(DATA_DIR, campaign)
    subprocess.run([command("TFSERVO_CAMPAIGN"), ini, "--out", str(tmp_path / "local"), "-j", "2", "--quiet"],
                   check=True, capture_output=True)
    out = run_example("campaign_futures.py", [ini, "--out", "futures", "--workers", "2"], tmp_path)
    local, futures = tmp_path / "local", tmp_path / "futures"
    header, rows = campaign_rows(local / "campaign.csv")
    assert campaign_rows(futures / "campaign.csv") == (header, rows)
    assert out.splitlines()[0] == "%d runs planned into futures/" % len(rows)
    assert sum(line.startswith("[") for line in out.splitlines()) == len(rows)
    for name in (row[0] for row in rows):
        if (local / name).is_dir():
            assert sorted(os.listdir(futures / name)) == sorted(os.listdir(local / name))
            assert (futures / name / "trace.csv").read_bytes() == (local / name / "trace.csv").read_bytes()
    assert sorted(os.listdir(futures)) == sorted(os.listdir(local))
    for table in ("report.md", "report.html"):
        assert (futures / table).stat().st_size > 0
