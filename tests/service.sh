#!/usr/bin/env bash
# Service tests: build `nullpath`, serve it on a free loopback port and check
# the HTTP API with curl (JSON parsed with python3). Prints `ok - ...` /
# `FAIL - ...` per check and `N passed, M failed`; exits 1 on any failure.
set -u
cd "$(dirname "$0")/.."

source tests/lib.sh
TMP=$(mktemp -d)
LOG=$TMP/server.log
SERVER_PID=

cleanup() {
    local rc=$?
    if [ -n "$SERVER_PID" ] && kill -0 "$SERVER_PID" 2>/dev/null; then
        kill "$SERVER_PID" 2>/dev/null; wait "$SERVER_PID" 2>/dev/null
    fi
    if [ "$rc" -ne 0 ] && [ -s "$LOG" ]; then
        echo "--- server log (last 40 lines) ---"; tail -n 40 "$LOG"
    fi
    rm -rf "$TMP"
}
trap cleanup EXIT

body() { head -c 400 "$TMP/$1" 2>/dev/null | tr '\n' ' '; }

# Python prelude: d = the JSON document of argv[1]; helpers for the checks.
PY='import json, math, os, re, sys
def other(name): return json.load(open(os.path.join(os.path.dirname(sys.argv[1]), name)))  # another response
def num(x): return isinstance(x, (int, float)) and not isinstance(x, bool) and math.isfinite(x)
def vec(x, n): return isinstance(x, list) and len(x) == n and all(num(v) for v in x)
def close(a, b, tol): return vec(a, len(b)) and all(abs(u - v) <= tol for u, v in zip(a, b))
def sub(a, b):  # a is contained in b (dict keys, lists, numbers to 1e-12)
    if isinstance(a, dict): return isinstance(b, dict) and all(k in b and sub(v, b[k]) for k, v in a.items())
    if isinstance(a, list): return isinstance(b, list) and len(a) == len(b) and all(map(sub, a, b))
    if num(a): return num(b) and abs(a - b) <= 1e-12 * max(1.0, abs(a))
    return a == b
d = json.load(open(sys.argv[1]))'

# json_get FILE EXPR: print EXPR evaluated on the document d of FILE.
json_get() { python3 -c "$PY"'
v = eval(sys.argv[2]); print(v if isinstance(v, str) else json.dumps(v))' "$1" "$2"; }

# check_json NAME OUT EXPR: EXPR (python, on d) must be true.
check_json() {
    if python3 -c "$PY"'
sys.exit(0 if eval("(" + sys.argv[2] + ")") else 1)' "$TMP/$2" "$3" 2>/dev/null; then ok "$1"
    else fail "$1" "expected $(printf '%s' "$3" | tr -s ' \n' ' ' | cut -c1-160); body: $(body "$2")"; fi
}

check_status() {
    if [ "$3" = "$2" ]; then ok "$1 -> $2"; else fail "$1 -> $2" "got status $3; body: $(body "${4:-none}")"; fi
}

# check_error NAME OUT STATUS EXPECTED_STATUS [CODE] [FIELD]: an error body
# {"error":{"code","message","field"}} with the given status, code and field.
check_error() {
    local name="$1 -> $4${5:+ $5}${6:+ field=$6}"
    if [ "$3" = "$4" ] && python3 -c "$PY"'
e = d["error"]
assert isinstance(e["code"], str) and e["code"] and isinstance(e["message"], str)
assert "field" in e and (e["field"] is None or isinstance(e["field"], str))
assert sys.argv[2] in ("", e["code"]) and sys.argv[3] in ("", e["field"])' \
        "$TMP/$2" "${5:-}" "${6:-}" 2>/dev/null; then ok "$name"
    else fail "$name" "got status $3; body: $(body "$2")"; fi
}

# http OUT METHOD PATH [CURL_ARGS...]: body to $TMP/OUT; sets STATUS and CTYPE.
http() {
    local out=$1 method=$2 path=$3; shift 3
    read -r STATUS CTYPE < <(curl -s --max-time 60 -X "$method" -o "$TMP/$out" \
        -w '%{http_code} %{content_type}\n' "$@" "$BASE$path" || true)
    STATUS=${STATUS:-000}; CTYPE=${CTYPE:-}
    echo "$STATUS $method $path" >>"$TMP/statuses"
}
post_json() { local out=$1 path=$2 file=$3; shift 3
    http "$out" POST "$path" -H 'Content-Type: application/json' --data-binary "@$TMP/$file" "$@"; }

# mkspec OUT PYCODE: the study spec s, edited by PYCODE, written to $TMP/OUT.
mkspec() { python3 -c 'import json, sys
s = json.load(open(sys.argv[1])); exec(sys.argv[3]); json.dump(s, open(sys.argv[2], "w"))' \
    "$TMP/study.json" "$TMP/$1" "$2"; }

# --- build and start ---------------------------------------------------------
cargo build --release --bin nullpath -q || { fail "cargo build --release"; finish; }
PORT=$(free_port)
BASE=http://127.0.0.1:$PORT
start_server() {  # the main server, on its SQLite store in $TMP/data
    NO_COLOR=1 target/release/nullpath serve --addr "127.0.0.1:$PORT" --data-dir "$TMP/data" >>"$LOG" 2>&1 &
    SERVER_PID=$!
}
start_server
wait_healthy "$BASE" "$SERVER_PID"  # checked just below

# --- read-only endpoints -------------------------------------------------------
http health GET /healthz
[ "$STATUS" = 200 ] || { fail "server ready on $BASE within 30 s" "status $STATUS"; finish; }
check_status "GET /healthz" 200 "$STATUS" health
check_json "healthz body" health 'd["status"] == "ok" and re.fullmatch(r"\d+\.\d+\.\d+\S*", d["version"])'

http robots GET /v1/robots
check_status "GET /v1/robots" 200 "$STATUS" robots
check_json "robots lists xarm7 (7 joints, capsules)" robots '[r for r in d["robots"] if r["name"] == "xarm7"
    and r["dof"] == 7 and len(r["joints"]) == 7
    and all(isinstance(j["name"], str) and num(j["lower_rad"]) and num(j["upper_rad"])
            and j["lower_rad"] < j["upper_rad"] and num(j["velocity_limit_rad_s"]) for j in r["joints"])
    and r["joints"][0]["name"] == "joint1" and len(r["capsules"]) > 0
    and all(isinstance(c["link"], str) and vec(c["from"], 3) and vec(c["to"], 3)
            and abs(c["radius_m"] - 0.063) < 1e-12 for c in r["capsules"])]'
http robot GET /v1/robots/xarm7
check_status "GET /v1/robots/xarm7" 200 "$STATUS" robot
check_json "robot xarm7 body" robot 'd["name"] == "xarm7" and d["dof"] == 7 and len(d["joints"]) == 7 and len(d["capsules"]) > 0'
http robot404 GET /v1/robots/nope
check_error "GET /v1/robots/nope" robot404 "$STATUS" 404

http scenarios GET /v1/scenarios
check_status "GET /v1/scenarios" 200 "$STATUS" scenarios
check_json "scenarios lists study" scenarios 'any(s["name"] == "study" and isinstance(s["description"], str) for s in d["scenarios"])'
http study.json GET /v1/scenarios/study
check_status "GET /v1/scenarios/study" 200 "$STATUS" study.json
check_json "study spec has every key" study.json 'set("robot start path timing control obstacles link_radius safety_margin output".split()) <= set(d)'
check_json "study spec matches assets/scenarios/study.json" study.json 'sub(json.load(open("assets/scenarios/study.json")), d)'
[ "$STATUS" = 200 ] || cp assets/scenarios/study.json "$TMP/study.json"  # keep testing the rest
http scen404 GET /v1/scenarios/nope
check_error "GET /v1/scenarios/nope" scen404 "$STATUS" 404

http openapi GET /openapi.json
check_status "GET /openapi.json" 200 "$STATUS" openapi
check_json "openapi 3.x lists every path" openapi 'str(d["openapi"]).startswith("3.") and all(
    any(re.fullmatch(p, k) for k in d["paths"]) for p in ["/healthz", "/v1/robots", r"/v1/robots/\{\w+\}",
    "/v1/scenarios", r"/v1/scenarios/\{\w+\}", "/v1/plan", "/v1/kinematics", "/v1/clearance"])'

