#!/usr/bin/env python3
"""Hostile-input probe: reproduces the hostile-input findings against a real
`nullpath serve` that this script starts (and restarts when it dies).

    python3 tests/hostile_probe.py target/release/nullpath [--case NAME ...] [--json] [--json-file PATH] [--list]

For every case (sub-requests get a row each) it prints: the request (what,
size raw and gzipped), the HTTP status answered (or `connection closed`,
`timeout`, ...), the time to answer [s], the time from that answer until a
small plan is answered 200 again ("worker free after" [s]), the server's
peak RSS during the case [MB] (VmRSS sampled every 50 ms) and its VmHWM at
the end [MB], and a note (what the answer said, whether the server died).
`--json` prints the rows as JSON on stdout instead of the table. Progress
goes to stderr. Standard library only; every socket has a timeout and every
case a deadline, so the script never hangs. It writes nothing into the
repository (the servers' data directories and logs are in a temporary
directory, removed at the end unless --keep).

Cases: nested_urdf, nested_yaml_scene, nested_yaml_key, long_chain_3000,
long_chain_200, planner_deadline, nested_srdf, mesh_identical_triangles,
clearance_nonreaders, scene_listing, metrics_methods, sliver_triangle,
token_spaces, unknown_robot, connection_cap.
"""
import argparse
import gzip
import json
import os
import random
import re
import resource
import select
import shutil
import signal
import socket
import string
import subprocess
import sys
import tempfile
import threading
import time

SOCKET_TIMEOUT = 120.0      # every request socket
WORKER_FREE_LIMIT = 120.0   # longest wait for the small plan after an answer
RSS_KILL_MB = 8192          # the probe kills a server above this RSS (protects the machine)
READY_Q = [0, 0.7, 0, 1.5707963267948966, 0, 0.8707963267948966, 0]   # xArm 7, clear of everything
PANDA_READY = [0, -0.785, 0, -2.356, 0, 1.571, 0.785]

# A two-link robot (tests/service.sh): a prismatic joint along x carrying a box.
TWO_URDF = """<robot name="two"><link name="a"/><link name="b"><collision><origin xyz="0 0 0.1"/>
<geometry><box size="0.1 0.1 0.2"/></geometry></collision></link>
<joint name="j" type="prismatic"><parent link="a"/><child link="b"/><axis xyz="1 0 0"/>
<limit lower="-0.5" upper="0.5" velocity="1" effort="1"/></joint></robot>"""

# A valid MoveIt MotionPlanRequest for the Panda (tests/fixtures/mbm/table_pick_panda/request0001.yaml).
MOVEIT_REQUEST = """allowed_planning_time: 60
num_planning_attempts: 2
goal_constraints:
  - joint_constraints:
      - {joint_name: panda_joint1, position: -1.451140183264752}
      - {joint_name: panda_joint2, position: -0.9510103288438848}
      - {joint_name: panda_joint3, position: 2.419034489081648}
      - {joint_name: panda_joint4, position: -1.139058262758865}
      - {joint_name: panda_joint5, position: -2.647403722074262}
      - {joint_name: panda_joint6, position: 2.824576369312635}
      - {joint_name: panda_joint7, position: 0.8869533207576928}
planner_id: BKPIECEGood
start_state:
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]
group_name: panda_arm
"""


def log(*a):
    print(*a, file=sys.stderr, flush=True)


def gz(data):
    return gzip.compress(data, compresslevel=9, mtime=0)


def jdump(v):
    return json.dumps(v, separators=(",", ":")).encode()


def kb(n):
    if n is None:
        return "-"
    if n >= 1 << 20:
        return f"{n / (1 << 20):.2f} MiB"
    if n >= 10 * 1024:
        return f"{n / 1024:.0f} KiB"
    return f"{n} B"


def free_port():
    s = socket.socket()
    s.bind(("127.0.0.1", 0))
    p = s.getsockname()[1]
    s.close()
    return p


# --- a small HTTP/1.1 client over raw sockets ------------------------------------

class HttpError(Exception):
    pass


def _read_response(f, method):
    """Read one response from the buffered socket file f: (status, headers, body)."""
    line = f.readline(65536)
    if not line:
        raise HttpError("connection closed")
    m = re.match(rb"HTTP/1\.[01] (\d{3})", line)
    if not m:
        raise HttpError(f"bad status line {line[:60]!r}")
    status = int(m.group(1))
    headers = {}
    while True:
        h = f.readline(65536)
        if not h:
            raise HttpError("connection closed")
        if h in (b"\r\n", b"\n"):
            break
        k, _, v = h.decode("latin-1").partition(":")
        headers[k.strip().lower()] = v.strip()
    body = b""
    if method == "HEAD" or status in (204, 304) or 100 <= status < 200:
        return status, headers, body
    if headers.get("transfer-encoding", "").lower() == "chunked":
        parts = []
        while True:
            size_line = f.readline(65536)
            if not size_line:
                raise HttpError("connection closed mid-body")
            size = int(size_line.split(b";")[0].strip() or b"0", 16)
            if size == 0:
                while f.readline(65536) not in (b"\r\n", b"\n", b""):
                    pass
                break
            chunk = f.read(size)
            if len(chunk) < size:
                raise HttpError("connection closed mid-body")
            parts.append(chunk)
            f.readline(65536)
        body = b"".join(parts)
    elif "content-length" in headers:
        n = int(headers["content-length"])
        body = f.read(n)
        if len(body) < n:
            raise HttpError("connection closed mid-body")
    else:
        body = f.read()
    return status, headers, body


def build_request(method, path, port, body=b"", headers=None, keep_alive=False):
    hdrs = {"Host": f"127.0.0.1:{port}"}
    if body or method in ("POST", "PUT"):
        hdrs["Content-Type"] = "application/json"
        hdrs["Content-Length"] = str(len(body))
    hdrs["Connection"] = "keep-alive" if keep_alive else "close"
    for k, v in (headers or {}).items():
        hdrs[k] = v
    head = f"{method} {path} HTTP/1.1\r\n" + "".join(f"{k}: {v}\r\n" for k, v in hdrs.items()) + "\r\n"
    return head.encode("latin-1") + body


