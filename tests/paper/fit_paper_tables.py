#!/usr/bin/env python3
"""Locate the paper's targets and fit its unknown gains to Tables 1 and 2.

Marchand, Chaumette and Rizzo (1996) print the start and the final joint
positions of their point experiments (Table 1: three avoidance methods from
one start; Table 2: thresholds plus singularity avoidance from another) but
neither where the target was nor lambda, beta (Table 1), alpha or the
velocity limits. This script recovers them with tfservo's own model and
runs, in two parts (docs/paper.md describes the method and its results):

1. Geometry (tfservo-gantry, the Simbody Afma6 model): the optical axis of
   the camera at each printed final position. The point task ends with the
   target on the optical axis, so the axes of the two unclamped Table 1
   rows (position and velocity spec.) meet at the target: their closest
   points, the gap between them, the depths, where that point is seen from
   the start; the thresholds row's q4 scanned over its whole range (the
   printed 127 deg misses the point); Table 2's final axis, on which its
   target lies at an unknown distance.

2. Least squares (tfservo-campaign sweeps, features by exact projection):
   every combination of the unknowns on a grid, each run from the paper's
   start to its 1-pixel stop; the residual of a run is
       r = sum_j ((q_j - q_paper_j) / tol_j)^2
   with tol = 30 mm and 5 deg for Table 1 (the thresholds row's q4 left
   out), 50 mm and 10 deg for Table 2: each joint in units of the accuracy
   the reproduction aims at. lambda is shared by every run (the paper's
   experiments differ only by their secondary task); beta belongs to each
   method, alpha to the velocity specification, the distance of the target
   along its final optical axis to Table 2, and the depth of Table 1's
   target along the two final axes (the direction in which two axes 4 deg
   apart locate their meeting point worst) to all of Table 1. The final
   position is not a smooth function of the gains (a run stops at the
   first frame under 1 pixel, so a small change can move that frame by a
   thousand), which is why this is a grid search and not a gradient
   descent. A second, finer grid around the best coarse value of each
   method's gains refines it. A run that does not converge is not a
   candidate.

Output (--out DIR): geometry.json, fit.json, fit.md (the tables of
docs/paper.md) and the campaigns' run folders. --check compares the fitted
values with those of ini/paper/ and exits 1 if they differ.

  fit_paper_tables.py --bin BUILD_DIR/apps --src SOURCE_DIR --out DIR [-j N] [--check]

Python 3 standard library only. The campaigns run niced (nice -n 10).
"""

import argparse
import itertools
import json
import math
import os
import re
import subprocess
import sys

# The paper's Tables 1 and 2 (mm mm mm deg deg deg), as printed.
TABLE1_START = [740, -241, -495, 22, 3, -45]
TABLE1_FINAL = {
    "position": [244, -110, -90, 0, 19, -41],
    "velocity": [135, -84, -35, 0, 22, -38],
    "thresholds": [601, -241, -396, 127, 8, -42],
}
TABLE2_START = [741, 634, 170, -145, 90, 83]
TABLE2_FINAL = [601, 501, 171, -121, 101, 52]
THRESHOLDS_Q4 = 3  # the misprinted entry: its index, left out of the residual

# Tolerances of the aim, per joint (mm, deg).
TOL_TABLE1 = [30, 30, 30, 5, 5, 5]
TOL_TABLE2 = [50, 50, 50, 10, 10, 10]