# --- computations --------------------------------------------------------------
post_json plan /v1/plan study.json
check_status "POST /v1/plan (full study)" 200 "$STATUS" plan
check_json "plan: 8001 samples with every key" plan 'len(d["samples"]) == 8001 and all(
    set("t q q_dot p p_desired error error_m clearance closest".split()) <= set(s) and vec(s["q"], 7)
    and vec(s["p"], 3) and num(s["error_m"]) and num(s["clearance"]) and {"link", "obstacle"} <= set(s["closest"])
    for s in d["samples"]) and d["samples"][0]["t"] == 0 and abs(d["samples"][-1]["t"] - 80) < 1e-9'
check_json "plan: report fields" plan 'num(d["report"]["tracking"]["max_error_m"])
    and 0 <= d["report"]["tracking"]["mean_error_m"] <= d["report"]["tracking"]["max_error_m"]
    and num(d["report"]["clearance"]["min_m"]) and d["report"]["timing"]["us_per_step"] > 0'
check_json "plan: no collision, start converged" plan 'd["report"]["clearance"]["collision"] is False
    and d["report"]["clearance"]["min_m"] > 0 and d["report"]["start"]["converged"] is True'
post_json plan.csv /v1/plan study.json -H 'Accept: text/csv'
check_status "POST /v1/plan Accept: text/csv" 200 "$STATUS" plan.csv
case "$CTYPE" in text/csv*) ok "csv content type ($CTYPE)" ;; *) fail "csv content type" "got '$CTYPE'" ;; esac
rows=$(wc -l <"$TMP/plan.csv"); head1=$(head -n 1 "$TMP/plan.csv")
if [[ $head1 == t_s,* ]] && [ "$rows" -eq 8002 ]; then ok "csv: t_s header + 8001 rows"
else fail "csv: t_s header + 8001 rows" "header '${head1:0:80}', $rows lines"; fi

Q='[0,0.7,0,1.5707963267948966,0,0.8707963267948966,0]'
echo "{\"robot\":\"xarm7\",\"q\":$Q}" >"$TMP/kin.json"
post_json kin.out /v1/kinematics kin.json
check_status "POST /v1/kinematics" 200 "$STATUS" kin.out
check_json "kinematics: ee_position, jacobian 3x7, frames" kin.out 'close(d["ee_position"], [0.6168, 0, 0.1989], 1e-3)
    and len(d["jacobian"]) == 3 and all(vec(r, 7) for r in d["jacobian"]) and len(d["frames"]) > 0
    and all(isinstance(f["link"], str) and vec(f["position"], 3) and len(f["rotation"]) == 3
            and all(vec(r, 3) for r in f["rotation"]) for f in d["frames"])'

