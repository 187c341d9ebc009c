# Shared by tests/service.sh and tests/load.sh (sourced, not run): the check
# counters and a helper to start `nullpath serve` on a free loopback port.

PASS=0 FAILED=0

ok() { PASS=$((PASS + 1)); echo "ok - $1"; }
fail() { FAILED=$((FAILED + 1)); echo "FAIL - $1${2:+: $2}"; }
finish() { echo "$PASS passed, $FAILED failed"; [ "$FAILED" -eq 0 ]; exit $?; }

# free_port: print a loopback TCP port that is free now.
free_port() {
    python3 -c 'import socket; s=socket.socket(); s.bind(("127.0.0.1",0)); print(s.getsockname()[1])'
}

# wait_healthy URL PID: wait up to 30 s for URL/healthz to answer 200 while
# process PID lives; returns 1 otherwise.
wait_healthy() {
    for _ in $(seq 300); do
        curl -s -f --max-time 1 -o /dev/null "$1/healthz" && return 0
        kill -0 "$2" 2>/dev/null || return 1
        sleep 0.1
    done
    return 1
}
