#!/usr/bin/env bash
# Hostile-input regression tests against the real server on loopback: each
# check is named after a finding it guards (a crash, work that outlived its
# deadline, memory outside the budget, unbounded metrics, and the smaller
# points). Bodies are made by python3 and sent with curl; the checks that
# need raw sockets (clients that never read, many idle connections, odd
# methods) are small python3 programs. Prints `ok - ...` / `FAIL - ...`
# and `N passed, M failed`; exits 1 on any failure. About 90 s.
set -u
cd "$(dirname "$0")/.."

source tests/lib.sh
TMP=$(mktemp -d)
PIDS=()
cleanup() {
    for p in "${PIDS[@]}"; do kill -KILL "$p" 2>/dev/null; wait "$p" 2>/dev/null; done
    rm -rf "$TMP"
}
trap cleanup EXIT

cargo build --release --bin nullpath -q || { fail "cargo build --release"; finish; }
BIN=target/release/nullpath

# serve NAME ARGS...: start a server on a free port; sets PORT_<NAME>, PID_<NAME>.
serve() {
    local name=$1; shift
    local port; port=$(free_port)
    NO_COLOR=1 $BIN serve --addr "127.0.0.1:$port" --data-dir "$TMP/data-$name" "$@" >"$TMP/$name.log" 2>&1 &
    local pid=$!
    PIDS+=("$pid")
    printf -v "PORT_$name" '%s' "$port"; printf -v "PID_$name" '%s' "$pid"
    wait_healthy "http://127.0.0.1:$port" "$pid" || { fail "server $name healthy" "$(tail -n 5 "$TMP/$name.log")"; finish; }
}

# send OUT PORT METHOD PATH [CURL_ARGS...]: sets STATUS and SECS (curl's time_total).
send() {
    local out=$1 port=$2 method=$3 path=$4; shift 4
    read -r STATUS SECS < <(curl -s --max-time 120 -X "$method" -o "$TMP/$out" -w '%{http_code} %{time_total}\n' \
        "$@" "http://127.0.0.1:$port$path" || echo "000 0")
}
# post OUT PORT PATH FILE [gzip]: a JSON body from $TMP/FILE (gzipped on the wire with `gzip`).
post() {
    local out=$1 port=$2 path=$3 file=$4
    if [ "${5:-}" = gzip ]; then
        gzip -9 -c "$TMP/$file" >"$TMP/$file.gz"
        send "$out" "$port" POST "$path" -H 'Content-Type: application/json' -H 'Content-Encoding: gzip' \
            --data-binary "@$TMP/$file.gz"
    else
        send "$out" "$port" POST "$path" -H 'Content-Type: application/json' --data-binary "@$TMP/$file"
    fi
}
# expect_error NAME OUT STATUS FIELD_SUBSTRING [MAX_SECS]: an error body naming the field, in time.
expect_error() {
    local name=$1 out=$2 want=$3 field=$4 most=${5:-2}
    if [ "$STATUS" = "$want" ] && python3 - "$TMP/$out" "$field" "$SECS" "$most" <<'EOF'
import json, sys
e = json.load(open(sys.argv[1]))["error"]
assert isinstance(e["message"], str) and e["message"]
assert sys.argv[2] in (e["field"] or ""), e
assert float(sys.argv[3]) <= float(sys.argv[4])
EOF
    then ok "$name -> $want naming ${field:-the document} in ${SECS} s"
    else fail "$name" "status $STATUS in $SECS s: $(head -c 300 "$TMP/$out")"; fi
}
healthy() {
    send health "$1" GET /healthz
    if [ "$STATUS" = 200 ]; then ok "$2: /healthz 200 after it"; else fail "$2: /healthz after it" "status $STATUS"; fi
}
# A small path run (the study cut to 0.1 s): answered at once on a free worker.
python3 -c 'import json; s = json.load(open("assets/scenarios/study.json")); s["timing"]["duration"] = 0.1
s["output"] = {"sample_dt": 0.05}; json.dump(s, open("'"$TMP"'/small.json", "w"))'

serve a
A=$PORT_a