# The grids. The shared unknowns: lambda, the depth the controller assumes
# (the paper states 2 m; docs/paper.md says why it is fitted too), the
# depth of Table 1's target along the final axes (m from the closest
# points) and the distance of Table 2's target along its final axis.
GRID = {
    "lambda": [0.25, 0.5, 1.0, 2.0],
    "depth_m": [2, 3, 3.5, 4, 4.5, 5, 6, 8, 10, 20, 2000],
    "table1_target_m": [-0.1, 0.0, 0.1, 0.2],
    "table2_distance_m": [0.4, 0.5, 0.6, 0.7, 0.8, 0.9, 1.0, 1.2, 1.4],
    "position.beta": [0.02, 0.04, 0.06, 0.08, 0.1, 0.12, 0.15, 0.2, 0.25, 0.3, 0.4, 0.5],
    "velocity.beta": [0.05, 0.1, 0.2, 0.3, 0.4, 0.6, 0.8, 1.2, 1.6],
    "velocity.alpha": [0.05, 0.1, 0.2, 0.4, 0.8, 1.6, 3.2],
    "thresholds.beta": [0.1, 0.2, 0.3, 0.4, 0.6, 0.8, 1.2, 1.6, 2.4, 3.2],
}
STATED_DEPTH_M = 2.0
LAMBDA_TIE = 0.01
# "Converges in fewer frames": by 10 % at least, so that image noise does
# not swap two runs.
FRAMES_MARGIN = 0.9
# The coarse stage runs at this lambda; the second stage varies lambda with
# the other shared unknowns at their optimum.
COARSE_LAMBDA = 0.5
# The refinement: each of a method's gains times these factors, around its
# optimum (the shared unknowns fixed at theirs).
REFINE_FACTORS = [0.8, 0.85, 0.9, 0.95, 1.0, 1.05, 1.1, 1.15, 1.25]
REFINE_DISTANCE_STEP_M = 0.025

# Orientation of the targets (yaw pitch roll, deg, base frame): Table 1's
# faces the camera along the mean of the final axes, Table 2's is parallel
# to the camera at the printed final position; neither matters to the point
# feature, only to the rendered tag, which must be read from the front.
TABLE1_TARGET_YPR = [-4, -42, 13]


def mm_deg_to_si(q):
    return [q[0] / 1000, q[1] / 1000, q[2] / 1000] + [math.radians(v) for v in q[3:]]


def sub(a, b):
    return [x - y for x, y in zip(a, b)]


def add(a, b):
    return [x + y for x, y in zip(a, b)]


def scale(s, a):
    return [s * x for x in a]


def dot(a, b):
    return sum(x * y for x, y in zip(a, b))


def norm(a):
    return math.sqrt(dot(a, a))


def unit(a):
    return scale(1 / norm(a), a)


class Gantry:
    """fMc of the project's Afma6 model, through tfservo-gantry --q."""

    def __init__(self, exe, robot_ini):
        self.exe, self.ini, self.cache = exe, robot_ini, {}

    def pose(self, q_mm_deg):
        key = tuple(q_mm_deg)
        if key not in self.cache:
            q = mm_deg_to_si(q_mm_deg)
            arg = "[" + " ".join(repr(v) for v in q[:3]) + " " + " ".join(repr(v) for v in q_mm_deg[3:]) + "]"
            out = subprocess.run([self.exe, self.ini, "--q", arg], capture_output=True, text=True, check=True).stdout
            lines = out.splitlines()
            i = next(k for k, l in enumerate(lines) if l.startswith("fMc ="))
            m = [[float(x) for x in lines[i + 1 + r].split()] for r in range(3)]
            ypr = [float(x) for x in re.search(r"yaw pitch roll = (\S+) (\S+) (\S+) deg", out).groups()]
            self.cache[key] = ([[m[r][c] for c in range(3)] for r in range(3)], [m[r][3] for r in range(3)], ypr)
        return self.cache[key]

    def axis(self, q):
        """Camera centre and optical axis (camera z) in the base frame."""
        R, t, _ = self.pose(q)
        return t, [R[0][2], R[1][2], R[2][2]]

    def seen(self, q, p, f=800.0, cx=320.0, cy=240.0):
        """Pixel (u, v) and depth Z of the base-frame point p from pose q
        (the experiments' 640x480 camera, f = 800 px)."""
        R, t, _ = self.pose(q)
        v = sub(p, t)
        X = [sum(R[r][c] * v[r] for r in range(3)) for c in range(3)]
        return cx + f * X[0] / X[2], cy + f * X[1] / X[2], X[2]


def distance_to_line(p, c, d):
    v = sub(p, c)
    return norm(sub(v, scale(dot(v, d), d)))


def closest_points(c1, d1, c2, d2):
    """Closest points of two lines and their parameters along each."""
    w = sub(c1, c2)
    a, b, c, d, e = dot(d1, d1), dot(d1, d2), dot(d2, d2), dot(d1, w), dot(d2, w)
    den = a * c - b * b
    s, u = (b * e - c * d) / den, (a * e - b * d) / den
    return add(c1, scale(s, d1)), add(c2, scale(u, d2)), s, u


