#!/usr/bin/env python3
"""NumPy reference of nullpath's study controller (null-space gradient,
analytic gradient), for timing against `nullpath bench` on the same work.

Same model and definitions as the Rust code:
- robot: assets/robots/xarm7.urdf (revolute joints about z) and the link
  capsules of assets/robots/xarm7.capsules.json;
- start: damped-least-squares IK from the study's seed onto p_d(t_start)
  (src/control/ik.rs);
- time law: periodic quintic, line path (src/trajectory/);
- clearance: capsule vs finite cylinder as the 1-D convex minimisation of the
  exact point-to-cylinder distance along the link axis, with Brent's method
  on its monotone derivative (src/geometry/exact.rs); capsule vs sphere or
  capsule in closed form (Ericson 5.1.9); the closest pair with the previous
  one evaluated first and ties kept (src/geometry/world.rs);
- law: q_dot = g + J^T (J J^T + lambda^2 I)^-1 (p_d_dot + K e - J g),
  g = k0 J_p(witness)^T n (src/control/law.rs), explicit Euler.

Usage:
  python3 nullpath_ref.py [--steps 1000] [--scenario FILE] [--check RUN_JSON]

--check takes the output of `nullpath run --json` on the same scenario
(duration >= steps * dt) and compares q after `steps` steps.
"""

import argparse
import json
import math
import os
import sys
import time
import xml.etree.ElementTree as ET

import numpy as np

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
CONTACT_TOL = 1e-12
T_TOL = 1e-15
DEGENERATE_SQ = 1e-30
EPS = np.finfo(float).eps


# ---------------------------------------------------------------- robot

def rpy_matrix(roll, pitch, yaw):
    """URDF rpy: R = Rz(yaw) Ry(pitch) Rx(roll)."""
    cr, sr = math.cos(roll), math.sin(roll)
    cp, sp = math.cos(pitch), math.sin(pitch)
    cy, sy = math.cos(yaw), math.sin(yaw)
    return np.array([
        [cy * cp, cy * sp * sr - sy * cr, cy * sp * cr + sy * sr],
        [sy * cp, sy * sp * sr + cy * cr, sy * sp * cr - cy * sr],
        [-sp, cp * sr, cp * cr],
    ])


class Robot:
    """Serial chain of revolute z-axis joints, frames 0 (base) .. n."""

    def __init__(self, urdf_path, capsules_path, link_radius=None):
        root = ET.parse(urdf_path).getroot()
        self.origins_t, self.origins_r, self.lower, self.upper = [], [], [], []
        frame_of = {}
        joints = root.findall("joint")
        frame_of[joints[0].find("parent").get("link")] = 0
        for i, j in enumerate(joints):
            o = j.find("origin")
            self.origins_t.append(np.array([float(v) for v in o.get("xyz").split()]))
            self.origins_r.append(rpy_matrix(*[float(v) for v in o.get("rpy").split()]))
            axis = [float(v) for v in j.find("axis").get("xyz").split()]
            assert axis == [0.0, 0.0, 1.0], "the reference supports z axes only"
            lim = j.find("limit")
            self.lower.append(float(lim.get("lower")))
            self.upper.append(float(lim.get("upper")))
            frame_of[j.find("child").get("link")] = i + 1
        self.n = len(joints)
        caps = json.load(open(capsules_path))
        self.capsules = []  # (frame, a_frame, b_frame, radius)
        for c in caps["capsules"]:
            r = link_radius if link_radius is not None else c.get("radius", caps["default_radius"])
            self.capsules.append((frame_of[c["link"]], np.array(c["from"], float),
                                  np.array(c["to"], float), r))

    def fk(self, q):
        """World rotations and origins of frames 0..n."""
        rs, ps = [np.eye(3)], [np.zeros(3)]
        for i in range(self.n):
            c, s = math.cos(q[i]), math.sin(q[i])
            rz = np.array([[c, -s, 0.0], [s, c, 0.0], [0.0, 0.0, 1.0]])
            r_local = self.origins_r[i] @ rz
            ps.append(rs[i] @ self.origins_t[i] + ps[i])
            rs.append(rs[i] @ r_local)
        return rs, ps

    def point_jacobian(self, rs, ps, frame, point):
        """3xn position Jacobian of `point` fixed on `frame`."""
        jac = np.zeros((3, self.n))
        for j in range(min(frame, self.n)):
            jac[:, j] = np.cross(rs[j + 1][:, 2], point - ps[j + 1])
        return jac