# --- 1. crash: a deeply nested URDF overflowed the stack ----------------------------
python3 - "$TMP" <<'EOF'
import json, sys
t = sys.argv[1]
urdf = '<robot name="r"><link name="a"/>' + "<x>" * 5000 + "</x>" * 5000 + "</robot>"
robot = {"urdf": urdf, "base_link": "a", "tip_link": "a"}
json.dump({"robot": robot, "q": []}, open(f"{t}/deep_urdf_kin.json", "w"))
json.dump(robot, open(f"{t}/deep_urdf_reg.json", "w"))
spec = json.load(open("assets/scenarios/study.json")); spec["robot"] = robot
json.dump(spec, open(f"{t}/deep_urdf_plan.json", "w"))
json.dump({"robot": robot}, open(f"{t}/deep_urdf_probe.json", "w"))
EOF
post o1 "$A" /v1/kinematics deep_urdf_kin.json gzip
expect_error "nested_urdf_crashed_the_server: /v1/kinematics, 5,000 levels ($(stat -c %s "$TMP/deep_urdf_kin.json.gz") bytes gzipped)" o1 422 robot.urdf
post o2 "$A" /v1/robots deep_urdf_reg.json gzip
expect_error "nested_urdf_crashed_the_server: /v1/robots" o2 422 urdf
post o3 "$A" /v1/plan deep_urdf_plan.json
expect_error "nested_urdf_crashed_the_server: /v1/plan" o3 422 robot.urdf
healthy "$A" "nested_urdf_crashed_the_server"

# --- 2. work past the deadline: deep YAML, long chains, deep SRDF, many triangles --------
python3 - "$TMP" <<'EOF'
import json, sys
t = sys.argv[1]
request = open("tests/fixtures/mbm/table_pick_panda/request0001.yaml").read()
def moveit(scene): return {"robot": "panda", "scene": scene, "request": request}
json.dump(moveit("[" * 250_000 + "]" * 250_000), open(f"{t}/deep_yaml.json", "w"))
json.dump(moveit("{a: " * 50_000 + "1" + "}" * 50_000), open(f"{t}/deep_key.json", "w"))
json.dump(moveit(open("tests/fixtures/mbm/table_pick_panda/scene0001.yaml").read()) | {"request": "[" * 100 + "]" * 100},
          open(f"{t}/deep_request.json", "w"))
open(f"{t}/deep_json.json", "w").write("[" * 100_000 + "]" * 100_000)
def chain(n):
    p = ['<robot name="chain"><link name="l0"/>']
    for i in range(1, n + 1):
        p.append(f'<joint name="j{i}" type="revolute"><parent link="l{i-1}"/><child link="l{i}"/><origin xyz="0 0 0.05"/>'
                 f'<axis xyz="0 0 1"/><limit lower="-1.5" upper="1.5" velocity="1" effort="1"/></joint>'
                 f'<link name="l{i}"><collision><geometry><box size="0.02 0.02 0.05"/></geometry></collision></link>')
    return "".join(p) + "</robot>"
for n in (3000, 200):
    json.dump({"robot": {"urdf": chain(n), "base_link": "l0", "tip_link": f"l{n}"}, "q": [0.0] * n},
              open(f"{t}/chain{n}.json", "w"))
panda = open("assets/robots/panda/panda.urdf").read()
srdf = '<robot name="panda">' + "<a>" * 100_000 + "</a>" * 100_000 + "</robot>"
json.dump({"urdf": panda, "srdf": srdf, "base_link": "panda_link0", "tip_link": "panda_link8"},
          open(f"{t}/deep_srdf.json", "w"))
tri = {"name": "m", "shape": "mesh", "vertices": [[1.0, 1.0, 1.0], [1.1, 1.0, 1.0], [1.0, 1.1, 1.0]],
       "triangles": [[0, 1, 2]] * 50_000}
q = [0, 0.7, 0, 1.5707963267948966, 0, 0.8707963267948966, 0]
json.dump({"robot": "xarm7", "q": q, "obstacles": [tri]}, open(f"{t}/same_tris.json", "w"))
sliver = {"name": "sliver", "shape": "mesh", "vertices": [[1.0, 1.0, 1.0], [11.0, 1.0, 1.0], [6.0, 1.0 + 1e-10, 1.0]],
          "triangles": [[0, 1, 2]]}
