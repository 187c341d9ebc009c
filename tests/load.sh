#!/usr/bin/env bash
# Load and fault test of the HTTP service. By hand only (not in .ci/run: it
# keeps both cores busy for about a minute):
#
#   bash tests/load.sh [REQUESTS] [CONCURRENCY]      # default 10000 64
#
# Starts the release server on a free loopback port and sends REQUESTS
# plan requests (the study cut to 1 s) at CONCURRENCY connections with wrk,
# one in ten malformed (bad JSON -> 400, unknown field -> 422). Checks that
# every answer is 200, 503 + Retry-After, 400 or 422 (no other 5xx) and that
# /healthz answers within 100 ms while the server is saturated; reports
# requests/s, latency percentiles, answers by class and the server's peak
# RSS. Then the faults: a client that disconnects mid-plan (the computation
# must stop), a body that stops arriving (408), headers that never end (the
# connection is closed), and SIGTERM during load (in-flight requests finish,
# exit 0). Loopback only; bounded in count and time (wrk stops after 300 s
# whatever happens). Prints `ok - ...` / `FAIL - ...` and `N passed, M failed`.
set -u
cd "$(dirname "$0")/.."

N=${1:-10000} C=${2:-64} THREADS=2
TIMEOUT_S=3   # the server's body and header timeouts for this test [s]
source tests/lib.sh
TMP=$(mktemp -d)
LOG=$TMP/server.log
SERVER_PID= WRK_PID=

cleanup() {
    [ -n "$WRK_PID" ] && kill "$WRK_PID" 2>/dev/null
    if [ -n "$SERVER_PID" ] && kill -0 "$SERVER_PID" 2>/dev/null; then
        kill "$SERVER_PID" 2>/dev/null; wait "$SERVER_PID" 2>/dev/null
    fi
    if [ "$FAILED" -ne 0 ] && [ -s "$LOG" ]; then
        echo "--- server log (last 30 lines) ---"; tail -n 30 "$LOG"
    fi
    rm -rf "$TMP"
}
trap cleanup EXIT


# --- tools and build -----------------------------------------------------------
if ! command -v wrk >/dev/null; then
    echo "installing wrk (Debian package)"
    { apt-get update -qq && DEBIAN_FRONTEND=noninteractive apt-get install -y -qq wrk; } >/dev/null 2>&1
fi
for tool in wrk curl python3; do
    command -v "$tool" >/dev/null || { fail "$tool available"; finish; }
done
cargo build --release --bin nullpath -q || { fail "cargo build --release"; finish; }

start_server() {
    PORT=$(free_port)
    BASE=http://127.0.0.1:$PORT
    NO_COLOR=1 target/release/nullpath serve --addr "127.0.0.1:$PORT" --data-dir "$TMP/data" \
        --body-timeout-s "$TIMEOUT_S" --header-timeout-s "$TIMEOUT_S" \
        --write-timeout-s "$TIMEOUT_S" >>"$LOG" 2>&1 &
    SERVER_PID=$!
    wait_healthy "$BASE" "$SERVER_PID" && return 0
    fail "server ready within 30 s"; finish
}

# Bodies: the study cut to 1 s (1000 steps, 101 samples), and two malformed ones.
python3 - "$TMP" <<'EOF'
import json, sys
tmp = sys.argv[1]
s = json.load(open("assets/scenarios/study.json"))
s["timing"]["duration"] = 1.0
json.dump(s, open(f"{tmp}/valid.json", "w"))
s["timing"]["duration"] = 80.0
json.dump(s, open(f"{tmp}/full.json", "w"))
s["timing"]["duration"] = 2000.0
s["output"]["sample_dt"] = 1.0
s["control"]["gradient"] = "numeric"
json.dump(s, open(f"{tmp}/long.json", "w"))
open(f"{tmp}/syntax.json", "w").write('{"path": [')
json.dump({"surprise": 1, **s}, open(f"{tmp}/unknown.json", "w"))
EOF