# MoveIt: a MotionBenchMaker problem as YAML strings; bad YAML and an unknown joint.
mbm=tests/fixtures/mbm/table_pick_panda
python3 -c 'import json, sys
print(json.dumps({"robot": "panda", "scene": open(sys.argv[1]).read(), "request": open(sys.argv[2]).read(),
                  "planner": {"seed": 3}}))' "$mbm/scene0001.yaml" "$mbm/request0001.yaml" >"$TMP/moveit.json"
post_json moveit.out /v1/moveit/plan moveit.json
check_status "POST /v1/moveit/plan" 200 "$STATUS" moveit.out
check_json "moveit plan: solved, certified, waypoints from start to goal, timing, clearance, samples" moveit.out 'd["solved"] is True
    and d["certified"] is True and len(d["waypoints"]) >= 2 and all(vec(w, 7) for w in d["waypoints"])
    and close(d["waypoints"][0], [0, -0.785, 0, -2.356, 0, 1.571, 0.785], 1e-12)
    and all(num(d["timing"][k]) for k in ("planning_us", "simplification_us", "total_us"))
    and d["clearance"]["min_m"] > 0 and isinstance(d["clearance"]["link"], str)
    and len(d["samples"]) > 2 and all(vec(s["q"], 7) for s in d["samples"])'
python3 -c 'import json, sys; b = json.load(open(sys.argv[1])); b["scene"] = "world: {collision_objects: ["
print(json.dumps(b))' "$TMP/moveit.json" >"$TMP/moveit_bad.json"
post_json mv1.out /v1/moveit/plan moveit_bad.json; check_error "moveit: malformed YAML" mv1.out "$STATUS" 400 "" scene
python3 -c 'import json, sys; b = json.load(open(sys.argv[1])); b["request"] = b["request"].replace("panda_joint3, panda_joint4", "panda_joint3, elbow")
print(json.dumps(b))' "$TMP/moveit.json" >"$TMP/moveit_joint.json"
post_json mv2.out /v1/moveit/plan moveit_joint.json
check_error "moveit: unknown joint" mv2.out "$STATUS" 422 "" "request.start_state.joint_state.name[3]"
python3 -c 'import json, sys; b = json.load(open(sys.argv[1])); b["planner"] = {"time_limit_s": -1}
print(json.dumps(b))' "$TMP/moveit.json" >"$TMP/moveit_opt.json"
post_json mv3.out /v1/moveit/plan moveit_opt.json; check_error "moveit: bad planner setting" mv3.out "$STATUS" 422 "" planner.time_limit_s

# Goal task: POST /v1/plan with `goal` instead of `path` plans a certified motion.
cp assets/scenarios/panda_post_goal.json "$TMP/goal.json"
post_json goal.out /v1/plan goal.json
check_status "POST /v1/plan (goal task)" 200 "$STATUS" goal.out
check_json "goal task: solved, certified, samples from start to goal, clearance" goal.out 'd["report"]["kind"] == "plan"
    and d["report"]["solved"] is True and d["report"]["certified"] is True
    and d["report"]["clearance"]["min_m"] > 0 and len(d["samples"]) > 2
    and close(d["samples"][0]["q"], [-2.0, -0.785, 0, -2.356, 0, 1.571, 0.785], 1e-9)
    and close(d["samples"][-1]["q"], [2.0, -0.785, 0, -2.356, 0, 1.571, 0.785], 1e-9)'
python3 -c 'import json, sys; b = json.load(open(sys.argv[1])); b["goal"]["q"][3] = 0.5
print(json.dumps(b))' "$TMP/goal.json" >"$TMP/goal_bad.json"
post_json goal1.out /v1/plan goal_bad.json; check_error "goal task: goal outside the limits" goal1.out "$STATUS" 422 "" "goal.q[3]"
python3 -c 'import json, sys; b = json.load(open(sys.argv[1])); b["planner"] = {"range": -1}
print(json.dumps(b))' "$TMP/goal.json" >"$TMP/goal_opt.json"
post_json goal2.out /v1/plan goal_opt.json; check_error "goal task: bad planner setting" goal2.out "$STATUS" 422 "" planner.range
python3 -c 'import json, sys; b = json.load(open(sys.argv[1])); b["planner"] = {"time_limit_s": 1e-6}
print(json.dumps(b))' "$TMP/goal.json" >"$TMP/goal_time.json"
post_json goal3.out /v1/plan goal_time.json
check_json "goal task: no solution within the time limit is a 200 result" goal3.out 'd["report"]["solved"] is False
    and d["report"]["failure"] == "no solution within the time limit" and d["samples"] == []'
post_json goal4.out "/v1/plan?include=geometry" goal.json
check_json "goal task with geometry: each sample has the tip, clearance, closest pair and one segment per link" goal4.out 'len(d["report"]["links"]) == len(d["report"]["link_radii_m"]) > 0
    and all(len(s["segments"]) == len(d["report"]["links"]) and len(s["p"]) == 3
            and s["closest"]["link"] and s["clearance"] >= d["report"]["clearance"]["min_m"] - 1e-12 for s in d["samples"])'