json.dump({"robot": "xarm7", "q": q, "obstacles": [sliver]}, open(f"{t}/sliver.json", "w"))
EOF
post o4 "$A" /v1/moveit/plan deep_yaml.json gzip
expect_error "nested_yaml_scene_held_a_worker: 250,000 nested brackets ($(stat -c %s "$TMP/deep_yaml.json.gz") bytes gzipped)" o4 422 scene
post o5 "$A" /v1/moveit/plan deep_key.json gzip
expect_error "nested_unknown_key_was_answered_200: {a: ...} 50,000 deep" o5 422 scene
post o5b "$A" /v1/moveit/plan deep_request.json
expect_error "nested_yaml_request: a MotionPlanRequest 100 deep" o5b 422 request
post o6 "$A" /v1/plan deep_json.json gzip
expect_error "nested_json_body: 100,000 nested arrays" o6 422 request
post o7 "$A" /v1/kinematics chain3000.json
expect_error "long_chain_built_without_end: 3,000 joints ($(stat -c %s "$TMP/chain3000.json") bytes)" o7 422 robot.urdf
post o8 "$A" /v1/kinematics chain200.json
expect_error "long_chain_built_without_end: 200 joints (the joint cap)" o8 422 robot.urdf
post o9 "$A" /v1/robots deep_srdf.json gzip
expect_error "nested_srdf_took_14_s: 100,000 levels" o9 422 srdf
post o10 "$A" /v1/clearance same_tris.json
if [ "$STATUS" = 200 ] && python3 -c "import sys; sys.exit(0 if float('$SECS') < 2.0 else 1)"; then
    ok "identical_triangles_took_5_s: 50,000 copies of one triangle answered 200 in $SECS s"
else fail "identical_triangles_took_5_s" "status $STATUS in $SECS s: $(head -c 200 "$TMP/o10")"; fi
post o11 "$A" /v1/clearance sliver.json
expect_error "sliver_triangle_was_accepted: 10 m x 1e-10 m" o11 422 "obstacles[0].triangles[0]"
healthy "$A" "every refusal above"

# --- the planner's time limit within the server's ----------------------------------------
python3 - "$TMP" <<'EOF'
import json, sys
t = sys.argv[1]
g = json.load(open("assets/scenarios/panda_post_goal.json")); g["planner"] = {"time_limit_s": 60}
json.dump(g, open(f"{t}/goal60.json", "w"))
m = {"robot": "panda", "scene": open("tests/fixtures/mbm/table_pick_panda/scene0001.yaml").read(),
     "request": open("tests/fixtures/mbm/table_pick_panda/request0001.yaml").read(), "planner": {"time_limit_s": 60}}
json.dump(m, open(f"{t}/moveit60.json", "w"))
EOF
post o12 "$A" /v1/plan goal60.json
expect_error "planner_outlived_its_deadline: time_limit_s 60 over the 30 s compute limit" o12 422 planner.time_limit_s
post o13 "$A" /v1/moveit/plan moveit60.json
expect_error "planner_outlived_its_deadline: moveit time_limit_s 60" o13 422 planner.time_limit_s

# --- unknown_robot lists no registered robot ---------------------------------------------
python3 -c 'import json
urdf = """<robot name="two"><link name="a"/><link name="b"/><joint name="j" type="revolute"><parent link="a"/><child link="b"/>
<axis xyz="0 0 1"/><limit lower="-1" upper="1" velocity="1" effort="1"/></joint></robot>"""
json.dump({"urdf": urdf, "base_link": "a", "tip_link": "b"}, open("'"$TMP"'/reg.json", "w"))
s = json.load(open("assets/scenarios/study.json")); s["robot"] = "nosuch"; json.dump(s, open("'"$TMP"'/nosuch.json", "w"))'
post r1 "$A" /v1/robots reg.json
RID=$(python3 -c 'import json, sys; print(json.load(open(sys.argv[1]))["id"])' "$TMP/r1" 2>/dev/null)
post r2 "$A" /v1/plan nosuch.json
if [ -n "$RID" ] && [ "$STATUS" = 404 ] && ! grep -q "$RID" "$TMP/r2" && grep -q '"unknown_robot"' "$TMP/r2"; then
    ok "unknown_robot_listed_other_robots: 404, the registered id not in it"