def http(port, method, path, body=b"", headers=None, timeout=SOCKET_TIMEOUT):
    """One request on its own connection. Returns a dict: status (int, or a
    string: 'connection closed', 'timeout', 'refused', ...), body, headers, t [s]."""
    t0 = time.time()
    try:
        s = socket.create_connection(("127.0.0.1", port), timeout=min(timeout, 10))
    except ConnectionRefusedError:
        return {"status": "refused", "body": b"", "headers": {}, "t": time.time() - t0}
    except OSError as e:
        return {"status": f"connect failed ({e.__class__.__name__})", "body": b"", "headers": {}, "t": time.time() - t0}
    s.settimeout(timeout)
    try:
        try:
            s.sendall(build_request(method, path, port, body, headers))
        except (BrokenPipeError, ConnectionResetError):
            pass   # the server may answer (413) and close before the body is in
        f = s.makefile("rb")
        status, hdrs, data = _read_response(f, method)
        return {"status": status, "body": data, "headers": hdrs, "t": time.time() - t0}
    except socket.timeout:
        return {"status": "timeout", "body": b"", "headers": {}, "t": time.time() - t0}
    except (ConnectionResetError, BrokenPipeError):
        return {"status": "connection closed", "body": b"", "headers": {}, "t": time.time() - t0}
    except HttpError as e:
        return {"status": str(e), "body": b"", "headers": {}, "t": time.time() - t0}
    except OSError as e:
        return {"status": f"error {e.__class__.__name__}", "body": b"", "headers": {}, "t": time.time() - t0}
    finally:
        s.close()


def error_of(body):
    """(code, field, message) of an error body, or None."""
    try:
        e = json.loads(body)["error"]
        return e.get("code"), e.get("field"), e.get("message")
    except Exception:
        return None


def describe_answer(r, limit=160):
    e = error_of(r["body"]) if r["body"] else None
    if e:
        code, field, msg = e
        s = f"{code} field={field}: {msg}"
    elif r["body"]:
        s = r["body"][:limit].decode("utf-8", "replace")
    else:
        s = ""
    s = re.sub(r"\s+", " ", s)
    return s[:limit] + ("..." if len(s) > limit else "")


# --- the server ----------------------------------------------------------------------

ORIG_NOFILE = resource.getrlimit(resource.RLIMIT_NOFILE)


def _child_limits():
    resource.setrlimit(resource.RLIMIT_NOFILE, ORIG_NOFILE)   # the server gets the shell's limit


class Server:
    def __init__(self, binary, tmp, extra=(), env=None, label="main"):
        self.binary, self.tmp, self.extra, self.env, self.label = binary, tmp, list(extra), env, label
        self.proc = None
        self.port = None
        self.starts = 0
        self.log_path = None
        self.deaths = []

    def start(self):
        self.starts += 1
        self.port = free_port()
        data = os.path.join(self.tmp, f"{self.label}-data-{self.starts}")
        self.log_path = os.path.join(self.tmp, f"{self.label}-{self.starts}.log")
        logf = open(self.log_path, "wb")
        env = dict(os.environ, NO_COLOR="1")
        env.pop("NULLPATH_TOKEN", None)
        env.pop("NULLPATH_DATABASE_URL", None)
        if self.env:
            env.update(self.env)
        cmd = [self.binary, "serve", "--addr", f"127.0.0.1:{self.port}", "--data-dir", data] + self.extra
        self.proc = subprocess.Popen(cmd, stdout=logf, stderr=subprocess.STDOUT, env=env,
                                     preexec_fn=_child_limits, start_new_session=True)
        logf.close()
        t0 = time.time()
        while time.time() - t0 < 60:
            if self.proc.poll() is not None:
                raise RuntimeError(f"server exited at start ({self.proc.returncode}): {self.log_tail()}")
            r = http(self.port, "GET", "/healthz", timeout=2)
            if r["status"] == 200:
                return
            time.sleep(0.2)
        self.stop()
        raise RuntimeError("server not healthy within 60 s: " + self.log_tail())

    @property
    def pid(self):
        return self.proc.pid if self.proc else None

    def alive(self):
        return self.proc is not None and self.proc.poll() is None

    def death(self):
        """A description of how the server process ended (None while alive)."""
        if self.alive() or self.proc is None:
            return None
        rc = self.proc.returncode
        how = f"killed by {signal.Signals(-rc).name}" if rc < 0 else f"exit status {rc}"
        return f"{how}; log: {self.log_tail(1)}"

    def log_tail(self, n=3):
        try:
            lines = [l for l in open(self.log_path, errors="replace").read().splitlines() if l.strip()]
            # The most telling line of a crash: an overflow/panic/memory message if any.
            hits = [l for l in lines if re.search(r"overflow|panicked|fatal|abort|out of memory|memory allocation|"
                                                  r"killed|segmentation", l, re.I) and " INFO " not in l]
            pick = (hits[-n:] if hits else lines[-n:])
            return " | ".join(l.strip()[:200] for l in pick)
        except OSError:
            return ""

    def stop(self):
        if self.proc and self.proc.poll() is None:
            self.proc.send_signal(signal.SIGTERM)
            try:
                self.proc.wait(5)
            except subprocess.TimeoutExpired:
                self.proc.kill()
                self.proc.wait(5)

    def kill(self):
        if self.proc and self.proc.poll() is None:
            self.proc.kill()
            try:
                self.proc.wait(10)
            except subprocess.TimeoutExpired:
                pass

    def restart(self):
        self.kill()
        self.start()


def proc_status_kb(pid, key):
    try:
        with open(f"/proc/{pid}/status") as f:
            for line in f:
                if line.startswith(key + ":"):
                    return int(line.split()[1])
    except (OSError, ValueError):
        pass
    return None


class RssSampler(threading.Thread):
    """Samples the current server's VmRSS every 50 ms; peak since reset()."""

    def __init__(self, server):
        super().__init__(daemon=True)
        self.server = server
        self.lock = threading.Lock()
        self.peak_kb = 0
        self.killed_for_rss = None
        self.stopping = False

    def reset(self):
        with self.lock:
            self.peak_kb = proc_status_kb(self.server.pid, "VmRSS") or 0

    def peak_mb(self):
        with self.lock:
            return self.peak_kb / 1024

    def run(self):
        while not self.stopping:
            pid = self.server.pid
            if pid and self.server.alive():
                v = proc_status_kb(pid, "VmRSS")
                if v:
                    with self.lock:
                        self.peak_kb = max(self.peak_kb, v)
                    if v / 1024 > RSS_KILL_MB:
                        self.killed_for_rss = f"probe killed the server at RSS {v / 1024:.0f} MB (> {RSS_KILL_MB} MB)"
                        self.server.kill()
            time.sleep(0.05)


# --- the probe's context: rows, the small plan, restarts --------------------------------