python3 -c 'import json, sys; b = json.load(open(sys.argv[1])); b["planner"].update(acceleration_limit=1.5e-4, sample_dt=1e-3)
print(json.dumps(b))' "$TMP/goal.json" >"$TMP/goal_long.json"
post_json goal5.out /v1/plan goal_long.json
check_error "goal task: a motion of more samples than a planned answer may hold" goal5.out "$STATUS" 422 "" planner.sample_dt

# clr_req OUT Q: a clearance request at Q against the study's obstacles.
clr_req() { python3 -c 'import json, sys; s = json.load(open(sys.argv[1]))
print(json.dumps({"robot": "xarm7", "q": json.loads(sys.argv[2]), "obstacles": s["obstacles"], "link_radius": 0.063}))' \
    "$TMP/study.json" "$2" >"$TMP/$1"; }
clr_req clr.json "$Q"
post_json clr.out /v1/clearance clr.json
check_status "POST /v1/clearance" 200 "$STATUS" clr.out
check_json "clearance: min_m ~0.087, pairs" clr.out 'abs(d["min_m"] - 0.087) < 0.005 and len(d["pairs"]) > 0
    and all(isinstance(p["link"], str) and isinstance(p["obstacle"], str) and num(p["distance_m"])
            and vec(p["point_on_link"], 3) and vec(p["point_on_obstacle"], 3) and vec(p["normal"], 3) for p in d["pairs"])
    and abs(min(p["distance_m"] for p in d["pairs"]) - d["min_m"]) < 1e-9'
GRAD_OK='vec(d["gradient"]["analytic"], 7) and vec(d["gradient"]["numeric"], 7) and d["gradient"]["max_abs_diff"] < 1e-6'
# Not at the ready pose: it is symmetric (link4 ties with both cylinders, V has a kink).
clr_req clr2.json '[0.1,0.7,0,1.5707963267948966,0,0.8707963267948966,0]'
post_json clr2.out /v1/clearance clr2.json
check_json "clearance: gradient analytic = numeric (< 1e-6) at q1 = 0.1" clr2.out "$GRAD_OK"

# --- robots: the Panda, the registry -------------------------------------------------
http panda GET /v1/robots/panda
check_json "GET /v1/robots/panda: 7 joints, fitted capsules, 34 disabled pairs, ready" panda 'd["dof"] == 7
    and len(d["fits"]) == 11 and len(d["disabled_pairs"]) == 34 and "ready" in d["named_states"]'
python3 -c 'import json; print(json.dumps({"robot": "panda", "q": [0, 0.3, 0, -3.0, 0, 0.2, 0], "obstacles": []}))' >"$TMP/fold.json"
post_json fold.out /v1/clearance fold.json
check_json "folded Panda: a link-link pair with negative clearance" fold.out 'd["min_m"] < 0
    and d["closest"]["self_collision"] is True'
python3 - "$TMP/reg.json" <<'PY'
import json, sys
urdf = """<robot name="two"><link name="a"/><link name="b"><collision><origin xyz="0 0 0.1"/>
<geometry><box size="0.1 0.1 0.2"/></geometry></collision></link>
<joint name="j" type="prismatic"><parent link="a"/><child link="b"/><axis xyz="1 0 0"/>
<limit lower="-0.5" upper="0.5" velocity="1" effort="1"/></joint></robot>"""
json.dump({"urdf": urdf, "base_link": "a", "tip_link": "b"}, open(sys.argv[1], "w"))
PY
post_json reg.out /v1/robots reg.json
check_status "POST /v1/robots (a prismatic joint, a box)" 201 "$STATUS" reg.out
RID=$(python3 -c 'import json, sys; print(json.load(open(sys.argv[1]))["id"])' "$TMP/reg.out" 2>/dev/null)
python3 -c 'import json, sys; print(json.dumps({"robot": sys.argv[1], "q": [0.2]}))' "$RID" >"$TMP/rk.json"
post_json rk.out /v1/kinematics rk.json
check_json "kinematics by registered id: 6 x 1 Jacobian of a prismatic joint" rk.out 'd["jacobian6"] == [[1.0], [0.0], [0.0], [0.0], [0.0], [0.0]]'
http rdel DELETE "/v1/robots/$RID"
check_status "DELETE /v1/robots/{id}" 204 "$STATUS" rdel
post_json rk2.out /v1/kinematics rk.json
check_error "kinematics after DELETE" rk2.out "$STATUS" 404 unknown_robot robot

# --- error classes -----------------------------------------------------------------
printf '{"robot": "xarm7", "path": ' >"$TMP/bad.json"
post_json e1 /v1/plan bad.json;                    check_error "malformed JSON" e1 "$STATUS" 400 malformed_json
mkspec s.json 's["control"]["dt"] = 0';            post_json e2 /v1/plan s.json; check_error "control.dt = 0" e2 "$STATUS" 422 "" control.dt
mkspec s.json 's["timing"]["duration"] = -1';      post_json e3 /v1/plan s.json; check_error "timing.duration = -1" e3 "$STATUS" 422 "" timing.duration
mkspec s.json 's["obstacles"][1]["radius"] = 0';   post_json e4 /v1/plan s.json; check_error "obstacles[1].radius = 0" e4 "$STATUS" 422 "" "obstacles[1].radius"
mkspec s.json 's["robot"] = "ur5"';                post_json e5 /v1/plan s.json; check_error "unknown robot ur5" e5 "$STATUS" 404 unknown_robot robot
mkspec s.json 's["bogus_field"] = 1';              post_json e6 /v1/plan s.json; check_error "unknown top-level field" e6 "$STATUS" 422
mkspec s.json 's["timing"]["duration"] = 1e5'      # dt 0.001 -> 1e8 steps
post_json e7 /v1/plan s.json;                      check_error "1e8 steps" e7 "$STATUS" 422 "" timing.duration
mkspec s.json 's["obstacles"][0]["center"] = [0.45, 0.0, 0.4]'
post_json e8 /v1/plan s.json;                      check_error "start in collision" e8 "$STATUS" 422 start_in_collision start
mkspec s.json 's["path"]["from"][0] = s["path"]["to"][0] = 2.0'
post_json e9 /v1/plan s.json;                      check_error "unreachable path" e9 "$STATUS" 422 ik_failed start
# Paths and time laws (issue 13): each bad value names its field.
mkspec s.json 's["path"] = {"type": "arc", "center": [0.5, 0, 0.3], "start": [0.5, -0.1, 0.3], "normal": [0, 0, 1], "angle": 0}'
post_json ep1 /v1/plan s.json;                     check_error "zero-angle arc" ep1 "$STATUS" 422 "" path.angle
mkspec s.json 's["path"] = {"type": "arc", "through": [[0.5, 0, 0.3], [0.6, 0, 0.3], [0.7, 0, 0.3]]}'
post_json ep2 /v1/plan s.json;                     check_error "collinear arc points" ep2 "$STATUS" 422 "" path.through
mkspec s.json 's["path"] = {"type": "spline", "points": [[0.5, 0, 0.3], [0.6, 0, 0.3], [0.6, 0, 0.3]]}'
post_json ep3 /v1/plan s.json;                     check_error "coincident spline waypoints" ep3 "$STATUS" 422 "" "path.points[2]"
mkspec s.json 's["path"] = {"type": "polyline", "points": [[0.5, 0, 0.3], [0.6, 0, 0.3], [0.6, 0.1, 0.3]], "blend_radius": 0.06}'
post_json ep4 /v1/plan s.json;                     check_error "blend radius too large" ep4 "$STATUS" 422 "" path.blend_radius
mkspec s.json 's["timing"] = {"law": "trapezoidal", "max_velocity": 0, "max_acceleration": 1, "duration": 1}'
post_json ep5 /v1/plan s.json;                     check_error "zero speed limit" ep5 "$STATUS" 422 "" timing.max_velocity
http panda_arc.json GET /v1/scenarios/panda_arc
post_json ep6 /v1/plan panda_arc.json;             check_status "POST /v1/plan panda_arc" 200 "$STATUS" ep6
check_json "panda_arc: no collision, error <= 0.05 mm" ep6 'not d["report"]["clearance"]["collision"] and d["report"]["tracking"]["max_error_m"] <= 0.05e-3'
echo '{"robot":"xarm7","q":[0,0.7,0,1.5707963267948966,0,0.8707963267948966]}' >"$TMP/kin6.json"
post_json e10 /v1/kinematics kin6.json;            check_error "kinematics q of length 6" e10 "$STATUS" 422 "" q
mkspec big.json 's["description"] = "x" * 1500000'
post_json e11 /v1/plan big.json;                   check_error "1.5 MB body" e11 "$STATUS" 413
http e12 POST /v1/plan -H 'Content-Type: text/plain' --data-binary "@$TMP/study.json"
check_error "Content-Type: text/plain" e12 "$STATUS" 415
http e13 GET /v1/nope;                             check_error "GET /v1/nope" e13 "$STATUS" 404
http e14 GET /v1/plan;                             check_error "GET /v1/plan" e14 "$STATUS" 405
# Hostile input (issue 17): extreme magnitudes, missing keys, encodings, the
# declared length, a path parameter that is not UTF-8.
mkspec s.json 's["obstacles"][0]["radius"] = 1e300'
post_json h1 /v1/plan s.json;                      check_error "radius 1e300 is 422, not 500" h1 "$STATUS" 422 "" "obstacles[0].radius"
mkspec s.json 's["control"]["k"] = 3000'
post_json h2 /v1/plan s.json;                      check_error "K dt = 3 is refused" h2 "$STATUS" 422 "" control.k
mkspec s.json 'del s["path"]["to"]'
post_json h3 /v1/plan s.json;                      check_error "missing path.to is named" h3 "$STATUS" 422 "" path.to
mkspec s.json 's["timing"]["duration"] = 9000'
post_json h4 /v1/plan s.json;                      check_error "a response over 128 MiB is 422" h4 "$STATUS" 422 "" output.sample_dt
mkspec s.json 's["timing"]["duration"] = 1.0'
gzip -c "$TMP/s.json" >"$TMP/s.json.gz"
http h5 POST /v1/plan -H 'Content-Type: application/json' -H 'Content-Encoding: gzip' --data-binary "@$TMP/s.json.gz"
check_status "a gzip body is decoded" 200 "$STATUS" h5
http h6 POST /v1/plan -H 'Content-Type: application/json' -H 'Content-Encoding: gzip' --data-binary "@$TMP/s.json"
check_error "a false Content-Encoding: gzip is 400" h6 "$STATUS" 400 malformed_json Content-Encoding
http h7 POST /v1/plan -H 'Content-Type: application/json' -H 'Content-Encoding: br' --data-binary "@$TMP/s.json"
check_error "Content-Encoding: br is 415" h7 "$STATUS" 415
started=$(date +%s.%N)
http h8 POST /v1/plan -H 'Content-Type: application/json' -H 'Expect: 100-continue' --data-binary "@$TMP/big.json"
took=$(python3 -c "import time; print(f'{time.time() - $started:.2f}')")
check_error "a declared 1.5 MB body is 413 without 100 Continue (${took} s)" h8 "$STATUS" 413 payload_too_large
python3 -c "import sys; sys.exit(0 if $took < 0.9 else 1)" && ok "the 413 came at once (${took} s)" || fail "the 413 came at once" "${took} s"
http h9 GET /v1/robots/%ff%fe
check_error "a path parameter that is not UTF-8 is a JSON 400" h9 "$STATUS" 400 invalid_path
fivexx=$(grep -c '^5' "$TMP/statuses")
if [ "$fivexx" -eq 0 ]; then ok "no 5xx response"; else fail "no 5xx response" "$(grep '^5' "$TMP/statuses" | tr '\n' ';')"; fi

# --- determinism under concurrency -------------------------------------------------
mkspec short.json 's["timing"]["duration"] = 5'
mkdir -p "$TMP/conc"
seq 200 | xargs -P 16 -I{} curl -s --max-time 60 -H 'Content-Type: application/json' \
    --data-binary "@$TMP/short.json" -o "$TMP/conc/{}.json" -w '%{http_code}\n' "$BASE/v1/plan" >"$TMP/codes"
n200=$(grep -c '^200$' "$TMP/codes")
if [ "$n200" -eq 200 ]; then ok "200 concurrent plans -> 200"
else fail "200 concurrent plans -> 200" "$n200 of 200; statuses: $(sort "$TMP/codes" | uniq -c | tr '\n' ' ')"; fi
if out=$(python3 - "$TMP/conc" <<'EOF'
import json, os, sys
docs = {}
for f in sorted(os.listdir(sys.argv[1])):
    try:
        d = json.load(open(os.path.join(sys.argv[1], f)))
        del d["report"]["timing"]
        docs[f] = json.dumps(d, sort_keys=True)
    except Exception as e:
        docs[f] = f"unreadable: {e!r}"
ref = docs.get("1.json", "")
bad = [f for f, v in docs.items() if v != ref]
print(f"{len(docs)} reports, {len(bad)} differ from 1.json {bad[:5]}")
sys.exit(0 if len(docs) == 200 and not bad and not ref.startswith("unreadable") else 1)
EOF
); then ok "concurrent plans identical without report.timing ($out)"
else fail "concurrent plans identical without report.timing" "$out"; fi

# --- the store: named scenes, stored plans, persistence across a restart ------------------
mkspec scene.json 's = {"description": "the study cell", "obstacles": s["obstacles"]}'
http sc1 PUT /v1/scenes/study_cell -H 'Content-Type: application/json' --data-binary "@$TMP/scene.json"
check_status "PUT /v1/scenes/study_cell (new)" 201 "$STATUS" sc1
check_json "scene info: 2 obstacles" sc1 'd["name"] == "study_cell" and d["obstacles"] == 2 and d["updated_ms"] > 0'
http sc2 PUT /v1/scenes/study_cell -H 'Content-Type: application/json' --data-binary "@$TMP/scene.json"
check_status "PUT /v1/scenes/study_cell again (replaced)" 200 "$STATUS" sc2
http scl GET /v1/scenes
check_json "GET /v1/scenes lists it" scl '[x["name"] for x in d["scenes"]] == ["study_cell"]'
http scg GET /v1/scenes/study_cell
check_json "GET /v1/scenes/study_cell gives its obstacles back" scg 'sub(other("scene.json")["obstacles"], d["obstacles"])'
mkspec badscene.json 's = {"obstacles": [{"shape": "sphere", "center": [1, 0, 0], "radius": -1}]}'
http scb PUT /v1/scenes/bad -H 'Content-Type: application/json' --data-binary "@$TMP/badscene.json"
check_error "PUT a scene with a negative radius" scb "$STATUS" 422 invalid_spec "obstacles[0].radius"
http scn PUT '/v1/scenes/a%2Fb' -H 'Content-Type: application/json' --data-binary "@$TMP/scene.json"
check_error "PUT /v1/scenes/a%2Fb (bad name)" scn "$STATUS" 400 invalid_path name
mkspec byscene.json 's["scene"] = "study_cell"; s["obstacles"] = []'
post_json bysc /v1/plan byscene.json
check_status "POST /v1/plan with \"scene\": \"study_cell\"" 200 "$STATUS" bysc
check_json "a plan on the named scene has the study's clearance report" bysc 'd["report"]["clearance"] == other("plan")["report"]["clearance"]'
mkspec nosc.json 's["scene"] = "nope"'
post_json nosc /v1/plan nosc.json
check_error "POST /v1/plan with an unknown scene" nosc "$STATUS" 404 unknown_scene scene

mkspec short.json 's["name"] = "short_study"; s["timing"]["duration"] = 2.0'
http st1 POST /v1/plans -H 'Content-Type: application/json' --data-binary "@$TMP/short.json" -D "$TMP/st1.h"
check_status "POST /v1/plans" 201 "$STATUS" st1
PID1=$(json_get "$TMP/st1" 'd["id"]' 2>/dev/null)
loc=$(tr -d '\r' <"$TMP/st1.h" | awk -F': ' 'tolower($1) == "location" {print $2}')
if [ -n "$PID1" ] && [ "$loc" = "/v1/plans/$PID1" ]; then ok "201 Location: $loc"; else fail "201 Location" "'$loc' for id '$PID1'"; fi
check_json "stored plan record: report, samples, links" st1 'd["name"] == "short_study" and d["samples"] == 201
    and d["stored_bytes"] > 0 and num(d["report"]["clearance"]["min_m"]) and d["links"]["viewer"] == "/?plan=" + d["id"]'
http st2 GET "/v1/plans/$PID1"
check_json "GET /v1/plans/{id}: the spec it was computed from" st2 'd["spec"]["timing"]["duration"] == 2.0 and d["report"] == other("st1")["report"]'
post_json direct /v1/plan short.json
http st3 GET "/v1/plans/$PID1/samples"
check_status "GET /v1/plans/{id}/samples" 200 "$STATUS" st3
check_json "stored samples are the ones POST /v1/plan gives (report timing apart)" st3 'd["samples"] == other("direct")["samples"]'
http st4 GET "/v1/plans/$PID1/samples" -H 'Accept: text/csv'
rows=$(wc -l <"$TMP/st4")
case "$CTYPE" in text/csv*) [ "$rows" -eq 202 ] && ok "stored samples as CSV: 201 rows" || fail "stored samples as CSV" "$rows lines";; *) fail "stored samples as CSV" "type $CTYPE";; esac
http st5 GET "/v1/plans/$PID1/samples?include=geometry"
check_json "stored samples with geometry (the viewer's)" st5 'len(d["samples"]) == 201 and "segments" in d["samples"][0]'
http st6 POST /v1/plans -H 'Content-Type: application/json' --data-binary "@$TMP/short.json"
PID2=$(json_get "$TMP/st6" 'd["id"]' 2>/dev/null)
http stl GET '/v1/plans?limit=1'
check_json "GET /v1/plans?limit=1: the newest, and a cursor" stl '[p["id"] for p in d["plans"]] == [other("st6")["id"]] and d["next_cursor"]'
CUR=$(json_get "$TMP/stl" 'd["next_cursor"]' 2>/dev/null)
http stl2 GET "/v1/plans?limit=1&cursor=$CUR"
check_json "the next page holds the older plan" stl2 '[p["id"] for p in d["plans"]] == [other("st1")["id"]]'
http stq GET '/v1/plans?limit=0'
check_error "GET /v1/plans?limit=0" stq "$STATUS" 400 invalid_query limit
http stq2 GET '/v1/plans?limit=abc'
check_error "GET /v1/plans?limit=abc" stq2 "$STATUS" 400 invalid_query limit
http stbad GET /v1/plans/not-a-uuid
check_error "GET /v1/plans/not-a-uuid" stbad "$STATUS" 400 invalid_path id
http st404 GET /v1/plans/00000000-0000-7000-8000-000000000000
check_error "GET an unknown plan" st404 "$STATUS" 404 unknown_plan
http stdel DELETE "/v1/plans/$PID2"
check_status "DELETE /v1/plans/{id}" 204 "$STATUS" stdel
python3 - "$TMP/reg.json" <<'PY'
import json, sys
d = json.load(open(sys.argv[1])); d["tip_link"] = "b"; d["urdf"] = d["urdf"].replace('upper="0.5"', 'upper="0.4"')
json.dump(d, open(sys.argv[1] + ".2", "w"))
PY
cp "$TMP/reg.json.2" "$TMP/reg2.json"
post_json reg2.out /v1/robots reg2.json
RID2=$(json_get "$TMP/reg2.out" 'd["id"]' 2>/dev/null)
check_status "POST /v1/robots (kept across the restart)" 201 "$STATUS" reg2.out
# Restart on the same data directory: the plan, the scene and the robot are still there.
kill -TERM "$SERVER_PID"; wait "$SERVER_PID" 2>/dev/null
start_server
wait_healthy "$BASE" "$SERVER_PID" || fail "restarted server healthy"
http rs1 GET "/v1/plans/$PID1"
check_status "after a restart: GET /v1/plans/{id}" 200 "$STATUS" rs1
check_json "after a restart: the same report" rs1 'd["report"] == other("st1")["report"]'
http rs2 GET /v1/scenes/study_cell
check_status "after a restart: GET /v1/scenes/study_cell" 200 "$STATUS" rs2
http rs3 GET "/v1/robots/$RID2"
check_status "after a restart: GET /v1/robots/{registered id}" 200 "$STATUS" rs3
http rs4 GET /readyz
check_status "after a restart: /readyz (store reachable)" 200 "$STATUS" rs4
http scd DELETE /v1/scenes/study_cell
check_status "DELETE /v1/scenes/study_cell" 204 "$STATUS" scd
http scd2 GET /v1/scenes/study_cell
check_error "GET a deleted scene" scd2 "$STATUS" 404 unknown_scene