def geometry(gantry):
    g = {}
    (cp, dp), (cv, dv) = gantry.axis(TABLE1_FINAL["position"]), gantry.axis(TABLE1_FINAL["velocity"])
    a, b, s, u = closest_points(cp, dp, cv, dv)
    target = scale(0.5, add(a, b))
    g["table1"] = {
        "axis_position": {"centre_m": cp, "direction": dp},
        "axis_velocity": {"centre_m": cv, "direction": dv},
        "axes_angle_deg": math.degrees(math.acos(dot(dp, dv))),
        "closest_point_position_m": a,
        "closest_point_velocity_m": b,
        "gap_m": norm(sub(a, b)),
        "depth_position_m": s,
        "depth_velocity_m": u,
        "target_m": target,
        "seen_from_start_px_depth": gantry.seen(TABLE1_START, target),
        "distance_from_start_m": norm(sub(target, gantry.axis(TABLE1_START)[0])),
        # The direction of the depth unknown: along the two axes.
        "depth_direction": unit(add(dp, dv)),
    }
    # The thresholds row: the distance of its optical axis from the target and
    # where it sees the target, as printed and with q4 scanned over its range.
    row = list(TABLE1_FINAL["thresholds"])
    c, d = gantry.axis(row)
    printed = {"q4_deg": row[3], "axis_distance_m": distance_to_line(target, c, d), "seen_px_depth": gantry.seen(row, target)}
    # The whole range in 10 deg steps, then 1 deg, then 0.1 deg around the
    # best (tfservo-gantry is one process per pose).
    def closest(q4s):
        return min((distance_to_line(target, *gantry.axis(row[:3] + [q4] + row[4:])), q4) for q4 in q4s)

    _, q4 = closest(range(-170, 161, 10))
    _, q4 = closest([q4 + k for k in range(-10, 11) if -171 <= q4 + k <= 162])
    dist, q4 = closest([round(q4 + k / 10, 1) for k in range(-10, 11)])
    r = row[:3] + [q4] + row[4:]
    u_px, v_px, z = gantry.seen(r, target)
    g["thresholds_q4"] = {
        "printed": printed,
        "best_q4_deg": q4,
        "best_axis_distance_m": dist,
        "best_seen_px_depth": [u_px, v_px, z],
        "best_offset_from_centre_px": math.hypot(u_px - 320, v_px - 240),
        "at_q4_minus_1": gantry.seen(row[:3] + [-1] + row[4:], target),
    }
    # Table 2: its final axis, the Table 1 target's distance from it, and the
    # target's image from the Table 2 start at a few distances.
    c2, d2 = gantry.axis(TABLE2_FINAL)
    g["table2"] = {
        "axis": {"centre_m": c2, "direction": d2},
        "final_camera_ypr_deg": gantry.pose(TABLE2_FINAL)[2],
        "table1_target_distance_m": distance_to_line(target, c2, d2),
        "seen_from_start": {
            str(L): gantry.seen(TABLE2_START, add(c2, scale(L, d2))) for L in (0.6, 0.8, 1.0, 1.2)
        },
    }
    return g


def table1_pose(g, depth):
    p = add(g["table1"]["target_m"], scale(depth, g["table1"]["depth_direction"]))
    return "[" + " ".join("%.4f" % v for v in p) + " " + " ".join("%g" % v for v in TABLE1_TARGET_YPR) + "]"


def table2_pose(g, distance):
    c, d = g["table2"]["axis"]["centre_m"], g["table2"]["axis"]["direction"]
    p = add(c, scale(distance, d))
    ypr = [round(v) for v in g["table2"]["final_camera_ypr_deg"]]
    return "[" + " ".join("%.4f" % v for v in p) + " " + " ".join("%d" % v for v in ypr) + "]"


# The runs of the fit: experiment file, table, own unknowns (grid key -> INI
# key), and role: "fit" (its final position against the table) or
# "fails" (the paper: without avoidance the task cannot be achieved, so a
# set of shared unknowns under which this run converges is rejected).
RUNS = {
    "position": ("table1_position.ini", 1, {"position.beta": "controller.beta"}, "fit"),
    "velocity": ("table1_velocity.ini", 1, {"velocity.beta": "controller.beta", "velocity.alpha": "controller.alpha"}, "fit"),
    "thresholds": ("table1_thresholds.ini", 1, {"thresholds.beta": "controller.beta"}, "fit"),
    "table1_none": ("table1_none.ini", 1, {}, "fails"),
    "table2": ("table2_thresholds_singularity.ini", 2, {}, "fit"),
    "table2_none": ("table2_none.ini", 2, {}, "fails"),
}
FIT = [m for m, r in RUNS.items() if r[3] == "fit"]