# wrk script: one request in ten malformed (alternately 400 and 422 kinds);
# each thread stops after its share of answers and leaves a marker file;
# answers are counted by status (503 without Retry-After counted apart).
cat >"$TMP/load.lua" <<EOF
local function read(name) local f = assert(io.open("$TMP/" .. name)); local s = f:read("*a"); f:close(); return s end
local quota = math.ceil($N / $THREADS)
local n_threads = 0
function setup(thread) n_threads = n_threads + 1; thread:set("id", n_threads); table.insert(all_threads, thread) end
all_threads = {}
counts = {}
sent = 0
answered = 0
function init(args)
    local h = { ["Content-Type"] = "application/json" }
    valid = wrk.format("POST", "/v1/plan", h, read("valid.json"))
    bad = { wrk.format("POST", "/v1/plan", h, read("syntax.json")), wrk.format("POST", "/v1/plan", h, read("unknown.json")) }
end
function request()
    sent = sent + 1
    if sent % 10 == 0 then return bad[(sent / 10) % 2 + 1] end
    return valid
end
function response(status, headers, body)
    local key = tostring(status)
    if status == 503 and headers["retry-after"] == nil and headers["Retry-After"] == nil then key = "503-no-retry-after" end
    counts[key] = (counts[key] or 0) + 1
    answered = answered + 1
    if answered == quota then
        local f = io.open("$TMP/done-" .. id, "w"); f:write(answered); f:close()
        wrk.thread:stop()
    end
end
function done(summary, latency, requests)
    local total, sent_all = {}, 0
    for _, t in ipairs(all_threads) do
        for k, v in pairs(t:get("counts")) do total[k] = (total[k] or 0) + v end
        sent_all = sent_all + t:get("sent")
    end
    local parts = {}
    for k, v in pairs(total) do table.insert(parts, string.format('"%s": %d', k, v)) end
    local e = summary.errors
    io.write(string.format('RESULT {"answers": %d, "sent": %d, "duration_s": %.3f, "statuses": {%s}, ' ..
        '"socket_errors": {"connect": %d, "read": %d, "write": %d, "timeout": %d}, ' ..
        '"latency_ms": {"p50": %.2f, "p90": %.2f, "p99": %.2f, "max": %.2f}}\n',
        summary.requests, sent_all, summary.duration / 1e6, table.concat(parts, ", "),
        e.connect, e.read, e.write, e.timeout,
        latency:percentile(50) / 1e3, latency:percentile(90) / 1e3, latency:percentile(99) / 1e3, latency.max / 1e3))
end
EOF

# --- load --------------------------------------------------------------------------
start_server
echo "load: $N plan requests (10 % malformed) at concurrency $C against $BASE (pid $SERVER_PID)"
wrk -t"$THREADS" -c"$C" -d300s --timeout 30s -s "$TMP/load.lua" "$BASE" >"$TMP/wrk.out" 2>&1 &
WRK_PID=$!
started=$(date +%s.%N)
: >"$TMP/health"
sleep 1
while kill -0 "$WRK_PID" 2>/dev/null; do
    if [ "$(ls "$TMP" | grep -c '^done-')" -ge "$THREADS" ]; then
        kill -INT "$WRK_PID"; break
    fi
    curl -s -o /dev/null --max-time 5 -w '%{http_code} %{time_total}\n' "$BASE/healthz" >>"$TMP/health"
    sleep 0.4
done
wait "$WRK_PID"; WRK_PID=
wall=$(python3 -c "import time; print(f'{time.time() - $started:.2f}')")
hwm=$(awk '/VmHWM/ {print $2, $3}' "/proc/$SERVER_PID/status")
result=$(grep '^RESULT ' "$TMP/wrk.out" | cut -d' ' -f2-)
if [ -z "$result" ]; then fail "wrk finished" "$(tail -n 5 "$TMP/wrk.out")"; finish; fi