class Probe:
    def __init__(self, binary, tmp, verbose=True):
        self.binary, self.tmp = binary, tmp
        self.server = Server(binary, tmp)
        self.sampler = RssSampler(self.server)
        self.rows = []
        self.small_plan = None
        self.small_desc = None
        self.deadline = float("inf")
        self.case = None
        self.help_text = ""

    # -- setup
    def setup(self):
        self.help_text = subprocess.run([self.binary, "serve", "--help"], capture_output=True,
                                        text=True, timeout=30).stdout
        self.server.start()
        self.sampler.start()
        self.pick_small_plan()

    def pick_small_plan(self):
        cands = [("{\"robot\":\"xarm7\"}", jdump({"robot": "xarm7"}))]
        r = http(self.port, "GET", "/v1/scenarios/study", timeout=30)
        if r["status"] == 200:
            s = json.loads(r["body"])
            s["timing"]["duration"] = 0.1
            cands.append(("the study cut to 0.1 s", jdump(s)))
        best = None
        for desc, body in cands:
            rr = http(self.port, "POST", "/v1/plan", body, timeout=60)
            log(f"small plan candidate {desc}: {rr['status']} in {rr['t']:.3f} s, {len(rr['body'])} bytes")
            if rr["status"] == 200 and (best is None or len(rr["body"]) < best[2]):
                best = (desc, body, len(rr["body"]), rr["t"])
        if best is None:
            raise RuntimeError("no small plan answers 200")
        self.small_desc = f"{best[0]} ({len(best[1])} B; answer {kb(best[2])} in {best[3]:.3f} s)"
        self.small_plan = best[1]

    @property
    def port(self):
        return self.server.port

    def req(self, method, path, body=b"", headers=None, timeout=SOCKET_TIMEOUT):
        timeout = max(1.0, min(timeout, self.deadline - time.time()))
        return http(self.port, method, path, body, headers, timeout)

    # -- rows
    def begin(self):
        self.sampler.reset()

    def worker_free_after(self, t_answer):
        """Seconds from t_answer until a small plan is answered 200 (float), or a string."""
        limit = min(t_answer + WORKER_FREE_LIMIT, self.deadline)
        tries = 0
        while True:
            if not self.server.alive():
                return "server died"
            now = time.time()
            if now >= limit:
                return f">{now - t_answer:.0f}"
            tries += 1
            r = http(self.port, "POST", "/v1/plan", self.small_plan, timeout=max(1.0, min(60.0, limit - now)))
            if r["status"] == 200:
                return time.time() - t_answer
            time.sleep(0.1 if r["status"] == 503 else 0.25)

    def row(self, name, request, size_raw, size_gz, status, t, t_answer=None, note="", free=True, extra=None,
            expect=None, check=None):
        """Finish a row: measure the worker, the RSS; restart a dead server."""
        died = None
        if t_answer is None:
            t_answer = time.time()
        wf = self.worker_free_after(t_answer) if free else "n/a"
        if not self.server.alive():
            died = self.server.death() or "server died"
            if self.sampler.killed_for_rss:
                died = self.sampler.killed_for_rss + "; " + died
                self.sampler.killed_for_rss = None
        peak = self.sampler.peak_mb()
        hwm = proc_status_kb(self.sampler.server.pid, "VmHWM") if not died else None
        r = {
            "case": self.case, "name": name, "request": request,
            "bytes_raw": size_raw, "bytes_gzip": size_gz,
            "status": status, "time_s": None if t is None else round(t, 3),
            "worker_free_after_s": round(wf, 3) if isinstance(wf, float) else wf,
            "peak_rss_mb": round(peak, 1), "vm_hwm_mb": None if hwm is None else round(hwm / 1024, 1),
            "server_died": died is not None, "note": note,
        }
        if extra:
            r.update(extra)
        r["expected"] = expect or "-"
        if check is None:
            r["verdict"] = "FINDING (server died)" if died else "-"
        else:
            try:
                good = check(r)
            except Exception:
                good = False
            if isinstance(good, str) and not died:   # a check may name a verdict of its own
                r["verdict"] = good
            else:
                r["verdict"] = "ok" if good and not died else ("FINDING (server died)" if died else "FINDING")
        if died:
            r["note"] = (note + "; " if note else "") + "SERVER DIED: " + died
            log(f"  server died ({died}); restarting")
            self.server.restart()
        elif isinstance(wf, str) and wf.startswith(">"):
            r["note"] = (r["note"] + "; " if r["note"] else "") + \
                f"worker still busy after {WORKER_FREE_LIMIT:.0f} s: server restarted"
            log("  worker still busy: restarting the server")
            self.server.restart()
        self.rows.append(r)
        log(f"  {name}: {status} in {r['time_s']} s, worker free after {r['worker_free_after_s']}, [{r['verdict']}] "
            f"peak {r['peak_rss_mb']} MB; {r['note'][:200]}")
        self.sampler.reset()
        return r

    def simple(self, name, what, method, path, body, gzip_it=False, headers=None, note_fn=None, timeout=SOCKET_TIMEOUT,
               expect=None, check=None):
        """One request (optionally gzipped), one row."""
        self.begin()
        hdrs = dict(headers or {})
        wire = body
        gzn = None
        if gzip_it:
            wire = gz(body)
            gzn = len(wire)
            hdrs["Content-Encoding"] = "gzip"
        r = self.req(method, path, wire, hdrs, timeout)
        t_ans = time.time()
        note = note_fn(r) if note_fn else describe_answer(r)
        e = error_of(r["body"]) if r["body"] else None
        extra = {"error_code": e[0], "error_field": e[1]} if e else {"error_code": None, "error_field": None}
        return self.row(name, what, len(body), gzn, r["status"], r["t"], t_ans, note, extra=extra,
                        expect=expect, check=check)

    def healthz_row(self, name):
        self.begin()
        r = self.req("GET", "/healthz", timeout=10)
        return self.row(name, "GET /healthz", 0, None, r["status"], r["t"], note=describe_answer(r, 80), free=False,
                        expect="200", check=lambda x: x["status"] == 200)


# --- the cases -----------------------------------------------------------------------

def is4xx(r):
    return isinstance(r["status"], int) and 400 <= r["status"] < 500


def quick(r, answer=2.0, free=2.0):
    wf = r["worker_free_after_s"]
    return r["time_s"] is not None and r["time_s"] <= answer and isinstance(wf, float) and wf <= free