def residual(method, q):
    """The weighted residual of one run and its per-joint differences."""
    paper = TABLE2_FINAL if method == "table2" else TABLE1_FINAL[method]
    tol = TOL_TABLE2 if method == "table2" else TOL_TABLE1
    diff = [a - b for a, b in zip(q, paper)]
    r = sum((d / t) ** 2 for j, (d, t) in enumerate(zip(diff, tol)) if not (method == "thresholds" and j == THRESHOLDS_Q4))
    return r, diff


def write_campaign(path, name, sweeps):
    """sweeps: list of (sweep name, base file, {ini key: [values]})."""
    lines = [
        "# Written by tests/paper/fit_paper_tables.py: one stage of the fit.",
        "[campaign]",
        "name = " + name,
        "set = [features.source=projection output.images=none output.rawlog=false]",
    ]
    for sweep, base, keys in sweeps:
        lines += ["", "[sweep.%s]" % sweep, "base = " + base]
        for k, values in sorted(keys.items()):
            lines.append("%s = %s" % (k, " ".join(values)))
    with open(path, "w") as f:
        f.write("\n".join(lines) + "\n")


OVERRIDE = re.compile(r"(\S+?)=(\[[^\]]*\]|\S+)")


def run_campaign(args, name, sweeps):
    """Runs one stage (resumable: runs already done are reused); returns its
    runs as dicts (group, overrides, status, frames, final q, folder)."""
    os.makedirs(args.out, exist_ok=True)
    ini = os.path.join(args.out, name + ".ini")
    write_campaign(ini, name, sweeps)
    out = os.path.join(args.out, name)
    exe = os.path.join(args.bin, "tfservo-campaign", "tfservo-campaign")
    subprocess.run(["nice", "-n", "10", exe, ini, "--out", out, "-j", str(args.jobs), "--quiet", "--resume"], check=True)
    runs = []
    with open(os.path.join(out, "campaign.csv")) as f:
        header = f.readline().rstrip("\n").split(",")
        for line in f:
            # No value of these grids holds a comma: a plain split is exact.
            cells = dict(zip(header, line.rstrip("\n").split(",")))
            with open(os.path.join(out, cells["name"], "summary.json")) as sf:
                summary = json.load(sf)
            runs.append({
                "method": cells["group"].split(".", 1)[1],
                "overrides": dict(OVERRIDE.findall(cells["overrides"])),
                "status": summary["status"],
                "frames": summary["frames"],
                "q": summary["q_final"]["mm_deg"],
                "dir": os.path.join(out, cells["name"]),
            })
    return runs


def fmt(v):
    return "%g" % v


def sweeps_for(args, g, shared, own):
    """One sweep per run kind. shared: grid key -> values for lambda,
    depth_m, table1_target_m, table2_distance_m; own[method]: its own grid
    key -> values. Returns the sweeps and the map from a target pose text
    back to its grid value."""
    sweeps, poses = [], {}
    for method, (file, table, own_keys, _) in RUNS.items():
        keys = {"controller.lambda": [fmt(v) for v in shared["lambda"]], "controller.depth_m": [fmt(v) for v in shared["depth_m"]]}
        if table == 1:
            texts = {table1_pose(g, v): ("table1_target_m", v) for v in shared["table1_target_m"]}
        else:
            texts = {table2_pose(g, v): ("table2_distance_m", v) for v in shared["table2_distance_m"]}
        keys["target.pose"] = list(texts)
        poses.update(texts)
        for grid_key, ini_key in own_keys.items():
            keys[ini_key] = [fmt(v) for v in own[method][grid_key]]
        sweeps.append((method, os.path.join(args.src, "ini", "paper", file), keys))
    return sweeps, poses