# --- metrics, readiness, compression ---------------------------------------------------
python3 -c 'import prometheus_client' 2>/dev/null || python3 -m pip install -q prometheus-client >/dev/null 2>&1
http ready GET /readyz;                            check_status "GET /readyz" 200 "$STATUS" ready
metrics_check() {  # metrics_check OUT: parse with prometheus_client's OpenMetrics parser, print plan 200s
    python3 - "$TMP/$1" <<'EOF'
import sys
from prometheus_client.openmetrics.parser import text_string_to_metric_families
fams = {f.name: f for f in text_string_to_metric_families(open(sys.argv[1]).read())}
plans = sum(s.value for s in fams["nullpath_http_requests"].samples
            if s.name.endswith("_total") and s.labels["route"] == "/v1/plan" and s.labels["status"] == "200")
steps = sum(s.value for s in fams["nullpath_plan_steps"].samples if s.name.endswith("_total"))
hist = [s for s in fams["nullpath_http_request_duration_seconds"].samples if s.name.endswith("_count")]
assert hist and "nullpath_queue_depth" in fams and "nullpath_memory_budget_used_bytes" in fams
assert "nullpath_rejections" in fams
print(int(plans), int(steps))
EOF
}
http m1 GET /metrics
if before=$(metrics_check m1); then ok "/metrics parses as OpenMetrics (plans 200, steps: $before)"; else fail "/metrics parses" "$(head -c 300 "$TMP/m1")"; fi
mkspec s.json 's["timing"]["duration"] = 1.0'
post_json m2 /v1/plan s.json
http m3 GET /metrics
after=$(metrics_check m3 || echo "0 0")
if python3 -c "import sys; b, a = [list(map(int, x.split())) for x in sys.argv[1:]]; sys.exit(0 if a[0] == b[0] + 1 and a[1] == b[1] + 1000 else 1)" "$before" "$after"; then
    ok "metrics move with the traffic: plans 200 and steps $before -> $after"
