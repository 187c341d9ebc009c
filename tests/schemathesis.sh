#!/usr/bin/env bash
# Schema-driven API fuzzing: schemathesis (PyPI) against the server's own
# /openapi.json for 60 s with the checks not_a_server_error,
# response_schema_conformance and negative_data_rejection. Fails on any
# failed check; prints schemathesis's warnings (see the README for the ones
# still open). Fixed seed, so a CI failure can be replayed.
set -u
cd "$(dirname "$0")/.."
source tests/lib.sh
command -v st >/dev/null 2>&1 || python3 -m pip install -q schemathesis >/dev/null 2>&1 ||
    { fail "pip install schemathesis"; finish; }
cargo build --release --bin nullpath -q || { fail "cargo build --release"; finish; }
TMP=$(mktemp -d)
PORT=$(free_port)
NO_COLOR=1 target/release/nullpath serve --addr "127.0.0.1:$PORT" --data-dir "$TMP/data" >"$TMP/server.log" 2>&1 &
PID=$!
trap 'kill $PID 2>/dev/null; wait $PID 2>/dev/null; rm -rf "$TMP"' EXIT
wait_healthy "http://127.0.0.1:$PORT" "$PID" || { fail "server healthy"; finish; }
if (cd "$TMP" && st run "http://127.0.0.1:$PORT/openapi.json" \
        --checks not_a_server_error,response_schema_conformance,negative_data_rejection \
        --max-time 60 --request-timeout 30 --seed 136186029029923125347861250181542746858 \
        >"$TMP/st.log" 2>&1); then
    ok "schemathesis 60 s: $(grep -E 'generated, ' "$TMP/st.log" | tr -s ' ')"
else
    fail "schemathesis 60 s" "$(tail -n 40 "$TMP/st.log")"
fi
sed -n '/WARNINGS/,/SUMMARY/p' "$TMP/st.log" | grep -E '^(Missing|Schema|  - )' | sed 's/^/# /'
grep -qi "panicked" "$TMP/server.log" && fail "no panic in the server log" "$(grep -i -m3 panicked "$TMP/server.log")"
finish