def parameters(method, run, poses):
    """The grid values of a run, from its overrides."""
    p = {}
    for k, v in run["overrides"].items():
        if k == "controller.lambda":
            p["lambda"] = float(v)
        elif k == "controller.depth_m":
            p["depth_m"] = float(v)
        elif k == "target.pose":
            p.update([poses[v]])
        else:
            own = [gk for gk, ik in RUNS[method][2].items() if ik == k]
            if own:  # the campaign's fixed overrides are not unknowns
                p[own[0]] = float(v)
    return p


def shared_key(method, p):
    """The shared unknowns a run of this method depends on."""
    target = "table1_target_m" if RUNS[method][1] == 1 else "table2_distance_m"
    return (p["lambda"], p["depth_m"], p[target])


def best_total(runs, poses, claims=True):
    """The shared unknowns with the smallest total of the fitted runs'
    residuals (Table 2's distance chosen per lambda and depth). With claims,
    only what agrees with the paper's outcomes: both runs without avoidance
    end at a joint limit, the thresholds run converges in fewer frames than
    the velocity-spec. run, which converges in fewer than the position-spec.
    run, and the thresholds run leaves the joints that started beyond a
    threshold at it. Returns (total, lambda, depth_m, table1_target_m,
    {method: chosen run}, {run without avoidance: its status}) sorted by
    total."""
    status, cands = {}, {}
    for run in runs:
        m = run["method"]
        p = parameters(m, run, poses)
        key = shared_key(m, p)
        if RUNS[m][3] == "fails":
            status[(m, key)] = run["status"]
        elif run["status"] == "converged":
            r, diff = residual(m, run["q"])
            cands.setdefault((m, key), []).append(
                {"params": p, "residual": r, "diff": diff, "q": run["q"], "frames": run["frames"], "dir": run["dir"]})
    fails = {k: v == "joint_limit" or not claims for k, v in status.items()}
    table2 = {}
    for (m, key), cs in cands.items():
        if m == "table2" and fails.get(("table2_none", key)):
            c = min(cs, key=lambda c: c["residual"])
            if key[:2] not in table2 or c["residual"] < table2[key[:2]]["residual"]:
                table2[key[:2]] = c
    totals = []
    for (m, key), fails_ok in fails.items():
        if m != "table1_none" or not fails_ok or key[:2] not in table2:
            continue
        table1 = best_table1(*(cands.get((f, key), []) for f in ("position", "velocity", "thresholds")), claims)
        if table1 is None:
            continue
        per = dict(table1, table2=table2[key[:2]])
        key2 = shared_key("table2", per["table2"]["params"])
        none = {"table1_none": status[(m, key)], "table2_none": status.get(("table2_none", key2))}
        totals.append((sum(c["residual"] for c in per.values()), key[0], key[1], key[2], per, none))
    totals.sort(key=lambda t: t[0])
    return totals


# Table 1's limits (mm, deg) and the activation thresholds' place in the
# figures' normalized position (q - q_end) / (q_max - q_end): +-(1 - 2 rho).
Q_MIN = [-740, -750, -496, -171, -5, -90]
Q_MAX = [750, 640, 500, 162, 141, 90]
RHO = 0.1
# "At the threshold": within 3 % of the half range, which the paper's own row
# meets (its q5 = 8 deg is at -0.822).
AT_THRESHOLD = 0.03


def normalized(q):
    out = []
    for v, lo, hi in zip(q, Q_MIN, Q_MAX):
        end = (lo + hi) / 2
        out.append((v - end) / (hi - end))
    return out


def at_thresholds(q):
    """The paper's thresholds claim: the joints that started beyond an
    activation threshold end at it."""
    start, final = normalized(TABLE1_START), normalized(q)
    edge = 1 - 2 * RHO
    return all(abs(abs(f) - edge) <= AT_THRESHOLD for s0, f in zip(start, final) if abs(s0) > edge)


def best_table1(position, velocity, thresholds, claims):
    """The Table 1 runs (one per method) with the smallest sum of residuals;
    with claims, such that frames(thresholds) < frames(velocity) <
    frames(position), each by FRAMES_MARGIN at least, and the thresholds
    run leaves the joints that started beyond a threshold at it. None if
    there is no such triple."""
    best = None
    for v in velocity:
        ps = [c for c in position if FRAMES_MARGIN * c["frames"] >= v["frames"] or not claims]
        ts = [c for c in thresholds if not claims or (c["frames"] <= FRAMES_MARGIN * v["frames"] and at_thresholds(c["q"]))]
        if not ps or not ts:
            continue
        p = min(ps, key=lambda c: c["residual"])
        t = min(ts, key=lambda c: c["residual"])
        total = p["residual"] + v["residual"] + t["residual"]
        if best is None or total < best[0]:
            best = (total, {"position": p, "velocity": v, "thresholds": t})
    return best and best[1]