if out=$(python3 - "$result" "$N" "$TMP/health" "$wall" "$hwm" <<'EOF'
import json, sys
r = json.loads(sys.argv[1]); n = int(sys.argv[2]); wall = float(sys.argv[4])
st = {k: v for k, v in r["statuses"].items()}
valid = st.get("200", 0) + st.get("503", 0)
bad = st.get("400", 0) + st.get("422", 0)
other = {k: v for k, v in st.items() if k not in ("200", "503", "400", "422")}
probes = [l.split() for l in open(sys.argv[3]) if l.strip()]
lat = sorted(float(t) * 1e3 for c, t in probes if c == "200")
print(f"  answers {r['answers']} (sent {r['sent']}) in {r['duration_s']:.1f} s: {r['answers'] / r['duration_s']:.0f} requests/s")
print(f"  by class: 200 {st.get('200', 0)}, 503+Retry-After {st.get('503', 0)}, 400 {st.get('400', 0)}, 422 {st.get('422', 0)}, other {other or 0}")
print(f"  socket errors {r['socket_errors']}")
print(f"  latency ms: p50 {r['latency_ms']['p50']:.1f}, p90 {r['latency_ms']['p90']:.1f}, p99 {r['latency_ms']['p99']:.1f}, max {r['latency_ms']['max']:.1f}")
print(f"  /healthz under load: {len(probes)} probes, {len(lat)} ok, ms: " + ", ".join(f"{x:.1f}" for x in lat[-5:]) + f" (largest 5), max {max(lat, default=float('nan')):.1f}")
print(f"  server peak RSS (VmHWM) {sys.argv[5]}")
checks = [
    (r["answers"] >= n, f"{r['answers']} answers >= {n}"),
    (not other, f"only 200/503/400/422: {other}"),
    (abs(bad - r["answers"] / 10) <= 0.01 * r["answers"] + 64, f"{bad} malformed answered 400/422 (~10 %)"),
    (sum(r["socket_errors"].values()) == 0, "no socket errors"),
    (len(lat) >= 5 and len(lat) == len(probes) and max(lat) < 100, "healthz < 100 ms in every probe"),
]
bad_checks = [m for c, m in checks if not c]
print("  " + ("; ".join(bad_checks) if bad_checks else "all load checks hold"))
sys.exit(1 if bad_checks else 0)
EOF
); then ok "load: $(echo "$out" | tail -n 1 | sed 's/^ *//')"; else fail "load" "$(echo "$out" | tail -n 1)"; fi
echo "$out" | sed '$d'
if grep -qE 'panicked|ERROR' "$LOG"; then fail "no panic or error in the server log" "$(grep -m3 -E 'panicked|ERROR' "$LOG")"
else ok "no panic or error in the server log"; fi

# --- a client that disconnects mid-computation --------------------------------------
cpu_ticks() { awk '{print $14 + $15}' "/proc/$SERVER_PID/stat"; }
lines_before=$(wc -l <"$LOG")
curl -s -o /dev/null --max-time 1 -H 'Content-Type: application/json' --data-binary "@$TMP/long.json" "$BASE/v1/plan"
sleep 1.5
t0=$(cpu_ticks); sleep 2; t1=$(cpu_ticks)
hz=$(getconf CLK_TCK)
cpu_s=$(python3 -c "print(($t1 - $t0) / $hz)")
new_log=$(tail -n +"$((lines_before + 1))" "$LOG")
if echo "$new_log" | grep -q 'cancelling it' && echo "$new_log" | grep -q 'cancelled computation stopped'; then
    ok "disconnect: the computation is cancelled ($(echo "$new_log" | grep -o 'ran_ms="[0-9.]*"' | head -n 1))"
else fail "disconnect: the computation is cancelled" "log: $(echo "$new_log" | tail -n 3)"; fi
if python3 -c "import sys; sys.exit(0 if $cpu_s < 0.5 else 1)"; then ok "disconnect: server idle afterwards (${cpu_s} s CPU in 2 s)"
else fail "disconnect: server idle afterwards" "${cpu_s} s CPU in 2 s"; fi

