#!/usr/bin/env python3
"""Load on two replicas, one killed mid-way: no stored plan may be lost.

Usage: replica_load.py URL_A URL_B PID_A SPEC_FILE

Eight client threads POST /v1/plans (SPEC_FILE) for 8 s, alternating between
the replicas; at 3 s replica A is killed with SIGKILL. Afterwards every plan
that either replica answered 201 for must be readable through B
(GET /v1/plans/{id} 200 with the same report). Prints requests, answers and
errors by class, p50/p99 latency of the 201s; the last line is the summary.
Exits 1 if a stored plan is missing or B answered a 5xx.
"""

import http.client
import json
import os
import signal
import sys
import threading
import time
import urllib.parse

URL_A, URL_B, PID_A, SPEC = sys.argv[1], sys.argv[2], int(sys.argv[3]), sys.argv[4]
BODY = open(SPEC, "rb").read()
RUN_S, KILL_AT_S, THREADS = 8.0, 3.0, 8

lock = threading.Lock()
stored = []  # (replica, id, report)
classes = {}  # "A 201", "B 503", "A connection refused", ...
latencies = []


def count(key):
    with lock:
        classes[key] = classes.get(key, 0) + 1


def post(base):
    u = urllib.parse.urlsplit(base)
    conn = http.client.HTTPConnection(u.hostname, u.port, timeout=30)
    try:
        conn.request("POST", "/v1/plans", BODY, {"Content-Type": "application/json"})
        resp = conn.getresponse()
        return resp.status, resp.read()
    finally:
        conn.close()


def client(i, t0):
    n = 0
    while time.monotonic() - t0 < RUN_S:
        name, base = ("A", URL_A) if (i + n) % 2 == 0 else ("B", URL_B)
        n += 1
        started = time.monotonic()
        try:
            status, body = post(base)
        except ConnectionRefusedError:
            count(f"{name} connection refused")
            continue
        except (ConnectionResetError, http.client.RemoteDisconnected, BrokenPipeError):
            count(f"{name} connection reset")
            continue
        except OSError as e:
            count(f"{name} {type(e).__name__}")
            continue
        count(f"{name} {status}")
        if status == 201:
            d = json.loads(body)
            with lock:
                stored.append((name, d["id"], d["report"]))
                latencies.append(time.monotonic() - started)


def main():
    t0 = time.monotonic()
    threads = [threading.Thread(target=client, args=(i, t0)) for i in range(THREADS)]
    for t in threads:
        t.start()
    time.sleep(KILL_AT_S)
    os.kill(PID_A, signal.SIGKILL)
    killed_at = time.monotonic() - t0
    for t in threads:
        t.join()

    missing = []
    for _, pid, report in stored:
        u = urllib.parse.urlsplit(URL_B)
        conn = http.client.HTTPConnection(u.hostname, u.port, timeout=30)
        conn.request("GET", f"/v1/plans/{pid}")
        resp = conn.getresponse()
        body = resp.read()
        conn.close()
        if resp.status != 200 or json.loads(body)["report"] != report:
            missing.append((pid, resp.status))

    total = sum(classes.values())
    lat = sorted(latencies)
    pct = lambda q: lat[min(len(lat) - 1, int(q * len(lat)))] * 1e3 if lat else float("nan")
    for k in sorted(classes):
        print(f"{k}: {classes[k]}")
    b5xx = sum(v for k, v in classes.items() if k.startswith("B 5"))
    by_a = sum(1 for s in stored if s[0] == "A")
    print(f"A killed at {killed_at:.1f} s; stored plans: {len(stored)} ({by_a} through A), "
          f"re-read through B: {len(stored) - len(missing)}, missing: {len(missing)} {missing[:3]}")
    print(f"{total} requests, {len(stored)} stored (201), {b5xx} 5xx from B, "
          f"{total - len(stored)} other answers/errors; p50 {pct(0.5):.1f} ms, p99 {pct(0.99):.1f} ms; "
          f"lost stored plans: {len(missing)}")
    ok = not missing and b5xx == 0 and len(stored) > 0 and by_a > 0
    sys.exit(0 if ok else 1)


main()
