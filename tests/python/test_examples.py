"""examples/python/ as a user runs them: each script ends well, prints its
table and writes its figure (a PNG that is no blank image)."""

import os
import subprocess
import sys

from conftest import SOURCE_DIR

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