# --- slow clients --------------------------------------------------------------------
if out=$(python3 - "$PORT" "$TIMEOUT_S" <<'EOF'
import socket, sys, time
port, limit = int(sys.argv[1]), float(sys.argv[2])
def conn():
    s = socket.create_connection(("127.0.0.1", port)); s.settimeout(limit + 5); return s
def wait_answer(s):
    t = time.time(); data = b""
    try:
        while True:
            chunk = s.recv(4096)
            if not chunk: break
            data += chunk
            if b"\r\n\r\n" in data and b"}" in data: break
    except socket.timeout:
        return None, time.time() - t
    return data, time.time() - t
# A body announced at 100 kB of which 9 bytes ever arrive.
s = conn()
s.sendall(b"POST /v1/plan HTTP/1.1\r\nHost: x\r\nContent-Type: application/json\r\nContent-Length: 100000\r\n\r\n{\"path\": ")
data, dt = wait_answer(s)
body_ok = data is not None and data.startswith(b"HTTP/1.1 408") and b'"body_timeout"' in data and limit - 0.5 <= dt <= limit + 2
print(f"slow body: {(data or b'no answer').splitlines()[0].decode()} after {dt:.2f} s")
# Headers dripped one byte every 0.5 s, never finished.
s = conn()
s.sendall(b"GET /healthz HTTP/1.1\r\nHost: x\r\n")
t = time.time(); closed = None
try:
    while time.time() - t < limit + 5:
        s.sendall(b"X"); time.sleep(0.5)
        s.setblocking(False)
        try:
            if s.recv(4096) == b"": closed = time.time() - t; break
        except BlockingIOError: pass
        finally: s.setblocking(True)
except (BrokenPipeError, ConnectionResetError):
    closed = time.time() - t
print(f"slow headers: connection closed after {closed:.2f} s" if closed else "slow headers: still open")
sys.exit(0 if body_ok and closed is not None and closed <= limit + 2 else 1)
EOF
); then ok "slow clients cut after ${TIMEOUT_S} s: $(echo "$out" | tr '\n' ';')"; else fail "slow clients cut after ${TIMEOUT_S} s" "$(echo "$out" | tr '\n' ';')"; fi
curl -s -f --max-time 2 -o /dev/null "$BASE/healthz" && ok "healthy after the faults" || fail "healthy after the faults"

# --- extreme magnitudes: every answer a 4xx naming the field, never a 5xx -------------
extreme_fail=
for edit in '["obstacles"][0]["radius"] = 1e300' '["obstacles"][1]["height"] = 1e15' \
    '["obstacles"][0]["center"] = [1e160, 0, 0]' '["control"]["k"] = 3000' '["control"]["k0"] = 1e99' \
    '["timing"]["half_period"] = 5e-324' '["control"]["damping"] = 1e200' '["start"] = {"seed": [0, 1e15, 0, 1.57, 0, 0.87, 0]}'; do
    python3 -c "
import json; s = json.load(open('$TMP/valid.json')); s$edit; json.dump(s, open('$TMP/extreme.json', 'w'))"
    code=$(curl -s -o "$TMP/extreme.out" -w '%{http_code}' -H 'Content-Type: application/json' \
        --data-binary "@$TMP/extreme.json" "$BASE/v1/plan")
    field=$(python3 -c "import json; print(json.load(open('$TMP/extreme.out'))['error']['field'])" 2>/dev/null)
    if [ "$code" != 422 ] || [ -z "$field" ]; then extreme_fail="$extreme_fail [$edit -> $code $field]"; fi
done
if [ -z "$extreme_fail" ]; then ok "extreme magnitudes: 8 plans answered 422 with the field named"
else fail "extreme magnitudes answered 422 with the field" "$extreme_fail"; fi