def closest_approach(method, run_dir):
    """The frame of a run's trace nearest the paper's row (smallest
    residual), wherever the run stopped: (residual, frame, q mm/deg, error px)."""
    with open(os.path.join(run_dir, "trace.csv")) as f:
        header = f.readline().strip().split(",")
        cols = [header.index("q%d" % (i + 1)) for i in range(6)]
        err = header.index("err_px")
        best = None
        for k, line in enumerate(f):
            cells = line.strip().split(",")
            q = [float(cells[c]) for c in cols]
            q = [1000 * v for v in q[:3]] + [math.degrees(v) for v in q[3:]]
            r, _ = residual(method, q)
            if best is None or r < best[0]:
                best = (r, k, q, float(cells[err]))
    return best


def saturation(run_dir, dq_max=(0.3, 0.3, 0.3, math.radians(30), math.radians(30), math.radians(30))):
    """The largest commanded |dq_i| / dq_max_i of a run (above 1: the
    velocity limits scaled the command down)."""
    with open(os.path.join(run_dir, "trace.csv")) as f:
        header = f.readline().strip().split(",")
        cols = [header.index("dq%d" % (i + 1)) for i in range(6)]
        worst = 0.0
        for line in f:
            cells = line.strip().split(",")
            for i, c in enumerate(cols):
                v = float(cells[c])
                if math.isfinite(v):
                    worst = max(worst, abs(v) / dq_max[i])
    return worst


