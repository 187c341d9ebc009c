#!/usr/bin/env bash
# Schema-driven API fuzzing: schemathesis (PyPI) against the server's own
# /openapi.json, one full cycle of its phases (examples, coverage, fuzzing
# with 100 cases per operation, stateful; about 2 to 3 minutes here) with
# the checks not_a_server_error, response_schema_conformance and
# negative_data_rejection, settings in tests/schemathesis.toml. Fails on any
# failed check; prints its warnings (a "schema validation mismatch" is the
# server refusing most of what the document allows). Before
# that, every request example of the document must validate against its
# schema (schemathesis drops invalid ones silently). Fixed seed, so a CI
# failure can be replayed. Not `--max-time`: that repeats the phases until
# the time is up and judges the last, truncated cycle's few cases like a
# full one.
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
if out=$(python3 - "http://127.0.0.1:$PORT/openapi.json" <<'PY' 2>&1
import json, sys, urllib.request
import jsonschema
doc = json.load(urllib.request.urlopen(sys.argv[1]))
checked, bad = 0, []
for path, ops in doc["paths"].items():
    for method, op in ops.items():
        media = op.get("requestBody", {}).get("content", {}).get("application/json")
        if media is None:
            continue
        if not media.get("examples"):
            bad.append(f"{method} {path}: no examples")
            continue
        schema = dict(media["schema"], components=doc["components"])
        for name, example in media["examples"].items():
            for e in jsonschema.Draft202012Validator(schema).iter_errors(example["value"]):
                bad.append(f"{method} {path} {name} {list(e.absolute_path)}: {e.message[:200]}")
            checked += 1
print(f"{checked} request examples")
sys.exit("\n".join(bad) if bad else 0)
PY
); then
    ok "every request example validates against its schema: $out"
else
    fail "request examples validate against their schemas" "$out"
fi
START=$(date +%s)
if (cd "$TMP" && st --config-file "$OLDPWD/tests/schemathesis.toml" run "http://127.0.0.1:$PORT/openapi.json" \
        --checks not_a_server_error,response_schema_conformance,negative_data_rejection \
        --request-timeout 30 --seed 136186029029923125347861250181542746858 \
        >"$TMP/st.log" 2>&1); then
    ok "schemathesis, one full cycle in $(( $(date +%s) - START )) s: $(grep -E 'generated, ' "$TMP/st.log" | tr -s ' ')"
else
    fail "schemathesis" "$(tail -n 60 "$TMP/st.log")"
fi
WARN=$(sed -n '/WARNINGS/,/SUMMARY/p' "$TMP/st.log" | grep -E '^(Missing|Schema|No links|Reach|  - )')
# A mismatch warning is printed, not failed: POST /v1/moveit/plan still gets
# one in some runs (its scene and request are free-form MoveIt messages, so
# random ones are refused; see the README).
if grep -q "Schema validation mismatch" <<<"$WARN"; then
    echo "# warning: schemathesis reports a schema validation mismatch"
else
    ok "no schema validation mismatch warning"
fi
[ -n "$WARN" ] && sed 's/^/# /' <<<"$WARN"
grep -qi "panicked" "$TMP/server.log" && fail "no panic in the server log" "$(grep -i -m3 panicked "$TMP/server.log")"
finish
