#!/usr/bin/env python3
"""Time-optimal reference for `cp_vel = "var"` (issue 22): TOPP-RA (toppra, PyPI) on the joint
path each var move ran, under the same axis limits and the path parameter's own limits from
the Cartesian channels (path speed, path acceleration, ORI1/ORI2: all scale with r, so they
are one virtual joint q7 = r). Prints, per case, rho3's time (whole IPO cycles), toppra's
continuous time, toppra's time rounded up to whole IPO cycles, and the ratios.

    cargo run --release -p rho3-bench --bin rho3-cpvar -- 30 1500 --export target/cpvar
    python3 bench/toppra_ref.py target/cpvar
    cargo run --release -p rho3-bench --bin rho3-cpvar -- 30 1500 --profile scurve --export target/cpvar_s
    python3 bench/toppra_ref.py target/cpvar_s --scurve

Under --scurve the reference is a lower bound of the jerk-limited optimum: the larger of
toppra's time (no jerk limit) and the Cartesian channels' own S-curve.
"""
import glob
import math
import statistics
import sys

import numpy as np
import toppra as ta
import toppra.algorithm as algo
import toppra.constraint as constraint

ta.setup_logging("WARNING")


def load(path):
    head = {}
    vel = acc = None
    rows = []
    for line in open(path):
        if line.startswith("# case"):
            f = line.split()
            head = {f[i]: f[i + 1] for i in range(4, len(f) - 1, 2)}
            head["near"] = f[3]
        elif line.startswith("# vel"):
            vel = eval(line[6:])
        elif line.startswith("# acc"):
            acc = eval(line[6:])
        elif line[0].isdigit() or line[0] == "-":
            rows.append([float(x) for x in line.split(",")])
    a = np.array(rows)
    # One row per distinct r (the start record and the move's first cycles may repeat r = 0).
    _, idx = np.unique(a[:, 0], return_index=True)
    return head, vel, acc, a[np.sort(idx)]


def reference(head, vel, acc, a):
    r = a[:, 0]
    q = np.hstack([a[:, 1:7], r[:, None]])
    path = ta.SplineInterpolator(r, q)
    vr, ar, dr = float(head["r_vel"]), float(head["r_acc"]), float(head["r_dec"])
    vlim = np.array([[-v, v] for v in vel] + [[-vr, vr]])
    alim = np.array([[-x, x] for x in acc] + [[-dr, ar]])
    cons = [constraint.JointVelocityConstraint(vlim), constraint.JointAccelerationConstraint(alim)]
    grid = np.unique(np.concatenate([r, np.linspace(0, 1, 2001)]))
    inst = algo.TOPPRA(cons, path, gridpoints=grid, parametrizer="ParametrizeConstAccel")
    traj = inst.compute_trajectory(0, 0)
    return None if traj is None else traj.duration


def main():
    files = sorted(glob.glob(sys.argv[1] + "/case*.csv"))
    jerk = "--scurve" in sys.argv
    ratios, ratios_grid = [], []
    print(f"{'case':>5} {'near':<10} {'rho3 s':>8} {'toppra s':>9} {'toppra IPO s':>12} {'ratio':>6} {'ratio IPO':>9}")
    for f in files:
        head, vel, acc, a = load(f)
        t = float(head["time_s"])
        ipo = float(head["ipo_s"])
        ref = reference(head, vel, acc, a)
        if ref is None:
            print(f"{f}: toppra found no trajectory")
            continue
        if jerk:
            # Under the S-curve the jerk-limited optimum is at least toppra's (no jerk limit)
            # and at least the Cartesian channels' own S-curve (their time-optimal 1-D law).
            ref = max(ref, float(head["fixed_s"]))
        ref_ipo = math.ceil(ref / ipo - 1e-9) * ipo
        ratios.append(t / ref)
        ratios_grid.append(t / ref_ipo)
        print(f"{f[-7:-4]:>5} {head['near']:<10} {t:8.3f} {ref:9.3f} {ref_ipo:12.3f} {t / ref:6.3f} {t / ref_ipo:9.3f}")
    print(
        f"{len(ratios)} moves: rho3 / toppra median {statistics.median(ratios):.3f}, worst {max(ratios):.3f};"
        f" against toppra on whole IPO cycles median {statistics.median(ratios_grid):.3f}, worst {max(ratios_grid):.3f}"
    )


if __name__ == "__main__":
    main()