else fail "unknown_robot_listed_other_robots" "id '$RID', status $STATUS: $(head -c 300 "$TMP/r2")"; fi

# --- listings: paged ---------------------------------------------------------------------
for s in cell_b cell_a cell_c; do
    echo '{"description": "'"$s"'", "obstacles": [{"name": "post", "shape": "sphere", "center": [0.5, 0, 0.3], "radius": 0.05}]}' >"$TMP/$s.json"
    send p_$s "$A" PUT "/v1/scenes/$s" -H 'Content-Type: application/json' --data-binary "@$TMP/$s.json"
done
send l1 "$A" GET '/v1/scenes?limit=2'
CUR=$(python3 -c 'import json, sys; print(json.load(open(sys.argv[1])).get("next_cursor", ""))' "$TMP/l1" 2>/dev/null)
send l2 "$A" GET "/v1/scenes?limit=2&cursor=$CUR"
if python3 - "$TMP/l1" "$TMP/l2" <<'EOF'
import json, sys
a, b = (json.load(open(f)) for f in sys.argv[1:])
assert [s["name"] for s in a["scenes"]] == ["cell_a", "cell_b"] and a["next_cursor"] == "cell_b"
assert [s["name"] for s in b["scenes"]] == ["cell_c"] and "next_cursor" not in b
assert a["scenes"][0]["description"] == "cell_a" and a["scenes"][0]["obstacles"] == 1
EOF
then ok "scene_listing_was_one_answer: GET /v1/scenes pages by name (limit, cursor)"
else fail "scene_listing_was_one_answer" "$(head -c 200 "$TMP/l1") / $(head -c 200 "$TMP/l2")"; fi
send l3 "$A" GET '/v1/scenes?limit=1000'
expect_error "scene listing: limit over 100" l3 400 limit
send l4 "$A" GET '/v1/robots?limit=1'
send l5 "$A" GET "/v1/robots?limit=5&cursor=$(python3 -c 'import json, sys; print(json.load(open(sys.argv[1]))["next_cursor"])' "$TMP/l4" 2>/dev/null)"
if python3 - "$TMP/l4" "$TMP/l5" "$RID" <<'EOF'
import json, sys
a, b = (json.load(open(f)) for f in sys.argv[1:3])
assert [r["name"] for r in a["robots"]] == ["xarm7"] and a["next_cursor"] == "xarm7"
assert b["robots"][0]["name"] == "panda" and b["robots"][-1]["id"] == sys.argv[3] and "next_cursor" not in b
EOF
then ok "robot listing: paged (built-ins first, then registered ids)"
else fail "robot listing: paged" "$(head -c 200 "$TMP/l4") / $(head -c 300 "$TMP/l5")"; fi

# --- 4. metrics: labels from fixed sets --------------------------------------------------
if out=$(python3 - "$A" <<'EOF'
import random, socket, sys, urllib.request
port = int(sys.argv[1]); rng = random.Random(7)
sent = 0
for k in range(3000):
    method = "".join(rng.choice("ABCDEFGHIJKLMNOPQRSTUVWXYZ") for _ in range(8000))
    path = "/" + "".join(rng.choice("abcdefghij") for _ in range(40))
    s = socket.create_connection(("127.0.0.1", port), timeout=10)
    s.sendall(f"{method} {path} HTTP/1.1\r\nHost: x\r\nConnection: close\r\n\r\n".encode())
    try:
        while s.recv(65536): pass
    except OSError: pass
    s.close(); sent += 1
text = urllib.request.urlopen(f"http://127.0.0.1:{port}/metrics", timeout=10).read()
assert len(text) < 1_000_000, len(text)
assert b'method="other"' in text and b"AAAAAAAA" not in text
print(f"{sent} requests with random 8,000-byte methods and random paths; /metrics {len(text)} bytes")
EOF
); then ok "metrics_grew_without_bound: $out"; else fail "metrics_grew_without_bound" "$out"; fi

