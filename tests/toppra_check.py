#!/usr/bin/env python3
"""Independent check of `nullpath retime` against Python toppra (PyPI).

For each case, nullpath retimes a joint path (a scenario's first stroke, or
a synthetic path) and prints the path, its limits and the duration; toppra
(Pham & Pham's own implementation) retimes the same waypoints, joined by the
same natural cubic spline in the same joint-space chord-length parameter,
under the same limits, on a fine uniform grid. The durations must agree
within 2 %. Exits non-zero otherwise; prints one line per case.

Usage: python3 tests/toppra_check.py [path/to/nullpath]
Needs `pip install toppra` (skips with exit 0 and a note when it is absent).
"""
import json
import subprocess
import sys
import tempfile

try:
    import numpy as np
    import toppra as ta
    import toppra.algorithm as algo
    import toppra.constraint as constraint
except ImportError:
    print("toppra_check: toppra not installed (pip install toppra); skipped")
    sys.exit(0)

ta.setup_logging("WARNING")
BIN = sys.argv[1] if len(sys.argv) > 1 else "target/release/nullpath"


def nullpath(args):
    out = subprocess.run([BIN, "retime", *args, "--json"], check=True, capture_output=True, text=True)
    return json.loads(out.stdout)


def toppra_duration(qs, vlim, alim, grid=4000):
    qs = np.asarray(qs)
    ss = np.concatenate([[0.0], np.cumsum(np.linalg.norm(np.diff(qs, axis=0), axis=1))])
    path = ta.SplineInterpolator(ss, qs, bc_type="natural")
    v = np.array([[-x, x] for x in vlim])
    a = np.array([[-x, x] for x in alim])
    pc_vel = constraint.JointVelocityConstraint(v)
    pc_acc = constraint.JointAccelerationConstraint(a, discretization_scheme=constraint.DiscretizationType.Interpolation)
    inst = algo.TOPPRA([pc_vel, pc_acc], path, gridpoints=np.linspace(0, ss[-1], grid + 1), parametrizer="ParametrizeConstAccel")
    traj = inst.compute_trajectory(0, 0)
    if traj is None:
        raise RuntimeError("toppra found no parameterization")
    return traj.duration


def synthetic(tmp):
    qs = [[np.sin(0.1 * i * (1 + 0.3 * j)) for j in range(7)] for i in range(1000)]
    spec = {"robot": "xarm7", "waypoints": qs,
            "velocity_limits": [2.0, 2.0, 2.0, 2.0, 3.0, 3.0, 3.0],
            "acceleration_limits": [5.0, 4.0, 6.0, 5.0, 8.0, 8.0, 10.0]}
    path = f"{tmp}/synthetic.json"
    with open(path, "w") as f:
        json.dump(spec, f)
    return path


def main():
    failures = 0
    with tempfile.TemporaryDirectory() as tmp:
        cases = [("study stroke", ["study"]), ("pose_study stroke", ["pose_study"]),
                 ("synthetic 1000 waypoints", [synthetic(tmp), "--sample-dt", "0.01"])]
        for name, args in cases:
            ours = nullpath(args)
            theirs = toppra_duration(ours["path_q"], ours["velocity_limits"], ours["acceleration_limits"])
            rel = (ours["duration_s"] - theirs) / theirs
            ok = abs(rel) <= 0.02
            failures += not ok
            print(f"{name}: nullpath {ours['duration_s']:.6f} s ({ours['rounds']} tightening rounds, "
                  f"max ratios v {ours['max_velocity_ratio']:.6f} a {ours['max_acceleration_ratio']:.6f}), "
                  f"toppra {theirs:.6f} s: {100 * rel:+.3f} % {'ok' if ok else 'FAIL (> 2 %)'}")
    sys.exit(1 if failures else 0)


if __name__ == "__main__":
    main()