def refined(value, key):
    if key == "table2_distance_m":
        return [round(value + i * REFINE_DISTANCE_STEP_M, 4) for i in range(-4, 5) if value + i * REFINE_DISTANCE_STEP_M > 0]
    return sorted({float("%.3g" % (value * f)) for f in REFINE_FACTORS})


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--bin", required=True, help="the build's apps folder (tfservo-gantry/, tfservo-campaign/)")
    ap.add_argument("--src", required=True, help="the source tree (ini/paper/, ini/robot/afma6.ini)")
    ap.add_argument("--out", required=True, help="work folder")
    ap.add_argument("-j", "--jobs", type=int, default=2)
    ap.add_argument("--check", action="store_true", help="exit 1 unless ini/paper/ holds the fitted values")
    args = ap.parse_args()
    args.bin, args.src, args.out = map(os.path.abspath, (args.bin, args.src, args.out))

    gantry = Gantry(os.path.join(args.bin, "tfservo-gantry", "tfservo-gantry"), os.path.join(args.src, "ini", "robot", "afma6.ini"))
    g = geometry(gantry)
    os.makedirs(args.out, exist_ok=True)
    with open(os.path.join(args.out, "geometry.json"), "w") as f:
        json.dump(g, f, indent=1)

    own = {m: {k: GRID[k] for k in r[2]} for m, r in RUNS.items()}
    shared = {k: GRID[k] for k in ("depth_m", "table1_target_m", "table2_distance_m")}

    # Stage 1: the shared unknowns and every method's gains, one lambda.
    sweeps, poses = sweeps_for(args, g, dict(shared, **{"lambda": [COARSE_LAMBDA]}), own)
    runs1 = run_campaign(args, "fit-1-coarse", sweeps)
    stage1 = best_total(runs1, poses)
    _, _, depth, target1, per, _ = stage1[0]
    # For comparison: the paper's stated depth, 2 m, the target at the
    # closest points, whatever the runs without avoidance do.
    stated = [t for t in best_total(runs1, poses, claims=False) if t[2] == STATED_DEPTH_M and t[3] == 0.0][0]

    # Stage 2: lambda, the other shared unknowns at their optimum (Table 2's
    # distance still free).
    fixed = {"depth_m": [depth], "table1_target_m": [target1], "table2_distance_m": GRID["table2_distance_m"]}
    sweeps, poses2 = sweeps_for(args, g, dict(fixed, **{"lambda": GRID["lambda"]}), own)
    stage2 = best_total(run_campaign(args, "fit-2-lambda", sweeps), poses2)
    # lambda mostly scales time (the secondary task moves at lambda beta):
    # among the values within LAMBDA_TIE of the best total, the smallest.
    tied = [t for t in stage2 if t[0] <= stage2[0][0] * (1 + LAMBDA_TIE)]
    _, lam, _, _, per, _ = min(tied, key=lambda t: t[1])

    # Stage 3: each method's gains and Table 2's distance refined around
    # their optimum.
    distance = per["table2"]["params"]["table2_distance_m"]
    fine = {m: {k: refined(per[m]["params"][k], k) for k in r[2]} for m, r in RUNS.items() if m in per}
    fine.update({m: {} for m in RUNS if m not in fine})
    fixed = {"lambda": [lam], "depth_m": [depth], "table1_target_m": [target1], "table2_distance_m": refined(distance, "table2_distance_m")}
    sweeps, poses3 = sweeps_for(args, g, fixed, fine)
    stage3 = best_total(run_campaign(args, "fit-3-fine", sweeps), poses3)
    # The fine grids hold the coarse optimum: stage 3 is at least as good.
    total, _, _, _, per, none = stage3[0]

    result = {
        "lambda": lam,
        "depth_m": depth,
        "table1_target_m": target1,
        "table1_target_pose": table1_pose(g, target1),
        "table2_distance_m": per["table2"]["params"]["table2_distance_m"],
        "table2_target_pose": table2_pose(g, per["table2"]["params"]["table2_distance_m"]),
        "total_residual": total,
        "runs_without_avoidance": none,
        # stage1 and stage2 are sorted by total: reversed, the dicts keep the best.
        "stage1_depths": sorted({(t[2], t[3]): t[0] for t in reversed(stage1)}.items()),
        "stage2_lambdas": sorted({t[1]: t[0] for t in reversed(stage2)}.items()),
        "runs": {},
    }
    for m in FIT:
        c = per[m]
        result["runs"][m] = {
            "params": {k: v for k, v in c["params"].items() if k in RUNS[m][2] or k == "table2_distance_m"},
            "residual": c["residual"],
            "q_final_mm_deg": c["q"],
            "diff_mm_deg": c["diff"],
            "frames": c["frames"],
            "max_dq_over_dq_max": saturation(c["dir"]),
            "closest_approach": closest_approach(m, c["dir"]),
        }
    result["stated_depth"] = {
        "lambda": stated[1], "depth_m": stated[2], "table1_target_m": stated[3], "total_residual": stated[0],
        "runs_without_avoidance": stated[5],
        "runs": {m: {"params": {k: v for k, v in c["params"].items() if k in RUNS[m][2] or k == "table2_distance_m"},
                     "residual": c["residual"], "q_final_mm_deg": c["q"], "diff_mm_deg": c["diff"], "frames": c["frames"],
                     "closest_approach": closest_approach(m, c["dir"])}
                 for m, c in stated[4].items()},
    }
    with open(os.path.join(args.out, "fit.json"), "w") as f:
        json.dump(result, f, indent=1)
    write_markdown(os.path.join(args.out, "fit.md"), g, result)
    with open(os.path.join(args.out, "fit.md")) as f:
        print(f.read())
    if args.check:
        sys.exit(check(args, result))


