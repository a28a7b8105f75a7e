#!/usr/bin/env python3
"""The Python package's costs, each beside its C++ figure measured in the
same run (docs/performance.md, "From Python"):

1. a controller step called from Python, against tfservo-bench's
   BM_ControllerStep/point (the same settings: current interaction, true
   depth, thresholds, singularity_K 0.0005);
2. tfservo.run against tfservo-run for the same experiment, process start
   excluded (tfservo-run --version's time taken off), medians of --repeat;
3. load_runs of an 80,000-run runs.jsonl (the lines of a real campaign,
   renamed), against reading the same file with json.loads line by line.

    PYTHONPATH=build/python python3 tests/bench/bench_python.py \\
        --bench build/tests/bench/tfservo-bench --run build/apps/tfservo-run/tfservo-run
--quick: a short run of each, for ctest's "bench" label (figures not meant).
"""

import argparse
import json
import os
import statistics
import subprocess
import sys
import tempfile
import time

import numpy

import tfservo


def controller_step_us(steps):
    robot = tfservo.Robot()
    k = robot.kinematics(robot.q_init)
    c = tfservo.Controller(6, robot.q_min, robot.q_max, settings={
        "interaction": "current", "depth_source": "true", "secondary": "thresholds", "singularity_K": 0.0005})
    c.reset(robot.q_init)
    features, desired, q, J = numpy.array([0.2, -0.1]), numpy.zeros(2), robot.q_init, k.J
    best = float("inf")
    for _ in range(5):
        start = time.perf_counter()
        for i in range(steps):
            c.step(features, desired, J, q, depth=1.0, t=0.04 * i)
        best = min(best, (time.perf_counter() - start) / steps * 1e6)
    return best


def cpp_step_us(bench):
    with tempfile.TemporaryDirectory() as tmp:
        path = os.path.join(tmp, "step.json")
        subprocess.run([bench, "--benchmark_filter=^BM_ControllerStep/point$", "--benchmark_out=" + path,
                        "--benchmark_out_format=json", "--benchmark_repetitions=5",
                        "--benchmark_report_aggregates_only=true"], capture_output=True, check=True)
        with open(path) as f:
            results = json.load(f)["benchmarks"]
    for b in results:
        if b["name"].endswith("_median"):
            return b["real_time"] / 1000 if b["time_unit"] == "ns" else b["real_time"]
    raise SystemExit("bench_python: no BM_ControllerStep/point median")


def timed(args):
    start = time.perf_counter()
    subprocess.run(args, check=True, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    return time.perf_counter() - start


def run_times(run, ini, overrides, repeat):
    sets = sum((["--set", o] for o in overrides), [])
    with tempfile.TemporaryDirectory() as tmp:
        start_s = statistics.median(timed([run, "--version"]) for _ in range(repeat))
        cli = statistics.median(
            timed([run, ini, "--quiet", "--out", os.path.join(tmp, "cli")] + sets) for _ in range(repeat)) - start_s
        py = []
        for _ in range(repeat):
            t = time.perf_counter()
            tfservo.run(ini, set=overrides, out=os.path.join(tmp, "py"))
            py.append(time.perf_counter() - t)
    return cli, statistics.median(py)


def runs_jsonl(path, count):
    """`count` lines of a real campaign's runs.jsonl, names made unique."""
    with tempfile.TemporaryDirectory() as tmp:
        ini = os.path.join(os.path.dirname(__file__), "..", "python", "data", "small_campaign.ini")
        tfservo.run_campaign(ini, out=tmp, jobs=2)
        lines = [json.loads(line) for line in open(os.path.join(tmp, "runs.jsonl"))]
    with open(path, "w") as f:
        for i in range(count):
            line = dict(lines[i % len(lines)])
            line["name"] = "%s-%06d" % (line["name"], i)
            f.write(json.dumps(line) + "\n")


def main():
    parser = argparse.ArgumentParser(description="the Python package's costs")
    parser.add_argument("--bench", required=True, help="tfservo-bench")
    parser.add_argument("--run", required=True, help="tfservo-run")
    parser.add_argument("--quick", action="store_true", help="a short run of each (ctest)")
    args = parser.parse_args()
    steps, repeat, count = (2000, 1, 2000) if args.quick else (200000, 5, 80000)

    py_step, cpp_step = controller_step_us(steps), cpp_step_us(args.bench)
    print("controller step: Python %.2f us, C++ %.3f us (binding %.2f us)" % (py_step, cpp_step, py_step - cpp_step))

    for ini, overrides in [("paper/table1_thresholds.ini", []),
                           ("paper/table1_thresholds.ini", ["features.source=projection", "output.rawlog=false"])]:
        cli, py = run_times(args.run, ini, overrides, repeat)
        print("run %s %s: tfservo.run %.3f s, tfservo-run %.3f s (process start excluded): %+.1f %%" % (
            ini, " ".join(overrides) or "(images)", py, cli, 100 * (py / cli - 1)))

    with tempfile.TemporaryDirectory() as tmp:
        runs_jsonl(os.path.join(tmp, "runs.jsonl"), count)
        size = os.path.getsize(os.path.join(tmp, "runs.jsonl"))
        t = time.perf_counter()
        runs = tfservo.load_runs(tmp)
        load = time.perf_counter() - t
        t = time.perf_counter()
        parsed = [json.loads(line) for line in open(os.path.join(tmp, "runs.jsonl"))]
        plain = time.perf_counter() - t
        assert len(runs) == len(parsed) == count
    print("load_runs: %d runs (%.1f MB) in %.3f s; json.loads line by line %.3f s" % (
        count, size / 1e6, load, plain))


if __name__ == "__main__":
    sys.exit(main())
