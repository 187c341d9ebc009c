#!/usr/bin/env bash
# Browser test of the viewer at GET /: Debian's Chromium driven by
# playwright-core (web/e2e/viewer.test.mjs) against the real server on a free
# loopback port. Installs what it needs (apt-get chromium, npm ci in web/);
# prints SKIP and exits 0 only when Chromium cannot be installed.
# Screenshot: out/viewer.png.
set -euo pipefail
cd "$(dirname "$0")/.."

started=$(date +%s)
CHROMIUM=${CHROMIUM:-/usr/bin/chromium}
if [ ! -x "$CHROMIUM" ]; then
    echo "# installing chromium (apt-get)"
    if ! { (apt-get update -qq && DEBIAN_FRONTEND=noninteractive apt-get install -y -qq chromium) >/tmp/nullpath-chromium-apt.log 2>&1 \
           && [ -x "$CHROMIUM" ]; }; then
        tail -n 20 /tmp/nullpath-chromium-apt.log || true
        echo "SKIP - tests/browser.sh: Chromium could not be installed (see above); the viewer was not tested in a browser"
        exit 0
    fi
fi
"$CHROMIUM" --version 2>/dev/null

echo "# npm ci (web/)"
(cd web && npm ci --no-audit --no-fund --loglevel=error)

cargo build --release --bin nullpath -q

TMP=$(mktemp -d)
SERVER_PID=
cleanup() {
    local rc=$?
    if [ -n "$SERVER_PID" ] && kill -0 "$SERVER_PID" 2>/dev/null; then
        kill "$SERVER_PID" 2>/dev/null; wait "$SERVER_PID" 2>/dev/null || true
    fi
    if [ "$rc" -ne 0 ] && [ -s "$TMP/server.log" ]; then
        echo "--- server log (last 40 lines) ---"; tail -n 40 "$TMP/server.log"
    fi
    rm -rf "$TMP"
}
trap cleanup EXIT

PORT=$(python3 -c 'import socket; s=socket.socket(); s.bind(("127.0.0.1",0)); print(s.getsockname()[1])')
BASE=http://127.0.0.1:$PORT
NO_COLOR=1 target/release/nullpath serve --addr "127.0.0.1:$PORT" --data-dir "$TMP/data" >"$TMP/server.log" 2>&1 &
SERVER_PID=$!
for _ in $(seq 300); do
    curl -s -f --max-time 1 -o /dev/null "$BASE/healthz" && break
    kill -0 "$SERVER_PID" 2>/dev/null || { echo "FAIL - the server exited"; exit 1; }
    sleep 0.1
done

mkdir -p out
NULLPATH_URL=$BASE CHROMIUM=$CHROMIUM VIEWER_SCREENSHOT=out/viewer.png \
    timeout 300 node --test-reporter=spec web/e2e/viewer.test.mjs
echo "# tests/browser.sh: ok in $(( $(date +%s) - started )) s"