def refused_quickly(status=422, field_has=None):
    """A check: the given status (or any 4xx), naming a field containing field_has, answered within 2 s
    and the worker free within 2 s."""
    def check(r):
        ok = (r["status"] == status) if status else is4xx(r)
        if field_has:
            ok = ok and field_has in (r.get("error_field") or "")
        return ok and quick(r)
    return check


def nested_xml(depth, tag="x"):
    return f"<{tag}>" * depth + f"</{tag}>" * depth


def case_nested_urdf(p):
    urdf = '<robot name="r"><link name="a"/>' + nested_xml(5000) + "</robot>"
    robot = {"urdf": urdf, "base_link": "a", "tip_link": "a"}
    kin = jdump({"robot": robot, "q": []})
    reg = jdump(robot)
    what = "URDF with 5,000 nested empty elements"
    for route, body in (("/v1/kinematics", kin), ("/v1/robots", reg)):
        for gzip_it in (False, True):
            enc = "gzip" if gzip_it else "plain"
            p.simple(f"{route.split('/')[-1]}-{enc}", f"POST {route}: {what} ({enc})", "POST", route, body, gzip_it,
                     expect="4xx (422 naming urdf), alive", check=refused_quickly(None, "urdf"))
            p.healthz_row(f"{route.split('/')[-1]}-{enc}: /healthz after")


def moveit_body(scene_text):
    return jdump({"robot": "panda", "scene": scene_text, "request": MOVEIT_REQUEST, "planner": {"seed": 3}})


def case_nested_yaml_scene(p):
    text = "[" * 250_000 + "]" * 250_000
    p.simple("moveit-gzip", "POST /v1/moveit/plan: scene = YAML of 250,000 nested flow brackets",
             "POST", "/v1/moveit/plan", moveit_body(text), gzip_it=True,
             expect="4xx quickly, worker free < 2 s", check=refused_quickly(None))


def case_nested_yaml_key(p):
    text = "{a: " * 50_000 + "1" + "}" * 50_000
    p.simple("moveit-gzip", "POST /v1/moveit/plan: scene = {a: {a: ...}} (unknown key a) 50,000 deep",
             "POST", "/v1/moveit/plan", moveit_body(text), gzip_it=True,
             expect="4xx quickly, worker free < 2 s", check=refused_quickly(None))


def chain_urdf(n):
    parts = ['<robot name="chain"><link name="l0"/>']
    for i in range(1, n + 1):
        axis = "0 0 1" if i % 2 else "0 1 0"
        parts.append(f'<joint name="j{i}" type="revolute"><parent link="l{i - 1}"/><child link="l{i}"/>'
                     f'<origin xyz="0 0 0.05"/><axis xyz="{axis}"/>'
                     f'<limit lower="-1.5" upper="1.5" velocity="1" effort="1"/></joint><link name="l{i}"/>')
    parts.append("</robot>")
    return "".join(parts)


def case_long_chain(n):
    def run(p):
        body = jdump({"robot": {"urdf": chain_urdf(n), "base_link": "l0", "tip_link": f"l{n}"}, "q": [0.0] * n})
        p.simple("kinematics", f"POST /v1/kinematics: inline URDF chain of {n:,} revolute joints",
                 "POST", "/v1/kinematics", body, gzip_it=False,
                 expect="422 quickly (joint cap)", check=refused_quickly(422))
    return run


def boxed_goal_spec(time_limit):
    """A goal task with no solution: a one-joint prismatic robot whose box must
    cross a wall that spans its whole stroke (start and goal both clear)."""
    return {
        "robot": {"urdf": TWO_URDF, "base_link": "a", "tip_link": "b"},
        "start": {"q": [-0.4]},
        "goal": {"q": [0.4]},
        "obstacles": [{"name": "wall", "shape": "box", "center": [0, 0, 0.1], "half_extents": [0.01, 2, 2]}],
        "planner": {"seed": 1, "time_limit_s": time_limit},
    }


def case_planner_deadline(p):
    def note(r):
        s = describe_answer(r, 120)
        try:
            rep = json.loads(r["body"])["report"]
            s = f"solved={rep.get('solved')} failure={rep.get('failure')!r} nodes={rep.get('nodes')}"
        except Exception:
            pass
        return s
    body60 = jdump(boxed_goal_spec(60))
    p.simple("time_limit_60", "POST /v1/plan: unsolvable goal task (wall across a 1-joint stroke), planner.time_limit_s 60",
             "POST", "/v1/plan", body60, note_fn=note, timeout=150,
             expect="422 on planner.time_limit_s", check=lambda r: r["status"] == 422
             and r.get("error_field") == "planner.time_limit_s")
    # Two at once with 29 s.
    body29 = jdump(boxed_goal_spec(29))
    p.begin()
    results = [None, None]

    def one(i):
        results[i] = p.req("POST", "/v1/plan", body29, timeout=150)
        results[i]["done"] = time.time()
    ts = [threading.Thread(target=one, args=(i,), daemon=True) for i in range(2)]
    for t in ts:
        t.start()
    for t in ts:
        t.join(160)
    got = [r for r in results if r]
    t_ans = max((r["done"] for r in got), default=time.time())
    status = "/".join(str(r["status"]) for r in got) if got else "no answer"
    times = max((r["t"] for r in got), default=None)
    p.row("time_limit_29_x2", "2 concurrent POST /v1/plan: the same task, planner.time_limit_s 29",
          len(body29), None, status, times, t_ans, " || ".join(note(r) for r in got),
          extra={"times_s": [round(r["t"], 3) for r in got], "statuses": [r["status"] for r in got]},
          expect="200 (no solution) or 503; worker free < 2 s",
          check=lambda r: len(r["statuses"]) == 2 and all(x in (200, 503) for x in r["statuses"])
          and isinstance(r["worker_free_after_s"], float) and r["worker_free_after_s"] <= 2)


def case_nested_srdf(p):
    srdf = '<robot name="two">' + nested_xml(100_000, "a") + "</robot>"
    body = jdump({"urdf": TWO_URDF, "srdf": srdf, "base_link": "a", "tip_link": "b"})
    p.simple("robots", "POST /v1/robots: valid 2-link URDF, SRDF nested 100,000 deep", "POST", "/v1/robots", body,
             expect="422 naming srdf quickly", check=refused_quickly(422, "srdf"))
    body = jdump({"robot": {"urdf": TWO_URDF, "srdf": srdf, "base_link": "a", "tip_link": "b"}, "q": [0.0]})
    p.simple("kinematics", "POST /v1/kinematics: the same robot inline", "POST", "/v1/kinematics", body,
             expect="422 naming robot.srdf quickly", check=refused_quickly(422, "srdf"))


