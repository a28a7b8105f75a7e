#!/usr/bin/env python3
"""A control loop of one's own: the paper's Table 1 experiment stepped frame
by frame, with pixel noise drawn here (not by tfservo) and a stop rule of
one's own: the median error of the last 25 frames below 1.5 px, where
tfservo's own rule (one frame below [experiment] stop_error_px) would stop
at the first lucky frame of the noise.

    python3 custom_loop.py [--noise PX] [--out DIR]

Prints the run's outcome and writes DIR/error.png, the image error per frame.
"""

import argparse
import os

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy  # noqa: E402

import tfservo  # noqa: E402


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--noise", type=float, default=1.0, help="pixel noise, standard deviation (px)")
    parser.add_argument("--out", default="custom_loop", help="output folder")
    args = parser.parse_args()
    rng = numpy.random.default_rng(2026)

    def noisy(pixels):
        """What the controller reads: the measured pixels plus our noise."""
        return pixels + rng.normal(0.0, args.noise, pixels.shape)

    # tfservo's rule out of the way: no frame's error gets below 0.001 px.
    session = tfservo.Session("paper/table1_thresholds.ini",
                              set={"features.source": "projection", "experiment.stop_error_px": 0.001})
    errors = []
    while session.step(perturb=noisy):
        errors.append(session.err_px)
        if len(errors) >= 25 and numpy.median(errors[-25:]) < 1.5:
            session.stop()  # the next step ends the run, status interrupted
    run = session.finish()

    q = numpy.array(run.summary["q_final"]["mm_deg"])
    print("%s after %d frames: error %.2f px, min limit margin %.3f" % (
        run.status, run.summary["frames"], run.summary["final_err_px"], run.summary["min_limit_margin"]))
    print("final q (mm, deg):", numpy.array2string(q, precision=1))

    os.makedirs(args.out, exist_ok=True)
    figure, axes = plt.subplots(figsize=(6, 3.5))
    axes.semilogy(run.trace["t"], run.trace["err_px"])
    axes.set_xlabel("t (s)")
    axes.set_ylabel("image error (px)")
    axes.set_title("Table 1, thresholds, %.1f px of our own noise" % args.noise)
    figure.tight_layout()
    path = os.path.join(args.out, "error.png")
    figure.savefig(path, dpi=120)
    print("figure:", path)


if __name__ == "__main__":
    main()