def write_markdown(path, g, result):
    t1, th = g["table1"], g["thresholds_q4"]
    lines = [
        "# The fit (tests/paper/fit_paper_tables.py)",
        "",
        "Table 1 target (closest points of the position- and velocity-spec. final optical axes): "
        "(%.3f, %.3f, %.3f) m, gap %.1f mm, %.3f m and %.3f m along the axes (%.1f deg apart); "
        "seen from the start at (%.0f, %.0f) px, depth %.2f m." % (
            *t1["target_m"], 1000 * t1["gap_m"], t1["depth_position_m"], t1["depth_velocity_m"],
            t1["axes_angle_deg"], *t1["seen_from_start_px_depth"]),
        "Thresholds row: with q4 = %g deg as printed its axis passes %.3f m from the target; "
        "q4 = %g deg is the closest (%.3f m, %.0f px from the image centre)." % (
            th["printed"]["q4_deg"], th["printed"]["axis_distance_m"], th["best_q4_deg"],
            th["best_axis_distance_m"], th["best_offset_from_centre_px"]),
        "",
        "Fitted: lambda = %g 1/s, controller depth = %g m, Table 1 target %+g m along the axes "
        "(pose %s), Table 2 target %g m along its axis (pose %s); total residual %.2f." % (
            result["lambda"], result["depth_m"], result["table1_target_m"], result["table1_target_pose"],
            result["table2_distance_m"], result["table2_target_pose"], result["total_residual"]),
        "",
        "Stage 1, best total per controller depth and Table 1 target: " +
        ", ".join("%g m / %+g m: %.1f" % (k[0], k[1], v) for k, v in result["stage1_depths"]),
        "",
        "Stage 2, best total per lambda: " + ", ".join("%g: %.2f" % (k, v) for k, v in result["stage2_lambdas"]),
        "",
        "Runs without avoidance: " + ", ".join("%s %s" % kv for kv in result["runs_without_avoidance"].items()) + ".",
        "",
    ]
    lines += run_table(result["runs"], with_saturation=True)
    st = result["stated_depth"]
    lines += [
        "",
        "With the paper's stated depth, %g m, and the target at the closest points (lambda = %g 1/s; the best of "
        "stage 1 there, the paper's outcomes not required): total residual %.2f; runs without avoidance: %s." % (
            st["depth_m"], st["lambda"], st["total_residual"],
            ", ".join("%s %s" % kv for kv in st["runs_without_avoidance"].items())),
        "",
    ]
    lines += run_table(st["runs"], with_saturation=False)
    with open(path, "w") as f:
        f.write("\n".join(lines) + "\n")


def run_table(runs, with_saturation):
    """Per run: its fitted values, residual, frames, final position with the
    difference to the paper, and the frame of its trace nearest the paper's
    row."""
    lines = [
        "| run | fitted | residual | frames |" + (" max dq/dq_max |" if with_saturation else "") +
        " q1 | q2 | q3 | q4 | q5 | q6 | nearest frame: residual, q, error |",
        "| --- | --- | --- | --- |" + (" --- |" if with_saturation else "") + " --- | --- | --- | --- | --- | --- | --- |",
    ]
    for m, r in runs.items():
        p = ", ".join("%s = %g" % (k, v) for k, v in r["params"].items())
        cells = " | ".join("%.0f (%+.0f)" % (q, d) for q, d in zip(r["q_final_mm_deg"], r["diff_mm_deg"]))
        near = r["closest_approach"]
        sat = " %.2f |" % r["max_dq_over_dq_max"] if with_saturation else ""
        lines.append("| %s | %s | %.2f | %d |%s %s | %.2f at frame %d: %s, %.1f px |" % (
            m, p, r["residual"], r["frames"], sat, cells, near[0], near[1], " ".join("%.0f" % v for v in near[2]), near[3]))
    return lines


def ini_value(path, section, key):
    current = None
    with open(path) as f:
        for line in f:
            line = line.split(";")[0].split("#")[0].strip()
            m = re.match(r"\[(\w+)\]", line)
            if m:
                current = m.group(1)
            elif current == section and "=" in line and line.split("=")[0].strip() == key:
                return line.split("=", 1)[1].strip()
    return None


def check(args, result):
    """0 if ini/paper/ holds the fitted values, else 1 (each mismatch printed)."""
    want = []
    for m, (file, table, own_keys, _) in RUNS.items():
        path = os.path.join(args.src, "ini", "paper", file)
        want.append((path, "controller", "lambda", result["lambda"]))
        want.append((path, "controller", "depth_m", result["depth_m"]))
        want.append((path, "target", "pose", result["table1_target_pose"] if table == 1 else result["table2_target_pose"]))
        if m in result["runs"]:
            for k, ini_key in own_keys.items():
                section, key = ini_key.split(".")
                want.append((path, section, key, result["runs"][m]["params"][k]))
    bad = 0
    for path, section, key, value in want:
        found = ini_value(path, section, key)
        if isinstance(value, str):
            same = found is not None and [float(x) for x in found.strip("[]").split()] == [float(x) for x in value.strip("[]").split()]
        else:
            same = found is not None and float(found) == value
        if not same:
            print("fit_paper_tables: %s: [%s] %s = %s, the fit gives %s" % (path, section, key, found, value), file=sys.stderr)
            bad = 1
    return bad


if __name__ == "__main__":
    main()