def case_mesh_identical(p):
    mesh = {"name": "m", "shape": "mesh", "vertices": [[1.0, 1.0, 1.0], [1.1, 1.0, 1.0], [1.0, 1.1, 1.0]],
            "triangles": [[0, 1, 2]] * 50_000}
    body = jdump({"robot": "xarm7", "q": READY_Q, "obstacles": [mesh], "link_radius": 0.063})
    p.simple("clearance", "POST /v1/clearance: mesh of 50,000 identical triangles", "POST", "/v1/clearance", body,
             gzip_it=False, expect="answered within 1 s (repeated faces are dropped)",
             check=lambda r: r["status"] == 200 and quick(r, answer=1.0))


def case_sliver(p):
    # One triangle 1 m long and 2e-12 m high: area 1e-12 m^2.
    mesh = {"name": "sliver", "shape": "mesh",
            "vertices": [[1.0, 1.0, 1.0], [2.0, 1.0, 1.0], [1.5, 1.0 + 2e-12, 1.0]], "triangles": [[0, 1, 2]]}
    body = jdump({"robot": "xarm7", "q": READY_Q, "obstacles": [mesh], "link_radius": 0.063})
    p.simple("clearance", "POST /v1/clearance: one mesh triangle 1 m x 2e-12 m (area 1e-12 m^2)",
             "POST", "/v1/clearance", body, expect="422", check=refused_quickly(422, "obstacles[0]"))