# --- a geometry run whose client goes away: cancelled ------------------------------------
python3 - "$TMP" <<'EOF2'
import json, sys
s = json.load(open(f"{sys.argv[1]}/valid.json"))
# A short run (dt = 10 ms) whose geometry (50,000 samples) takes longer.
s["timing"]["duration"] = 500.0; s["output"]["sample_dt"] = 0.01; s["control"]["dt"] = 0.01
json.dump(s, open(f"{sys.argv[1]}/geometry.json", "w"))
EOF2
lines_before=$(wc -l <"$LOG")
curl -s -o /dev/null --max-time 0.2 -H 'Content-Type: application/json' --data-binary "@$TMP/geometry.json" "$BASE/v1/plan?include=geometry"
sleep 2
t0=$(cpu_ticks); sleep 2; t1=$(cpu_ticks)
cpu_s=$(python3 -c "print(($t1 - $t0) / $hz)")
new_log=$(tail -n +"$((lines_before + 1))" "$LOG")
if echo "$new_log" | grep -q 'cancelled computation stopped' && python3 -c "import sys; sys.exit(0 if $cpu_s < 0.5 else 1)"; then
    ok "geometry run cancelled with its client ($(echo "$new_log" | grep -o 'ran_ms="[0-9.]*"' | head -n 1)), server idle afterwards (${cpu_s} s CPU in 2 s)"
else fail "geometry run cancelled with its client" "cpu ${cpu_s} s; log: $(echo "$new_log" | tail -n 2)"; fi

# --- six clients that never read the largest plan the limits allow ------------------------
if out=$(python3 tests/stalled_readers.py "$PORT" "$TIMEOUT_S" "$SERVER_PID" "$TMP"
); then ok "stalled readers: $(echo "$out" | tr '\n' ';')"; else fail "stalled readers: RSS <= 1 GB and connections closed" "$(echo "$out" | tr '\n' ';')"; fi
curl -s -f --max-time 2 -o /dev/null "$BASE/healthz" && ok "healthy after the stalled readers" || fail "healthy after the stalled readers"

# --- SIGTERM during load ----------------------------------------------------------------
mkdir -p "$TMP/term"
for i in $(seq 8); do
    curl -s --max-time 60 -H 'Content-Type: application/json' --data-binary "@$TMP/full.json" \
        -o "$TMP/term/$i.json" -w '%{http_code}\n' "$BASE/v1/plan" >"$TMP/term/$i.code" &
done
sleep 0.5
kill -TERM "$SERVER_PID"
term_at=$(date +%s.%N)
for _ in $(seq 300); do kill -0 "$SERVER_PID" 2>/dev/null || break; sleep 0.1; done
if kill -0 "$SERVER_PID" 2>/dev/null; then fail "SIGTERM: exits within 30 s" "still running"; kill -KILL "$SERVER_PID"; fi
wait "$SERVER_PID"; rc=$?; SERVER_PID=
exit_s=$(python3 -c "import time; print(f'{time.time() - $term_at:.1f}')")
wait
codes=$(cat "$TMP"/term/*.code | sort | uniq -c | tr -s ' \n' ' ')
complete=$(python3 -c '
import json, sys
n = 0
for f in sys.argv[1:]:
    try: n += len(json.load(open(f))["samples"]) == 8001
    except Exception: pass
print(n)' "$TMP"/term/*.json)
if [ "$rc" -eq 0 ] && [ "$(grep -c '^200$' "$TMP"/term/*.code | awk -F: '{s += $2} END {print s}')" -eq 8 ] && [ "$complete" -eq 8 ]; then
    ok "SIGTERM with 8 full plans in flight: all 8 answered 200 with 8001 samples, exit 0 after ${exit_s} s"
else fail "SIGTERM with 8 plans in flight" "exit $rc after ${exit_s} s; statuses: $codes; complete: $complete"; fi
grep -q 'nullpath stopped' "$LOG" && ok "server logged its stop" || fail "server logged its stop"
finish