else fail "metrics move with the traffic" "$before -> $after"; fi
http gz POST /v1/plan -H 'Content-Type: application/json' -H 'Accept-Encoding: gzip' --data-binary "@$TMP/study.json"
raw=$(wc -c <"$TMP/plan"); packed=$(wc -c <"$TMP/gz")
if [ "$STATUS" = 200 ] && gunzip -c "$TMP/gz" | python3 -c 'import json, sys; assert len(json.load(sys.stdin)["samples"]) == 8001'; then
    ok "Accept-Encoding: gzip: the study plan $raw -> $packed bytes"
else fail "Accept-Encoding: gzip" "status $STATUS"; fi

# --- bearer token and JSON logs (a second server with NULLPATH_TOKEN) ---------------------
TPORT=$(free_port)
NULLPATH_TOKEN=t0ken-for-tests NO_COLOR=1 target/release/nullpath serve --addr "127.0.0.1:$TPORT" \
    --data-dir "$TMP/tdata" --log-format json >"$TMP/token.log" 2>&1 &
TOKEN_PID=$!
wait_healthy "http://127.0.0.1:$TPORT" "$TOKEN_PID"  # the checks below fail otherwise
code=$(curl -s --max-time 10 -o "$TMP/t401" -w '%{http_code}' "http://127.0.0.1:$TPORT/v1/robots")
check_error "token server: GET /v1/robots without a token" t401 "$code" 401 unauthorized
code=$(curl -s --max-time 10 -o "$TMP/t200" -w '%{http_code}' -H 'Authorization: Bearer t0ken-for-tests' "http://127.0.0.1:$TPORT/v1/robots")
check_status "token server: GET /v1/robots with Authorization: Bearer" 200 "$code" t200
rid=$(curl -s --max-time 10 -o /dev/null -D - -H 'x-request-id: req-42' "http://127.0.0.1:$TPORT/healthz" | tr -d '\r' | awk -F': ' 'tolower($1) == "x-request-id" {print $2}')
kill -TERM "$TOKEN_PID"; wait "$TOKEN_PID" 2>/dev/null
if [ "$rid" = req-42 ] && python3 - "$TMP/token.log" <<'EOF'
import json, sys
lines = [json.loads(l) for l in open(sys.argv[1]) if l.strip()]
requests = [l for l in lines if l["fields"].get("message") == "request"]
assert len(requests) >= 3 and all(l["span"]["request_id"] not in ("", "-") for l in requests)
assert any(l["span"]["request_id"] == "req-42" and l["fields"]["path"] == "/healthz" for l in requests)
EOF
then ok "JSON logs: every line parses, each request line carries its request id (echoed: $rid)"
else fail "JSON logs with request ids" "echoed '$rid'; $(tail -n 2 "$TMP/token.log")"; fi

# --- graceful shutdown ---------------------------------------------------------------
kill -TERM "$SERVER_PID"
for _ in $(seq 100); do kill -0 "$SERVER_PID" 2>/dev/null || break; sleep 0.1; done
if kill -0 "$SERVER_PID" 2>/dev/null; then
    fail "SIGTERM: exits within 10 s" "still running"; kill -KILL "$SERVER_PID"
else
    wait "$SERVER_PID"; rc=$?
    if [ "$rc" -eq 0 ]; then ok "SIGTERM: exits 0 within 10 s"; else fail "SIGTERM: exits 0 within 10 s" "exit status $rc"; fi
fi
wait "$SERVER_PID" 2>/dev/null; SERVER_PID=
finish