# ---------------------------------------------------------------- distances

def closest_points_segment_segment(a1, b1, a2, b2):
    """Ericson 5.1.9: (s, t, p1, p2)."""
    d1, d2, r = b1 - a1, b2 - a2, a1 - a2
    a, e, f = d1 @ d1, d2 @ d2, d2 @ r
    if a <= DEGENERATE_SQ and e <= DEGENERATE_SQ:
        s, t = 0.0, 0.0
    elif a <= DEGENERATE_SQ:
        s, t = 0.0, min(max(f / e, 0.0), 1.0)
    elif e <= DEGENERATE_SQ:
        s, t = min(max(-(d1 @ r) / a, 0.0), 1.0), 0.0
    else:
        b, c = d1 @ d2, d1 @ r
        denom = a * e - b * b
        s = min(max((b * f - c * e) / denom, 0.0), 1.0) if denom > 0.0 else 0.0
        t = (b * s + f) / e
        if t < 0.0:
            s, t = min(max(-c / a, 0.0), 1.0), 0.0
        elif t > 1.0:
            s, t = min(max((b - c) / a, 0.0), 1.0), 1.0
    return s, t, a1 + d1 * s, a2 + d2 * t


def point_cylinder(p, center, axis, radius, half_height):
    """Exact distance from p to the solid cylinder and its gradient."""
    rel = p - center
    z = rel @ axis
    radial = rel - axis * z
    rho = np.linalg.norm(radial)
    dz, drho = abs(z) - half_height, rho - radius
    if dz <= 0.0 and drho <= 0.0:
        return 0.0, np.zeros(3)
    if dz <= 0.0:
        return drho, radial / rho
    if drho <= 0.0:
        return dz, axis * math.copysign(1.0, z)
    dist = math.hypot(dz, drho)
    return dist, (axis * math.copysign(dz, z) + radial * (drho / rho)) / dist


def brent_root(f, f0, f1):
    """Brent's zeroin on [0, 1] given f(0) < 0 < f(1) (src/geometry/exact.rs)."""
    a, b, fa, fb = 0.0, 1.0, f0, f1
    c, fc, d, e = a, fa, b - a, b - a
    for _ in range(200):
        if abs(fc) < abs(fb):
            a, b, c, fa, fb, fc = b, c, b, fb, fc, fb
        tol = 2.0 * EPS * abs(b) + 0.5 * T_TOL
        xm = 0.5 * (c - b)
        if abs(xm) <= tol or fb == 0.0:
            break
        bisect = True
        if abs(e) >= tol and abs(fa) > abs(fb):
            s = fb / fa
            if a == c:
                p, q = 2.0 * xm * s, 1.0 - s
            else:
                q, r = fa / fc, fb / fc
                p = s * (2.0 * xm * q * (q - r) - (b - a) * (r - 1.0))
                q = (q - 1.0) * (r - 1.0) * (s - 1.0)
            if p > 0.0:
                q = -q
            p = abs(p)
            if 2.0 * p < 3.0 * xm * q - abs(tol * q) and p < abs(0.5 * e * q):
                e, d = d, p / q
                bisect = False
        if bisect:
            d, e = xm, xm
        a, fa = b, fb
        b += d if abs(d) > tol else math.copysign(tol, xm)
        fb = f(b)
        if (fb > 0.0 and fc > 0.0) or (fb < 0.0 and fc < 0.0):
            c, fc, d, e = a, fa, b - a, b - a
    return b


def minimize_along(a, b, proj):
    """argmin over t of the convex proj(a + t (b - a)): (t, dist, normal) or None."""
    d = b - a
    d0, n0 = proj(a)
    g0 = n0 @ d
    if d0 <= CONTACT_TOL or g0 >= 0.0:
        return (0.0, d0, n0) if d0 > CONTACT_TOL else None
    d1, n1 = proj(b)
    g1 = n1 @ d
    if d1 <= CONTACT_TOL or g1 <= 0.0:
        return (1.0, d1, n1) if d1 > CONTACT_TOL else None
    t = brent_root(lambda t: proj(a + d * t)[1] @ d, g0, g1)
    dist, normal = proj(a + d * t)
    return (t, dist, normal) if dist > CONTACT_TOL else None