def spheres_body(n=10_000):
    obs = []
    side = 22
    for i in range(n):
        x, y, z = i % side, (i // side) % side, i // (side * side)
        obs.append({"shape": "sphere", "center": [round(1.5 + 0.05 * x, 2), round(-0.5 + 0.05 * y, 2),
                                                  round(0.05 * z, 2)], "radius": 0.01})
    return jdump({"robot": "xarm7", "q": READY_Q, "obstacles": obs, "link_radius": 0.063})


def case_clearance_nonreaders(p, clients=30, hold=20.0):
    body = spheres_body()
    wire = gz(body)
    head = (f"POST /v1/clearance HTTP/1.1\r\nHost: 127.0.0.1:{p.port}\r\nContent-Type: application/json\r\n"
            f"Content-Encoding: gzip\r\nContent-Length: {len(wire)}\r\n\r\n").encode()
    # One client that reads: the answer's size (what each stalled client leaves the server holding).
    one = p.req("POST", "/v1/clearance", wire, {"Content-Encoding": "gzip"}, timeout=60)
    one_note = f"a reading client's answer: {one['status']}, {kb(len(one['body']))} in {one['t']:.2f} s"
    p.begin()
    socks, errors = [], 0
    t0 = time.time()
    for _ in range(clients):
        try:
            s = socket.create_connection(("127.0.0.1", p.port), timeout=10)
            s.setsockopt(socket.SOL_SOCKET, socket.SO_RCVBUF, 4096)
            s.settimeout(10)
            s.sendall(head + wire)
            socks.append(s)
        except OSError:
            errors += 1
    # Hold without reading.
    while time.time() - t0 < hold and time.time() < p.deadline:
        time.sleep(0.2)
        if not p.server.alive():
            break
    held_peak = p.sampler.peak_mb()
    # What each client got: its status line (first bytes), or EOF/RST, or nothing.
    stat = {}
    for s in socks:
        s.settimeout(2)
        try:
            data = s.recv(64)
            k = data[9:12].decode() if data.startswith(b"HTTP/1.") else ("EOF" if not data else "other")
        except socket.timeout:
            k = "nothing"
        except (ConnectionResetError, OSError):
            k = "RST"
        stat[k] = stat.get(k, 0) + 1
        s.close()
    t_ans = time.time()
    status = ", ".join(f"{k}: {v}" for k, v in sorted(stat.items())) + (f", connect/send errors: {errors}" if errors else "")
    p.row("30-clients", f"{clients} clients POST /v1/clearance with 10,000 spheres (gzip), never read, held {hold:.0f} s",
          len(body), len(wire), status, t_ans - t0, t_ans,
          note=f"peak RSS while held {held_peak:.0f} MB (first bytes each client could read afterwards: {status}); "
               f"{one_note}",
          extra={"client_first_bytes": stat, "answer_bytes": len(one["body"]), "held_peak_mb": round(held_peak, 1)},
          expect="peak RSS < 1 GB (answers held within the memory budget; 503 busy past it)",
          check=lambda r: r["held_peak_mb"] < 1024)


def scene_body(i, target=1_000_000):
    rnd = random.Random(i)
    obs = []
    for k in range(10_000):
        obs.append({"name": f"o{k:05d}", "shape": "sphere",
                    "center": [round(rnd.uniform(1.5, 3), 6), round(rnd.uniform(-1, 1), 6), round(rnd.uniform(0, 1), 6)],
                    "radius": round(rnd.uniform(0.01, 0.02), 6)})
    base = {"description": "", "obstacles": obs}
    n = len(jdump(base))
    base["description"] = "d" * max(0, target - n)
    return jdump(base)


def _count_scenes(body):
    try:
        return len(json.loads(body)["scenes"])
    except Exception:
        return None


def case_scene_listing(p, count=300):
    p.begin()
    t0 = time.time()
    accepted, first_refusal, put_times = 0, None, []
    size = None
    for i in range(count):
        if time.time() > p.deadline - 120:
            first_refusal = first_refusal or "stopped: case deadline"
            break
        body = scene_body(i)
        size = len(body)
        r = p.req("PUT", f"/v1/scenes/probe_{i:04d}", body, timeout=60)
        put_times.append(r["t"])
        if r["status"] in (200, 201):
            accepted += 1
        else:
            first_refusal = f"PUT #{i + 1}: {r['status']} {describe_answer(r, 120)}"
            break
        if not p.server.alive():
            break
    t_put = time.time()
    p.row("put", f"PUT /v1/scenes/probe_NNNN x{count}, 10,000 spheres each",
          size, None, f"{accepted} accepted" + (f"; first refusal {first_refusal}" if first_refusal else ""),
          t_put - t0, t_put, note=f"PUT time mean {sum(put_times) / max(1, len(put_times)):.3f} s, max {max(put_times or [0]):.3f} s",
          extra={"accepted": accepted, "first_refusal": first_refusal})
    # 4 concurrent listings.
    p.begin()
    res = [None] * 4

    def one(i):
        res[i] = p.req("GET", "/v1/scenes", timeout=120)
    ts = [threading.Thread(target=one, args=(i,), daemon=True) for i in range(4)]
    for t in ts:
        t.start()
    for t in ts:
        t.join(130)
    got = [r for r in res if r]
    sizes = [len(r["body"]) for r in got]
    n_listed = None
    try:
        d = json.loads(got[0]["body"])
        n_listed = len(d.get("scenes", []))
        keys = sorted(d.keys())
        item_keys = sorted(d["scenes"][0].keys()) if d.get("scenes") else []
    except Exception:
        keys, item_keys = [], []
    p.row("list-x4", "4 concurrent GET /v1/scenes", 0, None, "/".join(str(r["status"]) for r in got),
          max((r["t"] for r in got), default=None), None,
          note=f"answer sizes {', '.join(kb(s) for s in sizes)}; {n_listed} scenes listed; top keys {keys}; "
               f"item keys {item_keys}",
          extra={"answer_bytes": sizes, "paged": "next_cursor" in keys},
          expect="paged (limit, cursor), small answers",
          check=lambda r: r["paged"] and len(sizes) == 4 and max(sizes) < (1 << 20))
    # Walk the pages (next_cursor) to count what the store kept.
    p.begin()
    total, pages, cursor, t0 = 0, 0, None, time.time()
    last = None
    while pages < 100 and time.time() < p.deadline - 30:
        r = p.req("GET", "/v1/scenes" + (f"?cursor={cursor}" if cursor else ""), timeout=60)
        last = r
        if r["status"] != 200:
            break
        try:
            d = json.loads(r["body"])
        except ValueError:
            break
        pages += 1
        total += len(d.get("scenes", []))
        cursor = d.get("next_cursor")
        if not cursor:
            break
    p.row("list-all-pages", "GET /v1/scenes, following next_cursor", 0, None,
          last["status"] if last else "-", time.time() - t0, None,
          note=f"{total} scenes in {pages} pages (stored by the probe: {accepted})", free=False,
          extra={"scenes_listed": total, "pages": pages},
          expect="a retention limit (a PUT refused past 256 scenes or 256 MiB)",
          check=lambda r: True if (first_refusal is not None and " 507 " in f" {first_refusal} ") else
          f"FINDING (no PUT refused with 507: {r['scenes_listed']} of {count} x 1 MB kept)")
    # Paging asked for by the fix: does ?limit=1 page?
    r = p.req("GET", "/v1/scenes?limit=1", timeout=60)
    p.row("list-limit1", "GET /v1/scenes?limit=1", 0, None, r["status"], r["t"],
          note=f"answer {kb(len(r['body']))}: {describe_answer(r, 100)}", free=False,
          extra={"scenes_in_answer": _count_scenes(r["body"])},
          expect="200 with 1 scene", check=lambda x: x["status"] == 200 and x["scenes_in_answer"] == 1)


def case_metrics_methods(p, n=3000, mlen=8000):
    rnd = random.Random(1)
    p.begin()
    t0 = time.time()
    statuses = {}
    sock, f = None, None
    sent_bytes = 0
    for i in range(n):
        if time.time() > p.deadline - 60 or not p.server.alive():
            break
        method = "".join(rnd.choice(string.ascii_uppercase) for _ in range(mlen))
        path = "/" + "".join(rnd.choice(string.ascii_lowercase) for _ in range(12))
        data = build_request(method, path, p.port, keep_alive=True)
        sent_bytes += len(data)
        for attempt in range(2):
            try:
                if sock is None:
                    sock = socket.create_connection(("127.0.0.1", p.port), timeout=30)
                    f = sock.makefile("rb")
                sock.sendall(data)
                st, hd, _ = _read_response(f, method)
                statuses[st] = statuses.get(st, 0) + 1
                if hd.get("connection", "").lower() == "close":
                    sock.close()
                    sock = None
                break
            except (OSError, HttpError) as e:
                if sock:
                    sock.close()
                sock = None
                if attempt == 1:
                    k = f"error {e.__class__.__name__}"
                    statuses[k] = statuses.get(k, 0) + 1
    if sock:
        sock.close()
    t_sent = time.time()
    p.row("requests", f"{n:,} requests, random {mlen:,}-letter methods, random paths (keep-alive)",
          sent_bytes, None, ", ".join(f"{k}: {v}" for k, v in statuses.items()), t_sent - t0, t_sent,
          note=f"{n / max(1e-9, t_sent - t0):.0f} requests/s", extra={"statuses": {str(k): v for k, v in statuses.items()}})
    p.begin()
    r = p.req("GET", "/metrics", timeout=120)
    body = r["body"]
    lines = body.count(b"\n")
    p.row("metrics", "GET /metrics", 0, None, r["status"], r["t"],
          note=f"/metrics {kb(len(body))}, {lines} lines", extra={"metrics_bytes": len(body)},
          expect="200, under 1 MB", check=lambda x: x["status"] == 200 and x["metrics_bytes"] < 1_000_000)


def case_token_spaces(p):
    if "--token" in p.help_text:
        srv = Server(p.binary, p.tmp, extra=["--token", "secret"], label="token")
    else:   # fall back to the variable
        srv = Server(p.binary, p.tmp, env={"NULLPATH_TOKEN": "secret"}, label="token")
    srv.start()
    p.sampler.server = srv   # the RSS column follows the token server here
    try:
        for name, value in (("trailing-space", "Bearer secret "), ("double-space", "Bearer  secret"),
                            ("tab", "Bearer\tsecret"), ("lowercase-scheme", "bearer secret"),
                            ("exact", "Bearer secret"), ("none", None)):
            hdrs = {"Authorization": value} if value is not None else {}
            p.begin()
            r = http(srv.port, "GET", "/v1/robots", headers=hdrs, timeout=30)
            # The scheme is case-insensitive (RFC 9110 11.1): "bearer" is a valid spelling.
            expect = {"exact": "200", "lowercase-scheme": "200"}.get(name, "401")
            check = lambda x, e=expect: str(x["status"]) == e
            if name == "trailing-space":
                # hyper's parser (httparse) trims trailing whitespace off every header value
                # (RFC 9110 5.5: it is not part of the value), so the service sees "Bearer secret".
                check = lambda x: True if x["status"] == 401 else \
                    "differs: 200, the space never reaches the app (httparse trims header values)"
            p.row(name, f"token server: GET /v1/robots, Authorization: {value!r}", 0, None, r["status"], r["t"],
                  note="" if str(r["status"]) == expect else describe_answer(r, 80),
                  free=False, expect=expect, check=check)
    finally:
        p.sampler.server = p.server
        srv.stop()


def case_unknown_robot(p):
    p.begin()
    reg = jdump({"urdf": TWO_URDF, "base_link": "a", "tip_link": "b"})
    r = p.req("POST", "/v1/robots", reg, timeout=60)
    rid = None
    try:
        rid = json.loads(r["body"])["id"]
    except Exception:
        pass
    p.row("register", "POST /v1/robots: the 2-link robot", len(reg), None, r["status"], r["t"], note=f"id {rid}", free=False)
    p.begin()
    body = jdump({"robot": "nosuch"})
    r2 = p.req("POST", "/v1/plan", body, timeout=60)
    e = error_of(r2["body"]) or (None, None, "")
    msg = e[2] or ""
    leaks = [x for x in ("xarm7", "panda") if x in msg]
    p.row("plan-nosuch", "POST /v1/plan {\"robot\":\"nosuch\"}", len(body), None, r2["status"], r2["t"],
          expect="404, registered id not listed",
          check=lambda x: x["status"] == 404 and not x["registered_id_in_message"],
          note=f"the registered id {'IS' if rid and rid in msg else 'is not'} in the "
               f"message; built-in names in it: {leaks or 'none'}; message: {msg[:150]!r}",
          extra={"message": msg, "registered_id_in_message": bool(rid and rid in msg), "builtin_names_in_message": leaks},
          free=False)
    if rid:
        p.req("DELETE", f"/v1/robots/{rid}", timeout=30)


def case_connection_cap(p):
    has_flag = "--max-connections" in p.help_text
    m = None
    if has_flag:
        i = p.help_text.index("--max-connections")
        m = re.search(r"\[default: (\d+)\]", p.help_text[i:i + 600])
    n = int(m.group(1)) + 10 if m else 1100
    p.begin()
    socks, conn_err = [], {}
    t0 = time.time()
    for _ in range(n):
        try:
            s = socket.create_connection(("127.0.0.1", p.port), timeout=5)
            s.setblocking(False)
            socks.append(s)
        except OSError as e:
            k = e.__class__.__name__
            conn_err[k] = conn_err.get(k, 0) + 1
    t_open = time.time() - t0
    time.sleep(1.0)
    fds = None
    try:
        fds = len(os.listdir(f"/proc/{p.server.pid}/fd"))
    except OSError:
        pass
    h_during = http(p.port, "GET", "/healthz", timeout=10)

    def classify(among):
        """What each idle connection of `among` has seen within 3 s: an HTTP status, EOF/RST or nothing."""
        poller = select.poll()
        by_fd = {s.fileno(): s for s in among}
        for fd in by_fd:
            poller.register(fd, select.POLLIN | select.POLLERR | select.POLLHUP)
        got = {}
        end = time.time() + 3
        while len(got) < len(by_fd) and time.time() < end:
            events = poller.poll(200)
            if not events:
                break
            for fd, _ in events:
                s = by_fd[fd]
                try:
                    data = s.recv(64)
                    got[fd] = ("HTTP " + data[9:12].decode()) if data.startswith(b"HTTP/1.") else (
                        "closed (EOF)" if not data else "other data")
                except BlockingIOError:
                    continue
                except OSError:
                    got[fd] = "closed (RST)"
                poller.unregister(fd)
        return {fd: got.get(fd, "open, no data") for fd in by_fd}

    def count(per_fd):
        c = {}
        for k in per_fd.values():
            c[k] = c.get(k, 0) + 1
        return c
    first = classify(socks)
    cls = count(first)
    # After the header timeout (default 10 s) idle connections should have been closed.
    time.sleep(max(0.0, 12.0 - (time.time() - t0)))
    still = [s for s in socks if first[s.fileno()] == "open, no data"]
    cls_late = count(classify(still))
    for s in socks:
        s.close()
    time.sleep(1.0)
    p.begin()
    h_after = http(p.port, "GET", "/healthz", timeout=10)
    lim = ""
    try:
        lim = [l for l in open(f"/proc/{p.server.pid}/limits") if l.startswith("Max open files")][0].split()[3]
    except (OSError, IndexError):
        pass
    fmt = lambda c: ", ".join(f"{k}: {v}" for k, v in sorted(c.items()))
    p.row("idle", f"{n} idle TCP connections (no --max-connections flag)" if not has_flag else
          f"{n} idle TCP connections (--max-connections + 10)", 0, None,
          f"after 1 s: {fmt(cls)}" + (f"; connect errors {conn_err}" if conn_err else ""), t_open, None,
          note=f"server fds {fds} (its RLIMIT_NOFILE {lim}); /healthz with them open: {h_during['status']} in "
               f"{h_during['t']:.2f} s; at 12 s, of the {len(still)} open ones: {fmt(cls_late)}; /healthz after closing: {h_after['status']} in "
               f"{h_after['t']:.2f} s",
          extra={"after_1s": cls, "after_12s": cls_late, "healthz_during": h_during["status"],
                 "healthz_after": h_after["status"], "server_fds": fds, "connect_errors": conn_err},
          expect="excess get 503 or are refused; /healthz 200 after",
          check=lambda x: (x["after_1s"].get("HTTP 503", 0) > 0 or sum(conn_err.values()) > 0)
          and x["healthz_after"] == 200)


CASES = [
    ("nested_urdf", case_nested_urdf, 300),
    ("nested_yaml_scene", case_nested_yaml_scene, 300),
    ("nested_yaml_key", case_nested_yaml_key, 300),
    ("long_chain_3000", case_long_chain(3000), 300),
    ("long_chain_200", case_long_chain(200), 300),
    ("planner_deadline", case_planner_deadline, 600),
    ("nested_srdf", case_nested_srdf, 300),
    ("mesh_identical_triangles", case_mesh_identical, 300),
    ("clearance_nonreaders", case_clearance_nonreaders, 300),
    ("scene_listing", case_scene_listing, 900),
    ("metrics_methods", case_metrics_methods, 300),
    ("sliver_triangle", case_sliver, 200),
    ("token_spaces", case_token_spaces, 120),
    ("unknown_robot", case_unknown_robot, 120),
    ("connection_cap", case_connection_cap, 200),
]


def run_case(p, name, fn, deadline_s):
    p.case = name
    p.deadline = time.time() + deadline_s
    if not p.server.alive():
        p.server.restart()
    log(f"== {name} (deadline {deadline_s} s)")
    n_before = len(p.rows)
    exc = []

    def target():
        try:
            fn(p)
        except Exception as e:   # a probe bug must not stop the other cases
            exc.append(e)
    t = threading.Thread(target=target, daemon=True)
    t.start()
    t.join(deadline_s + 30)
    if t.is_alive():
        log(f"  {name}: past its deadline: killing the server")
        p.server.kill()
        t.join(60)
        p.rows.append({"case": name, "name": "deadline", "request": "-", "bytes_raw": None, "bytes_gzip": None,
                       "status": "case deadline exceeded", "time_s": None, "worker_free_after_s": None,
                       "peak_rss_mb": round(p.sampler.peak_mb(), 1), "vm_hwm_mb": None, "server_died": False,
                       "note": "the probe killed the server", "expected": "-",
                       "verdict": "FINDING (case deadline exceeded)"})
        p.server.restart()
    if exc:
        p.rows.append({"case": name, "name": "probe error", "request": "-", "bytes_raw": None, "bytes_gzip": None,
                       "status": "probe error", "time_s": None, "worker_free_after_s": None,
                       "peak_rss_mb": round(p.sampler.peak_mb(), 1), "vm_hwm_mb": None,
                       "server_died": not p.server.alive(), "note": repr(exc[0])[:300],
                       "expected": "-", "verdict": "probe error"})
    if len(p.rows) == n_before:
        log(f"  {name}: no rows")
    p.deadline = float("inf")


def fmt_table(rows):
    cols = [("case/name", lambda r: f"{r['case']}/{r['name']}"),
            ("request [raw / gzip]", lambda r: f"{r['request'][:70]} [{kb(r['bytes_raw'])}"
                                               + (f" / {kb(r['bytes_gzip'])}]" if r['bytes_gzip'] else "]")),
            ("status", lambda r: str(r["status"])),
            ("time [s]", lambda r: "-" if r["time_s"] is None else f"{r['time_s']:.3f}"),
            ("worker free after [s]", lambda r: (f"{r['worker_free_after_s']:.3f}"
                                                 if isinstance(r["worker_free_after_s"], float)
                                                 else str(r["worker_free_after_s"] or "-"))),
            ("peak RSS [MB]", lambda r: f"{r['peak_rss_mb']:.0f}"),
            ("VmHWM [MB]", lambda r: "-" if r["vm_hwm_mb"] is None else f"{r['vm_hwm_mb']:.0f}"),
            ("expected after the fix", lambda r: r.get("expected", "-")),
            ("verdict", lambda r: r.get("verdict", "-"))]
    cells = [[f(r) for _, f in cols] for r in rows]
    widths = [max(len(h), *(min(len(c[i]), 90) for c in cells)) if cells else len(h) for i, (h, _) in enumerate(cols)]
    out = [" | ".join(h.ljust(w) for (h, _), w in zip(cols, widths)),
           "-+-".join("-" * w for w in widths)]
    for r, c in zip(rows, cells):
        out.append(" | ".join(x[:90].ljust(w) for x, w in zip(c, widths)))
        if r.get("note"):
            out.append("    note: " + r["note"])
    return "\n".join(out)


def summary(rows):
    """Per case: FINDING when a row is not what the fix expects, else ok."""
    cases = {}
    for r in rows:
        cases.setdefault(r["case"], []).append(r.get("verdict", "-"))
    out = {}
    for c, vs in cases.items():
        bad = [v for v in vs if v.startswith("FINDING") or v == "probe error"]
        differs = [v for v in vs if v.startswith("differs")]
        out[c] = (f"REPRODUCES ({len(bad)} of {len(vs)} rows: {', '.join(sorted(set(bad)))})" if bad
                  else "ok (as expected after the fix)" + (f"; {'; '.join(differs)}" if differs else ""))
    return out


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("binary")
    ap.add_argument("--case", action="extend", nargs="+", default=[], metavar="NAME")
    ap.add_argument("--json", action="store_true", help="print the rows as JSON instead of the table")
    ap.add_argument("--json-file", metavar="PATH", help="also write the JSON rows to PATH")
    ap.add_argument("--keep", action="store_true", help="keep the temporary directory (server logs)")
    ap.add_argument("--list", action="store_true", help="list the case names")
    a = ap.parse_args()
    names = [n for n, _, _ in CASES]
    if a.list:
        print("\n".join(names))
        return 0
    unknown = [c for c in a.case if c not in names]
    if unknown:
        ap.error(f"unknown case(s) {unknown}; cases: {', '.join(names)}")
    binary = os.path.abspath(a.binary)
    if not os.access(binary, os.X_OK):
        ap.error(f"{binary} is not an executable")
    soft, hard = ORIG_NOFILE
    want = min(hard if hard != resource.RLIM_INFINITY else 65536, 65536)
    if soft < want:
        resource.setrlimit(resource.RLIMIT_NOFILE, (want, hard))
    tmp = tempfile.mkdtemp(prefix="hostile_probe.")
    p = Probe(binary, tmp)
    t_start = time.time()
    try:
        p.setup()
        log(f"server pid {p.server.pid} on port {p.port}; small plan: {p.small_desc}")
        for name, fn, dl in CASES:
            if a.case and name not in a.case:
                continue
            run_case(p, name, fn, dl)
    finally:
        final_hwm = proc_status_kb(p.server.pid, "VmHWM") if p.server.alive() else None
        p.sampler.stopping = True
        p.server.stop()
        if a.keep:
            log(f"kept {tmp}")
        else:
            shutil.rmtree(tmp, ignore_errors=True)
    meta = {"binary": binary, "small_plan": p.small_desc, "server_restarts": p.server.starts - 1,
            "probe_seconds": round(time.time() - t_start, 1),
            "final_vm_hwm_mb": None if final_hwm is None else round(final_hwm / 1024, 1)}
    doc = {"meta": meta, "summary": summary(p.rows), "rows": p.rows}
    if a.json_file:
        with open(a.json_file, "w") as f:
            json.dump(doc, f, indent=1, default=str)
    if a.json:
        print(json.dumps(doc, indent=1, default=str))
    else:
        print(f"binary: {binary}\nsmall plan: {p.small_desc}\nserver (re)starts: {p.server.starts}, "
              f"probe time {meta['probe_seconds']} s, VmHWM of the last server at the end: "
              f"{meta['final_vm_hwm_mb']} MB\n")
        print(fmt_table(p.rows))
        print("\nsummary:")
        for c, v in summary(p.rows).items():
            print(f"  {c:26s} {v}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