# --- 3. memory: 30 clients that never read a 10,000-obstacle clearance --------------------
if out=$(python3 - "$A" "$PID_a" <<'EOF'
import gzip, json, socket, sys, threading, time
port, pid = int(sys.argv[1]), int(sys.argv[2])
def rss_kb(key):
    for line in open(f"/proc/{pid}/status"):
        if line.startswith(key): return int(line.split()[1])
obs = [{"shape": "sphere", "center": [1.5 + 0.05 * (i % 22), -0.5 + 0.05 * (i // 22 % 22), 0.05 * (i // 484)],
        "radius": 0.01} for i in range(10_000)]
body = gzip.compress(json.dumps({"robot": "xarm7", "q": [0, 0.7, 0, 1.5707963267948966, 0, 0.8707963267948966, 0],
                                 "obstacles": obs}).encode())
head = (f"POST /v1/clearance HTTP/1.1\r\nHost: x\r\nContent-Type: application/json\r\nContent-Encoding: gzip\r\n"
        f"Content-Length: {len(body)}\r\n\r\n").encode()
peak, stop = [0], [False]
def sample():
    while not stop[0]:
        peak[0] = max(peak[0], rss_kb("VmRSS:")); time.sleep(0.05)
threading.Thread(target=sample, daemon=True).start()
socks = []
for _ in range(30):
    s = socket.create_connection(("127.0.0.1", port), timeout=10)
    s.setsockopt(socket.SOL_SOCKET, socket.SO_RCVBUF, 4096)
    s.sendall(head + body); socks.append(s)
time.sleep(15)
stop[0] = True
firsts = {}
for s in socks:
    s.settimeout(2)
    try:
        d = s.recv(12); k = d[9:12].decode() if d.startswith(b"HTTP/1.") else "closed"
    except OSError: k = "closed"
    firsts[k] = firsts.get(k, 0) + 1; s.close()
mb = peak[0] / 1024
print(f"peak RSS {mb:.0f} MB (the budget is 512 MiB); first bytes: {firsts}")
sys.exit(0 if mb < 1000 else 1)
EOF
); then ok "clearance_answers_outside_the_budget: $out"; else fail "clearance_answers_outside_the_budget" "$out"; fi
healthy "$A" "clearance_answers_outside_the_budget"

# --- a plan that times out frees its worker; scenes capped; connections capped ------------
serve b --timeout-s 2 --max-concurrency 1 --retain-scenes 2 --max-connections 16
B=$PORT_b
python3 - "$TMP" <<'EOF'
import json, sys
# A goal task with no solution: a prismatic joint whose box must cross a
# wall spanning its whole stroke (start and goal both clear).
urdf = """<robot name="two"><link name="a"/><link name="b"><collision><origin xyz="0 0 0.1"/>
<geometry><box size="0.1 0.1 0.2"/></geometry></collision></link>
<joint name="j" type="prismatic"><parent link="a"/><child link="b"/><axis xyz="1 0 0"/>
<limit lower="-0.5" upper="0.5" velocity="1" effort="1"/></joint></robot>"""
json.dump({"robot": {"urdf": urdf, "base_link": "a", "tip_link": "b"}, "start": {"q": [-0.4]}, "goal": {"q": [0.4]},
           "obstacles": [{"name": "wall", "shape": "box", "center": [0, 0, 0.1], "half_extents": [0.01, 2, 2]}],
           "planner": {"seed": 1, "time_limit_s": 2}}, open(f"{sys.argv[1]}/boxed.json", "w"))
EOF
# One worker: a search of 1.5 s runs; a second one waits for the worker
# (0.5 to 1.5 s), starts, and passes its 2 s deadline at 2.5 s: 503. Its
# search is cancelled then, so a small plan right after is answered at once
# (without the cancel it would wait for the search's end at 3 s).
python3 -c 'import json, sys; b = json.load(open(sys.argv[1])); b["planner"]["time_limit_s"] = 1.5
json.dump(b, open(sys.argv[1], "w"))' "$TMP/boxed.json"
post t0 "$B" /v1/plan boxed.json &
T0=$!
sleep 0.5
post t1 "$B" /v1/plan boxed.json
first=$STATUS; t_first=$SECS
post t2 "$B" /v1/plan small.json
wait "$T0" 2>/dev/null
if [ "$first" = 503 ] && [ "$STATUS" = 200 ] && python3 -c "import sys; sys.exit(0 if float('$SECS') < 0.4 else 1)"; then
    ok "planner_outlived_its_deadline: 503 at $t_first s (queued, then past its deadline), then a small plan 200 in $SECS s (one worker)"
else fail "planner_outlived_its_deadline: the worker after a 503" "first $first in $t_first s ($(head -c 120 "$TMP/t1")), then $STATUS in $SECS s"; fi
for s in cell_a cell_b cell_c; do
    send q_$s "$B" PUT "/v1/scenes/$s" -H 'Content-Type: application/json' --data-binary "@$TMP/$s.json"
done
if [ "$(python3 -c 'import json, sys; print(json.load(open(sys.argv[1]))["error"]["code"])' "$TMP/q_cell_c" 2>/dev/null)" = store_full ] \
    && [ "$STATUS" = 507 ]; then ok "scene_count_had_no_cap: the third scene over --retain-scenes 2 -> 507 store_full"
else fail "scene_count_had_no_cap" "status $STATUS: $(head -c 200 "$TMP/q_cell_c")"; fi
if out=$(python3 - "$B" <<'EOF'
import socket, sys, time, urllib.request
port = int(sys.argv[1])
idle = [socket.create_connection(("127.0.0.1", port), timeout=5) for _ in range(16)]
time.sleep(0.3)
extra = socket.create_connection(("127.0.0.1", port), timeout=5)
data = b""
try:
    while chunk := extra.recv(4096): data += chunk
except OSError: pass
assert data.startswith(b"HTTP/1.1 503") and b'"code":"busy"' in data, data[:200]
for s in idle: s.close()
time.sleep(0.3)
assert urllib.request.urlopen(f"http://127.0.0.1:{port}/healthz", timeout=5).status == 200
print("the 17th connection over --max-connections 16 read a 503, /healthz 200 once they closed")
EOF
); then ok "connections_had_no_cap: $out"; else fail "connections_had_no_cap" "$out"; fi

# --- bearer token compared exactly -------------------------------------------------------
NULLPATH_TOKEN=s3cret serve c
for h in 'Bearer  s3cret' 'Bearer s3cret x' 'Bearer s3cre' 'Bearer s3cretX'; do
    send tk "$PORT_c" GET /v1/robots -H "Authorization: $h"
    [ "$STATUS" = 401 ] && ok "token_with_spaces_was_accepted: '$h' -> 401" || fail "token '$h'" "status $STATUS"
done
send tk "$PORT_c" GET /v1/robots -H 'Authorization: Bearer s3cret'
[ "$STATUS" = 200 ] && ok "token: 'Bearer s3cret' -> 200" || fail "token exact" "status $STATUS"

# --- SIGTERM ends the process within the drain timeout, whatever runs --------------------
serve d --drain-timeout-s 1
python3 -c 'import json, sys; b = json.load(open(sys.argv[1])); b["planner"]["time_limit_s"] = 25
json.dump(b, open(sys.argv[1] + ".long", "w"))' "$TMP/boxed.json"
cp "$TMP/boxed.json.long" "$TMP/boxed_long.json"
post bg "$PORT_d" /v1/plan boxed_long.json &
BG=$!
sleep 1
began=$(date +%s.%N)
kill -TERM "$PID_d"
for _ in $(seq 100); do kill -0 "$PID_d" 2>/dev/null || break; sleep 0.05; done
ended=$(date +%s.%N)
if kill -0 "$PID_d" 2>/dev/null; then fail "sigterm_waited_for_the_work" "still running 5 s after SIGTERM"
else ok "sigterm_waited_for_the_work: a 25 s search in flight, exited $(python3 -c "print(f'{$ended - $began:.2f}')") s after SIGTERM (--drain-timeout-s 1)"; fi
wait "$BG" 2>/dev/null
finish