class Obstacle:
    """A cylinder, sphere or capsule as core + radius."""

    def __init__(self, spec):
        self.name = spec["name"]
        self.kind = spec["shape"]
        if self.kind == "cylinder":
            axis = np.array(spec.get("axis", [0.0, 0.0, 1.0]), float)
            self.center = np.array(spec["center"], float)
            self.axis = axis / np.linalg.norm(axis)
            self.radius, self.half_height = spec["radius"], spec["height"] / 2.0
            self.core_radius = 0.0
        elif self.kind == "sphere":
            self.seg = (np.array(spec["center"], float),) * 2
            self.core_radius = spec["radius"]
        elif self.kind == "capsule":
            self.seg = (np.array(spec["from"], float), np.array(spec["to"], float))
            self.core_radius = spec["radius"]
        else:
            raise NotImplementedError(f"obstacle shape {self.kind}")

    def proximity(self, a, b, link_radius):
        """(signed distance, witness on the link, unit normal obstacle -> link)."""
        if self.kind == "cylinder":
            found = minimize_along(a, b, lambda p: point_cylinder(
                p, self.center, self.axis, self.radius, self.half_height))
            if found is None:
                raise RuntimeError("link axis inside an obstacle (EPA not in the reference)")
            t, dist, normal = found
            p = a + (b - a) * t
        else:
            t, _, p, q = closest_points_segment_segment(a, b, *self.seg)
            dist = np.linalg.norm(p - q)
            if dist <= CONTACT_TOL:
                raise RuntimeError("link axis inside an obstacle")
            normal = (p - q) / dist
        return dist - link_radius - self.core_radius, p - normal * link_radius, normal


# ---------------------------------------------------------------- study

