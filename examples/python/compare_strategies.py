#!/usr/bin/env python3
"""Which joint-limit strategy keeps the gantry inside its limits? A small
paired campaign from Python: every strategy from the same random starts near
the joint limits, then the success rates with their 95 % Wilson intervals,
as a table and as a figure.

    python3 compare_strategies.py [--out DIR] [--count N] [--jobs J]

Writes DIR/strategies.ini (the campaign), the campaign's folder DIR/campaign/
(runs.jsonl, report.md) and DIR/success_rate.png.
"""

import argparse
import os

import matplotlib

matplotlib.use("Agg")  # files only: no display needed
import matplotlib.pyplot as plt  # noqa: E402
import numpy  # noqa: E402

import tfservo  # noqa: E402

# The short name of each strategy, and its group in the campaign: the
# sections draw the same starts (same seed and count), so they are paired.
STRATEGIES = {
    "none": "random.soft controller.secondary=none",
    "thresholds": "random.soft controller.secondary=thresholds",
    "marey": "random.soft controller.secondary=marey",
    "sns": "random.sns",
}


def campaign_text(count, seed):
    base = os.path.join(tfservo.share_dir, "ini", "paper", "table1_thresholds.ini")
    section = "base = %s\ncount = %d\nseed = %d\nstarts = near_limits\n" % (base, count, seed)
    return ("[campaign]\nname = strategies_from_python\nexperiments = []\n"
            "set = [features.source=projection output.images=none experiment.max_frames=1000]\n"
            "run_outputs = summary\n\n"
            "[random.soft]\n" + section + "controller.secondary = none thresholds marey\n\n"
            "[random.sns]\n" + section + "set = [controller.limits=sns controller.secondary=none]\n")


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--out", default="compare_strategies", help="output folder")
    parser.add_argument("--count", type=int, default=100, help="random starts per strategy")
    parser.add_argument("--jobs", type=int, default=2, help="runs at a time")
    args = parser.parse_args()

    os.makedirs(args.out, exist_ok=True)
    ini = os.path.join(args.out, "strategies.ini")
    with open(ini, "w") as f:
        f.write(campaign_text(args.count, seed=1))

    result = tfservo.run_campaign(ini, out=os.path.join(args.out, "campaign"), jobs=args.jobs, quiet=False)
    runs = result.runs()
    solved = {label: runs.solved()[runs["group"] == group] for label, group in STRATEGIES.items()}

    print("%-12s %9s  %s" % ("strategy", "success", "95 % Wilson interval"))
    rates, low, high = [], [], []
    for label in STRATEGIES:
        k, n = int(solved[label].sum()), len(solved[label])
        lo, hi = tfservo.wilson_interval(k, n)
        rates.append(k / n)
        low.append(k / n - lo)
        high.append(hi - k / n)
        print("%-12s %8.1f %%  [%.1f, %.1f] %%" % (label, 100 * k / n, 100 * lo, 100 * hi))
    # Start by start (runs.jsonl is in the order the runs ended): the pairs.
    pair = next(p for p in result.pairs if {p["a"], p["b"]} == {STRATEGIES["marey"], STRATEGIES["sns"]})
    sns_only = pair["a_only_runs"] if pair["a"] == STRATEGIES["sns"] else pair["b_only_runs"]
    print("starts sns solves and marey does not: %d of %d, e.g. %s" %
          (len(sns_only), pair["starts"], ", ".join(run for run, _ in sns_only[:3]) or "none"))

    figure, axes = plt.subplots(figsize=(6, 3.5))
    x = numpy.arange(len(STRATEGIES))
    axes.errorbar(x, 100 * numpy.array(rates), yerr=100 * numpy.array([low, high]), fmt="o", capsize=4)
    axes.set_xticks(x, list(STRATEGIES))
    axes.set_ylabel("success rate (%)")
    axes.set_title("%d paired starts near the joint limits" % args.count)
    axes.grid(axis="y", alpha=0.3)
    figure.tight_layout()
    path = os.path.join(args.out, "success_rate.png")
    figure.savefig(path, dpi=120)
    print("figure:", path)


if __name__ == "__main__":
    main()
