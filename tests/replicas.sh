#!/usr/bin/env bash
# Replica test: a PostgreSQL server of its own (Debian's packages, installed
# here if missing; data directory in a temp folder, a free loopback port)
# and two `nullpath serve` replicas on it. Checks that what one replica
# stores the other serves (robots, scenes, plans), that killing one replica
# under load loses no stored plan (tests/replica_load.py prints requests,
# errors by class and p99), and that a database that is down is a 503 on the
# routes that need it while the others keep working. Prints `ok - ...` /
# `FAIL - ...` and `N passed, M failed`; exits 1 on any failure.
set -u
cd "$(dirname "$0")/.."
source tests/lib.sh

# --- PostgreSQL ------------------------------------------------------------------
pg_bin() { ls -d /usr/lib/postgresql/*/bin 2>/dev/null | sort -V | tail -n 1; }
if [ -z "$(pg_bin)" ]; then
    echo "# installing PostgreSQL (Debian packages)"
    export DEBIAN_FRONTEND=noninteractive
    { apt-get install -y -q postgresql >/dev/null 2>&1 ||
        { apt-get update -q >/dev/null 2>&1 && apt-get install -y -q postgresql >/dev/null 2>&1; }; } ||
        { fail "install PostgreSQL (apt-get install postgresql)"; finish; }
fi
PGBIN=$(pg_bin)
TMP=$(mktemp -d)
chmod 755 "$TMP"
PGDATA=$TMP/pg
# PostgreSQL refuses to run as root: as root, its server runs as `postgres`.
as_pg() { if [ "$(id -u)" = 0 ]; then runuser -u postgres -- "$@"; else "$@"; fi; }
mkdir -p "$PGDATA" "$TMP/sock"
[ "$(id -u)" = 0 ] && chown postgres "$PGDATA" "$TMP/sock"
PGLOG=$TMP/sock/pg.log  # written by the server's user
PGPORT=$(free_port)
A_PID= B_PID=
cleanup() {
    for p in $A_PID $B_PID; do kill "$p" 2>/dev/null; done
    as_pg "$PGBIN/pg_ctl" -D "$PGDATA" -m immediate stop >/dev/null 2>&1
    if [ "${FAILED:-0}" -ne 0 ]; then
        for f in a.log b.log sock/pg.log; do
            [ -s "$TMP/$f" ] && { echo "--- $f (last 15 lines) ---"; tail -n 15 "$TMP/$f"; }
        done
    fi
    rm -rf "$TMP"
}
trap cleanup EXIT
as_pg "$PGBIN/initdb" -D "$PGDATA" -U nullpath --auth=trust >/dev/null 2>&1 ||
    { fail "initdb"; finish; }
pg_start() {
    as_pg "$PGBIN/pg_ctl" -D "$PGDATA" -l "$PGLOG" -w -t 30 \
        -o "-p $PGPORT -k $TMP/sock -c listen_addresses=127.0.0.1" start >/dev/null
}
pg_start || { fail "PostgreSQL starts"; finish; }
as_pg "$PGBIN/psql" -h 127.0.0.1 -p "$PGPORT" -U nullpath -d postgres -q -c 'CREATE DATABASE nullpath' ||
    { fail "CREATE DATABASE"; finish; }
ok "PostgreSQL $("$PGBIN/postgres" --version | awk '{print $3}') on 127.0.0.1:$PGPORT (data in a temp folder)"
URL="postgres://nullpath@127.0.0.1:$PGPORT/nullpath"

# --- two replicas ------------------------------------------------------------------
cargo build --release --bin nullpath -q || { fail "cargo build --release"; finish; }
A_PORT=$(free_port); B_PORT=$(free_port)
A=http://127.0.0.1:$A_PORT; B=http://127.0.0.1:$B_PORT
# Retention far above what the load stores: every stored plan must stay.
KEEP=(--retain-plans 1000000)
NULLPATH_DATABASE_URL=$URL NO_COLOR=1 target/release/nullpath serve --addr "127.0.0.1:$A_PORT" "${KEEP[@]}" >"$TMP/a.log" 2>&1 &
A_PID=$!
NULLPATH_DATABASE_URL=$URL NO_COLOR=1 target/release/nullpath serve --addr "127.0.0.1:$B_PORT" "${KEEP[@]}" >"$TMP/b.log" 2>&1 &
B_PID=$!
wait_healthy "$A" "$A_PID" && wait_healthy "$B" "$B_PID" || { fail "both replicas healthy"; finish; }
ok "two replicas on one PostgreSQL ($A, $B)"

# req OUT METHOD URL [CURL_ARGS...]: body to $TMP/OUT, sets STATUS.
req() { local out=$1 method=$2 url=$3; shift 3
    STATUS=$(curl -s --max-time 60 -X "$method" -o "$TMP/$out" -w '%{http_code}' "$@" "$url" || true); }
json() { python3 -c 'import json, sys; d = json.load(open(sys.argv[1])); print(eval(sys.argv[2]))' "$TMP/$1" "$2" 2>/dev/null; }
expect() { if [ "$3" = "$2" ]; then ok "$1 -> $2"; else fail "$1 -> $2" "got $3: $(head -c 300 "$TMP/${4:-none}" 2>/dev/null)"; fi; }
J=(-H 'Content-Type: application/json')

req ra GET "$A/readyz"; expect "A: /readyz (store reachable)" 200 "$STATUS" ra

# A robot registered through A is used through B; deleted through B, gone on A.
python3 - "$TMP/reg.json" <<'PY'
import json, sys
urdf = """<robot name="slide"><link name="a"/><link name="b">
<collision><geometry><box size="0.1 0.1 0.2"/></geometry></collision></link>
<joint name="j" type="prismatic"><parent link="a"/><child link="b"/><axis xyz="1 0 0"/>
<limit lower="-0.5" upper="0.5" velocity="1" effort="1"/></joint></robot>"""
json.dump({"urdf": urdf, "base_link": "a", "tip_link": "b"}, open(sys.argv[1], "w"))
PY
req reg POST "$A/v1/robots" "${J[@]}" --data-binary "@$TMP/reg.json"
expect "A: POST /v1/robots" 201 "$STATUS" reg
RID=$(json reg 'd["id"]')
echo "{\"robot\": \"$RID\", \"q\": [0.25]}" >"$TMP/kin.json"
req kb POST "$B/v1/kinematics" "${J[@]}" --data-binary "@$TMP/kin.json"
expect "B: kinematics of the robot registered through A" 200 "$STATUS" kb
[ "$(json kb 'd["ee_position"][0]')" = 0.25 ] && ok "B: its end effector at x = 0.25 m" || fail "B: end effector" "$(head -c 200 "$TMP/kb")"
req rl GET "$B/v1/robots"
[ "$(json rl "any(r['id'] == '$RID' for r in d['robots'])")" = True ] && ok "B: GET /v1/robots lists it" || fail "B lists the robot"
req rd DELETE "$B/v1/robots/$RID"; expect "B: DELETE /v1/robots/{id}" 204 "$STATUS" rd
req ka POST "$A/v1/kinematics" "${J[@]}" --data-binary "@$TMP/kin.json"
expect "A: the robot deleted through B is gone" 404 "$STATUS" ka

# A scene stored through A is a plan's cell through B.
python3 - "$TMP/scene.json" "$TMP/onscene.json" "$TMP/short.json" <<'PY'
import json, sys
s = json.load(open("assets/scenarios/study.json"))
json.dump({"obstacles": s["obstacles"]}, open(sys.argv[1], "w"))
s["timing"]["duration"] = 1.0
json.dump(s, open(sys.argv[3], "w"))
s["scene"] = "cell"; s["obstacles"] = []
json.dump(s, open(sys.argv[2], "w"))
PY
req sa PUT "$A/v1/scenes/cell" "${J[@]}" --data-binary "@$TMP/scene.json"; expect "A: PUT /v1/scenes/cell" 201 "$STATUS" sa
req sb POST "$B/v1/plan" "${J[@]}" --data-binary "@$TMP/onscene.json"; expect "B: a plan on the scene stored through A" 200 "$STATUS" sb
req sd POST "$B/v1/plan" "${J[@]}" --data-binary "@$TMP/short.json"
[ "$(json sb 'd["report"]["clearance"]')" = "$(json sd 'd["report"]["clearance"]')" ] && [ -n "$(json sb 'd["report"]["clearance"]')" ] &&
    ok "B: the same clearance report as with the obstacles inline" || fail "B: scene plan report"

# A plan stored through A is read through B.
req pa POST "$A/v1/plans" "${J[@]}" --data-binary "@$TMP/short.json"; expect "A: POST /v1/plans" 201 "$STATUS" pa
PID=$(json pa 'd["id"]')
req pb GET "$B/v1/plans/$PID"; expect "B: GET /v1/plans/{id} stored through A" 200 "$STATUS" pb
req pbs GET "$B/v1/plans/$PID/samples"; expect "B: GET /v1/plans/{id}/samples" 200 "$STATUS" pbs
[ "$(json pbs 'len(d["samples"])')" = 101 ] && ok "B: its 101 samples" || fail "B: samples" "$(head -c 200 "$TMP/pbs")"

# Kill A under load: every plan either replica answered 201 for is kept.
if python3 tests/replica_load.py "$A" "$B" "$A_PID" "$TMP/short.json" >"$TMP/load.out" 2>&1; then
    ok "kill -9 of replica A under load: $(tail -n 1 "$TMP/load.out")"
else
    fail "kill -9 of replica A under load" "$(tail -n 6 "$TMP/load.out" | tr '\n' ' ')"
fi
sed 's/^/#   /' "$TMP/load.out"
wait "$A_PID" 2>/dev/null; A_PID=

# The database down: 503 where the store is needed, the rest goes on.
as_pg "$PGBIN/pg_ctl" -D "$PGDATA" -m fast -w stop >/dev/null
req d1 GET "$B/readyz"; expect "PostgreSQL down: /readyz" 503 "$STATUS" d1
[ "$(json d1 'd["error"]["code"]')" = store_unavailable ] && ok "  ... code store_unavailable" || fail "readyz code" "$(head -c 200 "$TMP/d1")"
req d2 POST "$B/v1/plans" "${J[@]}" --data-binary "@$TMP/short.json"; expect "PostgreSQL down: POST /v1/plans" 503 "$STATUS" d2
req d3 GET "$B/v1/plans/$PID"; expect "PostgreSQL down: GET /v1/plans/{id}" 503 "$STATUS" d3
req d4 POST "$B/v1/plan" "${J[@]}" --data-binary "@$TMP/short.json"; expect "PostgreSQL down: POST /v1/plan (built-in robot) still works" 200 "$STATUS" d4
req d5 GET "$B/healthz"; expect "PostgreSQL down: /healthz" 200 "$STATUS" d5
req d6 GET "$B/metrics"
errs=$(python3 -c 'import re, sys
print(int(sum(float(v) for v in re.findall(r"^nullpath_store_errors_total\{[^}]*\} (\S+)", open(sys.argv[1]).read(), re.M))))' "$TMP/d6")
[ "${errs:-0}" -ge 3 ] && ok "PostgreSQL down: nullpath_store_errors_total = $errs" || fail "store errors counted" "$errs"
pg_start || fail "PostgreSQL restarts"
for _ in $(seq 50); do req u1 GET "$B/readyz"; [ "$STATUS" = 200 ] && break; sleep 0.2; done
expect "PostgreSQL back: /readyz" 200 "$STATUS" u1
req u2 GET "$B/v1/plans/$PID"; expect "PostgreSQL back: GET /v1/plans/{id}" 200 "$STATUS" u2
finish