class Study:
    def __init__(self, scenario):
        spec = json.load(open(scenario))
        self.robot = Robot(os.path.join(ROOT, "assets/robots/xarm7.urdf"),
                           os.path.join(ROOT, "assets/robots/xarm7.capsules.json"),
                           spec.get("link_radius"))
        assert spec["path"]["type"] == "line"
        self.p_from = np.array(spec["path"]["from"], float)
        self.p_to = np.array(spec["path"]["to"], float)
        self.half_period = spec["timing"]["half_period"]
        self.t_start = spec["timing"].get("t_start", 0.0)
        c = spec["control"]
        assert c.get("mode", "nullspace_gradient") == "nullspace_gradient"
        assert c.get("gradient", "analytic") == "analytic"
        self.dt, self.k0 = c["dt"], c["k0"]
        k = c["k"]
        self.k = np.array(k if isinstance(k, list) else [k] * 3, float)
        self.damping = c.get("damping", 0.0)
        self.singularity_threshold = c.get("singularity_threshold", 1e-4)
        self.max_damping = c.get("max_damping", 0.05)
        self.obstacles = [Obstacle(o) for o in spec["obstacles"]]
        self.seed = np.array(spec["start"]["seed"], float)
        self.hint = None

    def desired(self, t):
        """p_d, p_d_dot of the periodic quintic on the line."""
        big_t = self.half_period
        u = math.fmod(t, 2.0 * big_t)
        if u < 0.0:
            u += 2.0 * big_t
        if u < big_t:
            tau, sign, offset = u / big_t, 1.0, 0.0
        else:
            tau, sign, offset = (u - big_t) / big_t, -1.0, 1.0
        tau = min(max(tau, 0.0), 1.0)
        t2 = tau * tau
        s = offset + sign * (t2 * tau * (10.0 - 15.0 * tau + 6.0 * t2))
        ds = sign * (30.0 * t2 * (1.0 - 2.0 * tau + t2) / big_t)
        s = min(max(s, 0.0), 1.0)
        dp_ds = self.p_to - self.p_from
        return self.p_from + dp_ds * s, dp_ds * ds

    def ik(self, target, damping=1e-3, max_iters=500, tolerance=1e-10, max_step=0.05):
        """Damped-least-squares position IK (src/control/ik.rs)."""
        robot, q = self.robot, self.seed.copy()
        for _ in range(max_iters + 1):
            rs, ps = robot.fk(q)
            e = target - ps[robot.n]
            res = np.linalg.norm(e)
            if res <= tolerance:
                return q
            step = e * (max_step / res) if res > max_step else e
            jac = robot.point_jacobian(rs, ps, robot.n, ps[robot.n])
            damp = 0.0 if res < 1e-4 else damping * damping
            w = np.linalg.solve(jac @ jac.T + np.eye(3) * damp, step)
            q = np.clip(q + jac.T @ w, robot.lower, robot.upper)
        raise RuntimeError("IK did not converge")

    def closest(self, segments):
        """Closest (capsule, obstacle, distance, witness, normal); the previous
        pair first, then the others in order, replaced only when strictly closer."""
        order = [(c, o) for c in range(len(segments)) for o in range(len(self.obstacles))]
        if self.hint is not None:
            order.remove(self.hint)
            order.insert(0, self.hint)
        best = None
        for c, o in order:
            a, b, r = segments[c]
            d, p, n = self.obstacles[o].proximity(a, b, r)
            if best is None or d < best[2]:
                best = (c, o, d, p, n)
        return best

    def step(self, q, t):
        robot = self.robot
        rs, ps = robot.fk(q)
        segments = [(rs[f] @ a + ps[f], rs[f] @ b + ps[f], r) for f, a, b, r in robot.capsules]
        grad = np.zeros(robot.n)
        if self.obstacles:
            c, o, _, witness, normal = self.closest(segments)
            self.hint = (c, o)
            grad = robot.point_jacobian(rs, ps, robot.capsules[c][0], witness).T @ normal
        p_d, p_d_dot = self.desired(self.t_start + t)
        p = ps[robot.n]
        jac = robot.point_jacobian(rs, ps, robot.n, p)
        jjt = jac @ jac.T
        lambda2 = self.damping * self.damping
        w0 = self.singularity_threshold
        manipulability = math.sqrt(max(np.linalg.det(jjt), 0.0))
        if w0 > 0.0 and manipulability < w0:
            lambda2 += self.max_damping ** 2 * (1.0 - (manipulability / w0) ** 2)
        v = p_d_dot + self.k * (p_d - p)
        g = self.k0 * grad
        w = np.linalg.solve(jjt + np.eye(3) * lambda2, v - jac @ g)
        return g + jac.T @ w


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--steps", type=int, default=1000)
    ap.add_argument("--scenario", default=os.path.join(ROOT, "assets/scenarios/study.json"))
    ap.add_argument("--check", help="`nullpath run --json` output to compare q with")
    ap.add_argument("--tolerance", type=float, default=1e-6)
    args = ap.parse_args()

    study = Study(args.scenario)
    q = study.ik(study.desired(study.t_start)[0])
    q0 = q.copy()
    started = time.perf_counter()
    for k in range(args.steps):
        q = q + study.dt * study.step(q, k * study.dt)
    secs = time.perf_counter() - started
    us = secs * 1e6 / args.steps
    print(f"numpy reference: {us:.3f} us per control step ({args.steps} steps, numpy {np.__version__})")
    print("q_final =", json.dumps(q.tolist()))
    if args.check:
        run = json.load(open(args.check))
        t_end = args.steps * study.dt
        sample = min(run["samples"], key=lambda s: abs(s["t"] - t_end))
        if abs(sample["t"] - t_end) > 1e-9:
            sys.exit(f"--check: no sample at t = {t_end} s")
        start_diff = np.max(np.abs(np.array(run["samples"][0]["q"]) - q0))
        diff = np.max(np.abs(np.array(sample["q"]) - q))
        ok = diff <= args.tolerance
        print(f"check vs nullpath: start max|dq| = {start_diff:.3e} rad, after {args.steps} steps "
              f"max|dq| = {diff:.3e} rad (tolerance {args.tolerance:g}): {'OK' if ok else 'MISMATCH'}")
        if not ok:
            sys.exit(1)


if __name__ == "__main__":
    main()
